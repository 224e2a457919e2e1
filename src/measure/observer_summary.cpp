// The summary.json entry of MeasureObserver: every time average with its blocked standard
// error over [t_skip, t_end], and the trajectory pattern.
#include <functional>

#include "measure/measures.h"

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
bool with_contacts(const SampleRecord& r) { return r.has_contacts; }
bool with_cavity(const SampleRecord& r) { return r.has_cavity; }

json network_json(const std::vector<SampleRecord>& rec, const MeasureOptions& o, int region) {
  auto net = [region](const SampleRecord& r) -> const NetworkStats& { return r.network[region]; };
  return {
      {"particles",
       average(rec, o, with_contacts, [&](auto& r) { return double(net(r).particles); })},
      {"Z", average(rec, o, with_contacts, [&](auto& r) { return net(r).coordination; })},
      {"N", average(rec, o, with_contacts, [&](auto& r) { return double(net(r).non_rattlers); })},
      {"Z_nr", average(rec, o, with_contacts, [&](auto& r) { return net(r).coordination_nr; })},
      {"rho", average(rec, o, with_contacts, [&](auto& r) { return net(r).anisotropy; })}};
}

json chains_json(const std::vector<SampleRecord>& rec, const MeasureOptions& o) {
  auto ch = [](const SampleRecord& r) -> const ChainStats& { return r.chains; };
  json j = {
      {"load_bearing",
       average(rec, o, with_contacts, [&](auto& r) { return double(ch(r).load_bearing); })},
      {"dissipative",
       average(rec, o, with_contacts, [&](auto& r) { return double(ch(r).dissipative); })},
      {"mean_force_N", average(rec, o, with_contacts, [&](auto& r) { return ch(r).mean_force; })},
      {"load_bearing_force_fraction",
       average(rec, o, with_contacts, [&](auto& r) { return ch(r).load_bearing_force_fraction; })},
      {"intruders_connected_fraction",
       average(rec, o, with_contacts, [&](auto& r) { return double(ch(r).intruders_connected); })}};
  const char* walls[4] = {"left", "right", "bottom", "top"};
  for (int w = 0; w < 4; ++w)
    j[std::string("lb_to_") + walls[w] + "_fraction"] = average(
        rec, o, with_contacts, [w](auto& r) { return double(r.chains.intruder_to_wall[w]); });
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
  const char* regions[3] = {"cell", "roi", "moving_roi"};
  m["network"] = json::object();
  bool any_contacts = false;
  for (const SampleRecord& r : records_) any_contacts = any_contacts || r.has_contacts;
  if (any_contacts) {
    for (int k = 0; k < 3; ++k) m["network"][regions[k]] = network_json(records_, o, k);
    m["chains"] = chains_json(records_, o);
  }
  json cavity = json::object();
  for (std::size_t k = 0; k < roles_.size(); ++k)
    cavity[roles_[k]] = {
        {"cavity_area_m2",
         average(records_, o, with_cavity, [k](auto& r) { return r.cavities[k].cavity_area; })},
        {"front_phi", average(records_, o, with_cavity,
                              [k](auto& r) { return r.cavities[k].front_packing_fraction; })}};
  m["cavity"] = cavity;
  json traj = pattern_json(pattern());
  traj["roles"] = roles_;
  m["pattern"] = traj["pattern"];  // the group pattern, also under trajectories
  m["trajectories"] = traj;
  return m;
}

}  // namespace granbox
