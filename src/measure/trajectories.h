#pragma once
// Intruder trajectories: roles, pair separations Dx(t), Dy(t), and the pattern a thrust run
// reaches (clump, attraction to a fixed separation, separation kept). docs/measurements.md.
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

// Role name of each intruder (index = body id), from the arrangement and the first sample:
//   single: intruder; type_I: leader (id 0), trailer_lower, trailer_upper (ids 1, 2 by y);
//   type_II: leader_lower, leader_upper (ids 0, 1 by y), trailer (id 2);
//   type_III: leader (larger x), trailer; type_IV: lower, upper (by y);
//   list, or a count that does not fit the arrangement: intruder_0, intruder_1, ...
std::vector<std::string> intruder_roles(Arrangement arrangement, const Snapshot& first);

// A pair of intruders; first is the one listed first in role order (leaders before
// trailers, lower before upper). Dx = x_first - x_second, Dy = |y_first - y_second|.
struct IntruderPair {
  int first = 0;     // body id
  int second = 1;    // body id
  std::string name;  // "<role first>-<role second>"
};

std::vector<IntruderPair> intruder_pairs(const std::vector<std::string>& roles);

struct PairSeparation {
  double dx = 0.0;        // x_first - x_second, m
  double dy = 0.0;        // |y_first - y_second|, m
  double distance = 0.0;  // centre-centre distance, m
};

PairSeparation pair_separation(const Snapshot& snapshot, const IntruderPair& pair);

// The classifier's thresholds: PatternThresholds (core/scene.h, scene keys measure.pattern.*).

enum class Pattern { none, clump, attraction, separation_kept, divergence, undetermined };
const char* pattern_name(Pattern p);

// Separations of one pair over a run.
struct PairSeries {
  std::vector<double> times;  // s
  std::vector<PairSeparation> values;
};

struct PairOutcome {
  std::string name;            // pair name
  PairSeparation initial;      // first sample, m
  PairSeparation final_state;  // mean over the final window, m
  double time_to_final = 0.0;  // first time after which the distance stays settled, s
  bool settled = false;        // final window within settle_tolerance
  Pattern pattern = Pattern::none;
};

PairOutcome classify_pair(const std::string& name, const PairSeries& series,
                          double intruder_diameter, const PatternThresholds& thresholds = {});

struct GroupOutcome {
  std::vector<PairOutcome> pairs;
  Pattern pattern = Pattern::none;  // see docs: clump if all intruders touch in one group
  double time_to_final = 0.0;       // latest pair time_to_final, s
};

GroupOutcome classify_group(const std::vector<IntruderPair>& pairs,
                            const std::vector<PairSeries>& series, int intruder_count,
                            double intruder_diameter, const PatternThresholds& thresholds = {});

}  // namespace granbox
