#include "measure/trajectories.h"

#include <algorithm>
#include <cmath>

#include "measure/chains.h"

namespace granbox {
namespace {

int expected_count(Arrangement a) {
  switch (a) {
    case Arrangement::single:
      return 1;
    case Arrangement::type_I:
    case Arrangement::type_II:
      return 3;
    case Arrangement::type_III:
    case Arrangement::type_IV:
      return 2;
    case Arrangement::list:
      return -1;
  }
  return -1;
}

double y_of(const Snapshot& s, int k) { return s.bodies[k].position.y(); }
double x_of(const Snapshot& s, int k) { return s.bodies[k].position.x(); }

// Role rank: leaders first, then trailers; lower before upper.
int role_rank(const std::string& role) {
  static const char* order[] = {"leader",  "leader_lower",  "leader_upper",  "lower",   "upper",
                                "trailer", "trailer_lower", "trailer_upper", "intruder"};
  for (int k = 0; k < 9; ++k)
    if (role == order[k]) return k;
  return 100;
}

}  // namespace

std::vector<std::string> intruder_roles(Arrangement a, const Snapshot& s) {
  const int n = s.intruder_count;
  std::vector<std::string> roles(n);
  if (n != expected_count(a)) {
    for (int k = 0; k < n; ++k) roles[k] = "intruder_" + std::to_string(k);
    return roles;
  }
  const bool first_lower = n >= 2 && y_of(s, 0) <= y_of(s, 1);
  const bool second_lower = n >= 3 && y_of(s, 1) <= y_of(s, 2);
  switch (a) {
    case Arrangement::single:
      roles = {"intruder"};
      break;
    case Arrangement::type_I:
      roles = {"leader", second_lower ? "trailer_lower" : "trailer_upper",
               second_lower ? "trailer_upper" : "trailer_lower"};
      break;
    case Arrangement::type_II:
      roles = {first_lower ? "leader_lower" : "leader_upper",
               first_lower ? "leader_upper" : "leader_lower", "trailer"};
      break;
    case Arrangement::type_III:
      roles = x_of(s, 0) >= x_of(s, 1) ? std::vector<std::string>{"leader", "trailer"}
                                       : std::vector<std::string>{"trailer", "leader"};
      break;
    case Arrangement::type_IV:
      roles = first_lower ? std::vector<std::string>{"lower", "upper"}
                          : std::vector<std::string>{"upper", "lower"};
      break;
    case Arrangement::list:
      break;
  }
  return roles;
}

std::vector<IntruderPair> intruder_pairs(const std::vector<std::string>& roles) {
  std::vector<int> order(roles.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return role_rank(roles[a]) < role_rank(roles[b]); });
  std::vector<IntruderPair> pairs;
  for (std::size_t p = 0; p < order.size(); ++p)
    for (std::size_t q = p + 1; q < order.size(); ++q)
      pairs.push_back({order[p], order[q], roles[order[p]] + "-" + roles[order[q]]});
  return pairs;
}

PairSeparation pair_separation(const Snapshot& s, const IntruderPair& pair) {
  const Vec2 d = s.bodies[pair.first].position - s.bodies[pair.second].position;
  return {d.x(), std::abs(d.y()), d.norm()};
}

const char* pattern_name(Pattern p) {
  switch (p) {
    case Pattern::none:
      return "none";
    case Pattern::clump:
      return "clump";
    case Pattern::attraction:
      return "attraction";
    case Pattern::separation_kept:
      return "separation_kept";
    case Pattern::divergence:
      return "divergence";
    case Pattern::undetermined:
      return "undetermined";
  }
  return "none";
}

PairOutcome classify_pair(const std::string& name, const PairSeries& series, double d_int,
                          const PatternThresholds& th) {
  PairOutcome out;
  out.name = name;
  const std::size_t n = series.values.size();
  if (n == 0) return out;
  out.initial = series.values.front();
  const std::size_t window =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(th.final_fraction * n)));
  PairSeparation mean;
  for (std::size_t k = n - window; k < n; ++k) {
    mean.dx += series.values[k].dx / window;
    mean.dy += series.values[k].dy / window;
    mean.distance += series.values[k].distance / window;
  }
  out.final_state = mean;
  const double band = th.settle_tolerance * d_int;
  auto near_final = [&](std::size_t k) {
    return std::abs(series.values[k].distance - mean.distance) <= band;
  };
  out.settled = true;
  for (std::size_t k = n - window; k < n; ++k) out.settled = out.settled && near_final(k);
  std::size_t first = n;
  while (first > 0 && near_final(first - 1)) --first;
  out.time_to_final = series.times[std::min(first, n - 1)];

  const double change = mean.distance - out.initial.distance;
  if (mean.distance <= d_int * (1.0 + th.contact_gap))
    out.pattern = Pattern::clump;
  else if (std::abs(change) <= th.kept_tolerance * d_int)
    out.pattern = Pattern::separation_kept;
  else if (!out.settled)
    out.pattern = Pattern::undetermined;
  else
    out.pattern = change < 0 ? Pattern::attraction : Pattern::divergence;
  return out;
}

GroupOutcome classify_group(const std::vector<IntruderPair>& pairs,
                            const std::vector<PairSeries>& series, int intruder_count, double d_int,
                            const PatternThresholds& th) {
  GroupOutcome out;
  if (intruder_count < 2 || pairs.empty()) return out;
  UnionFind touching(intruder_count);
  bool any_undetermined = false, any_closer = false, all_kept = true;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    PairOutcome p = classify_pair(pairs[k].name, series[k], d_int, th);
    if (p.pattern == Pattern::clump) touching.unite(pairs[k].first, pairs[k].second);
    any_undetermined = any_undetermined || p.pattern == Pattern::undetermined;
    any_closer = any_closer || p.pattern == Pattern::clump || p.pattern == Pattern::attraction;
    all_kept = all_kept && p.pattern == Pattern::separation_kept;
    out.time_to_final = std::max(out.time_to_final, p.time_to_final);
    out.pairs.push_back(std::move(p));
  }
  bool one_clump = true;
  for (int k = 1; k < intruder_count; ++k)
    one_clump = one_clump && touching.find(k) == touching.find(0);
  if (one_clump)
    out.pattern = Pattern::clump;
  else if (any_undetermined)
    out.pattern = Pattern::undetermined;
  else if (any_closer)
    out.pattern = Pattern::attraction;
  else if (all_kept)
    out.pattern = Pattern::separation_kept;
  else
    out.pattern = Pattern::divergence;
  return out;
}

}  // namespace granbox
