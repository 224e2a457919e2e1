#pragma once
// A series: one scene file plus a [sweep] table that expands it into named cases
// (docs/sweep.md). Three forms: one parameter and its values, a zip of several parameters
// (the k-th value of each makes case k), or a list of named cases ([[sweep.case]]), each a
// partial scene laid over the base; and the product of [[sweep.case]] with a parameter or a
// zip (each case with each value, named "<case>_<key>=<value>"). A file without [sweep] is a
// series of one case.
#include <string>
#include <vector>

#include "core/scene.h"

namespace granbox {

// One value a case sets over the base scene, as written in the series file.
struct SweepValue {
  enum class Kind { number, integer, boolean, string, other };
  std::string key;  // dotted scene key, e.g. "intruders.dy_d"
  Kind kind = Kind::other;
  std::string toml;   // the value as TOML text, e.g. 1.25, "type_I", [0.1, 0.2]
  std::string label;  // the value in case names and tables: 1.25, type_I
};

struct SweepCase {
  std::string name;                // unique in the series; the case's run directory name
  std::vector<SweepValue> values;  // what the case sets over the base scene (before --set)
  Scene scene;                     // the case's scene, validated, every default resolved
};

struct Series {
  std::string name;         // sweep.name, or the base scene's name
  std::string source_path;  // the series file
  std::string form;         // "scene" (no [sweep]), "parameter", "zip", "cases" or "product"
  std::vector<SweepCase> cases;
};

// Reads a series and every one of its cases. overrides (--set) apply to every case, after
// the case's own values. Throws InputError naming file, line and key (and the case, for a
// value that is wrong in one case) before any case is run.
Series read_series_file(const std::string& path, const std::vector<std::string>& overrides = {});
Series read_series_string(const std::string& text, const std::string& source_name,
                          const std::vector<std::string>& overrides = {});

// A case name is 1-100 characters of [A-Za-z0-9._=+-], not starting with '.' or '-', and
// not one of the names the sweep directory uses itself ("logs", "report").
bool is_valid_case_name(const std::string& name);

}  // namespace granbox
