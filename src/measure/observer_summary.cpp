// The summary.json entry of MeasureObserver: every time average with its blocked standard
// error over [t_skip, t_end], and the trajectory pattern.
#include <functional>

#include "measure/measures.h"
#include "measure/quantities.h"

namespace granbox {
namespace {

using nlohmann::json;

json stat_json(const BlockingResult& b) {
  return {{"mean", b.mean},       {"stderr", b.standard_error}, {"naive_stderr", b.naive_error},
          {"samples", b.samples}, {"block_level", b.level},     {"plateau", b.plateau_found}};
}

// Time average of f(record) over the records that pass `valid`.
json average(const std::vector<SampleRecord>& records, const MeasureOptions& o,
             const std::function<bool(const SampleRecord&)>& valid,
             const std::function<double(const SampleRecord&)>& f) {
  TimeSeries series;
  for (const SampleRecord& r : records)
    if (valid(r)) series.add(r.time, f(r));
  return stat_json(window_average(series, o.t_skip, o.t_end));
}

bool always(const SampleRecord&) { return true; }

// The time averages of one quantity group (quantities.h) at index k (region or intruder).
json group_averages(const QuantityGroup& g, const std::vector<SampleRecord>& rec,
                    const MeasureOptions& o, std::size_t k) {
  json j = json::object();
  for (const Quantity& q : sample_quantities())
    if (q.group == g.name && !q.summary.empty())
      j[std::string(q.summary)] =
          average(rec, o, g.valid, [&](const SampleRecord& r) { return q.value(r, k); });
  return j;
}

json pattern_json(const GroupOutcome& g) {
  json pairs = json::array();
  for (const PairOutcome& p : g.pairs)
    pairs.push_back({{"name", p.name},
                     {"initial_dx_m", p.initial.dx},
                     {"initial_dy_m", p.initial.dy},
                     {"initial_distance_m", p.initial.distance},
                     {"final_dx_m", p.final_state.dx},
                     {"final_dy_m", p.final_state.dy},
                     {"final_distance_m", p.final_state.distance},
                     {"time_to_final_s", p.time_to_final},
                     {"settled", p.settled},
                     {"pattern", pattern_name(p.pattern)}});
  return {
      {"pairs", pairs}, {"pattern", pattern_name(g.pattern)}, {"time_to_final_s", g.time_to_final}};
}

}  // namespace

json MeasureObserver::summary_json() const {
  const MeasureOptions& o = options_;
  json m;
  m["window"] = {{"t_skip_s", o.t_skip}, {"t_end_s", o.t_end}};
  m["samples"] = records_.size();
  if (o.summarise_drag) {
    json drag;
    for (std::size_t k = 0; k < roles_.size(); ++k)
      drag["per_intruder"][roles_[k]] =
          average(records_, o, always, [k](auto& r) { return r.drag[k]; });
    drag["mean_over_intruders"] =
        average(records_, o, always, [](auto& r) { return mean_of(r.drag); });
    drag["about"] =
        "the drag at the snapshot instants only; a run's own drag figure "
        "(its summary.json, drag_mean_over_intruders_N) averages every step";
    m["drag_at_snapshots"] = drag;
  }
  // network: an object, empty without contacts; chains: only with contacts; cavity: per role.
  bool any_contacts = false;
  for (const SampleRecord& r : records_) any_contacts = any_contacts || r.has_contacts;
  for (const QuantityGroup& g : quantity_groups()) {
    json& entry = m[std::string(g.name)];
    switch (g.scope) {
      case QuantityGroup::Scope::cell:
        if (any_contacts) entry = group_averages(g, records_, o, 0);
        break;
      case QuantityGroup::Scope::per_region:
        entry = json::object();
        if (any_contacts)
          for (std::size_t k = 0; k < 3; ++k)
            entry[std::string(kRegionNames[k])] = group_averages(g, records_, o, k);
        break;
      case QuantityGroup::Scope::per_intruder:
        entry = json::object();
        for (std::size_t k = 0; k < roles_.size(); ++k)
          entry[roles_[k]] = group_averages(g, records_, o, k);
        break;
    }
    if (entry.is_null()) m.erase(std::string(g.name));
  }
  json traj = pattern_json(pattern());
  traj["roles"] = roles_;
  m["pattern"] = traj["pattern"];  // the group pattern, also under trajectories
  m["trajectories"] = traj;
  return m;
}

}  // namespace granbox
