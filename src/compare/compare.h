#pragma once
// The comparison of `granbox compare`: two runs of one scene on one packing (box2d against the
// dem reference), read from their summary.json, quantity by quantity, with a verdict against
// the scene's [compare] tolerances. Pure: no processes, no files (compare_command.cpp runs).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scene.h"

namespace granbox {

// What `granbox compare` knows about one engine's run besides its summary.json.
struct EngineRun {
  std::string engine;      // "box2d" or "dem"
  std::string directory;   // its run directory
  nlohmann::json summary;  // its summary.json (null when it wrote none)
  double cpu_s = 0.0;      // CPU time of the run's process (user + system), s
  int exit_code = 0;       // the run's exit code
};

struct ComparedQuantity {
  std::string name;                // e.g. "drag, intruder 0", "Z, cell"
  std::string unit;                // "N", "m", "" ...
  double test = 0.0;               // the box2d value
  double reference = 0.0;          // the dem value
  double test_stderr = -1.0;       // standard error of a time average (< 0: none)
  double reference_stderr = -1.0;  // idem
  double difference = 0.0;  // (test - reference) / |reference|, or test - reference if absolute
  double tolerance = -1.0;  // < 0: reported, not judged
  double allowed = 0.0;     // |test - reference| allowed: tolerance plus the noise allowance,
                            // in the quantity's unit
  bool absolute = false;    // difference and tolerance in the quantity's unit
  bool judged = false;
  bool agrees = true;
};

struct Comparison {
  std::vector<ComparedQuantity> quantities;
  std::string test_pattern, reference_pattern;  // group patterns ("" when one intruder)
  bool pattern_judged = false;
  bool pattern_agrees = true;
  bool complete = true;                    // both runs completed
  std::string verdict;                     // "agree", "disagree" or "incomplete"
  std::vector<std::string> disagreements;  // one line per quantity outside its tolerance
  std::vector<std::string> notes;          // what the numbers cannot say (rigid contacts, ...)
};

// Compares box2d (test) against dem (reference).
Comparison compare_runs(const EngineRun& test, const EngineRun& reference, const CompareSpec& tol);

// compare.json: both runs (engine, status, times) and every quantity.
nlohmann::json comparison_json(const Comparison& c, const EngineRun& test,
                               const EngineRun& reference);
// compare.md and the table on stdout (same content; Markdown).
std::string comparison_markdown(const Comparison& c, const EngineRun& test,
                                const EngineRun& reference, const std::string& scene_name);

}  // namespace granbox
