#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "measure/measures.h"

namespace granbox {

MeasureOptions default_measure_options(const Scene& scene) {
  MeasureOptions o;
  o.t_skip = scene.run.drag_skip;
  o.roi_centre = scene.measure.roi_centre;
  o.roi_side = scene.measure.roi_side;
  o.moving_roi_dy = scene.intruders.dy;
  o.intruder_diameter = scene.intruders.diameter;
  o.pattern = scene.measure.pattern;
  return o;
}

SampleRecord measure_sample(const Snapshot& s, const Scene& scene, const MeasureOptions& o,
                            const std::vector<IntruderPair>& pairs, bool with_cavity,
                            bool with_contacts) {
  SampleRecord r;
  r.time = s.time;
  r.step = s.step;
  for (int k = 0; k < s.intruder_count; ++k) {
    const BodyState& b = s.bodies[k];
    r.drag.push_back(intruder_drag(b, scene.driving));
    r.positions.push_back(b.position);
    r.velocities.push_back(b.velocity);
  }
  for (const IntruderPair& p : pairs) r.pairs.push_back(pair_separation(s, p));
  r.has_contacts = with_contacts;
  if (r.has_contacts) {
    const ContactGraph graph = build_contact_graph(s, o.network);
    r.network[0] = network_stats(s, graph, Region::cell());
    r.network[1] = network_stats(s, graph, Region::square(o.roi_centre, o.roi_side));
    r.network[2] = network_stats(s, graph, moving_roi(s, o.moving_roi_dy, o.intruder_diameter));
    r.chains = chain_stats(s);
  }
  if (with_cavity) {
    r.cavities = intruder_cavities(s, scene.cell, o.cavity);
    r.has_cavity = true;
  }
  return r;
}

MeasureObserver::MeasureObserver(const Scene& scene)
    : MeasureObserver(scene, default_measure_options(scene)) {}

MeasureObserver::MeasureObserver(const Scene& scene, MeasureOptions options)
    : scene_(scene), options_(std::move(options)) {}

void MeasureObserver::on_sample(const Snapshot& s, bool with_contacts) {
  if (records_.empty()) {
    roles_ = intruder_roles(scene_.intruders.arrangement, s);
    pairs_ = intruder_pairs(roles_);
  }
  const long index = static_cast<long>(records_.size());
  const bool cavity = options_.cavity_every > 0 && index % options_.cavity_every == 0;
  records_.push_back(measure_sample(s, scene_, options_, pairs_, cavity, with_contacts));
  if (options_.field_every > 0 && index % options_.field_every == 0 &&
      !options_.field_dir.empty()) {
    if (records_.size() == 1) std::filesystem::create_directories(options_.field_dir);
    const CoarseField f = coarse_grain(s, scene_.cell, options_.field);
    write_field_file(f, options_.field_dir + "/" + field_file_name(s.step));
  }
}

GroupOutcome MeasureObserver::pattern() const {
  std::vector<PairSeries> series(pairs_.size());
  for (const SampleRecord& r : records_)
    for (std::size_t p = 0; p < pairs_.size() && p < r.pairs.size(); ++p) {
      series[p].times.push_back(r.time);
      series[p].values.push_back(r.pairs[p]);
    }
  return classify_group(pairs_, series, static_cast<int>(roles_.size()), options_.intruder_diameter,
                        options_.pattern);
}

void MeasureObserver::finish(nlohmann::json& summary, const std::string& out_dir) const {
  const std::vector<CsvTable> t = tables();
  const std::vector<std::string> names = table_names();
  for (std::size_t k = 0; k < t.size(); ++k) t[k].write(out_dir + "/" + names[k]);
  summary["measures"] = summary_json();
}

void MeasureObserver::on_end(nlohmann::json& summary) {
  try {
    if (options_.table_dir.empty())
      summary["measures"] = summary_json();
    else
      finish(summary, options_.table_dir);
  } catch (const std::exception& e) {
    summary["measures_error"] = e.what();  // the summary itself must still be written
  }
  if (resumed_) add_summary_note(summary, "measures_note", options_.resume_note);
}

void MeasureObserver::restore_state(const std::string&) {
  // The measures before the checkpoint are rebuilt from the snapshot files saved so far.
  resumed_ = true;
  if (!options_.next_saved) return;
  Snapshot s;
  while (options_.next_saved(s)) on_sample(s, true);
}

std::string MeasureObserver::summary_text() const {
  const nlohmann::json m = summary_json();
  std::ostringstream out;
  char line[200];
  if (m.contains("drag_at_snapshots")) {
    const auto& drag = m["drag_at_snapshots"]["mean_over_intruders"];
    std::snprintf(line, sizeof(line),
                  "drag at the %3$d snapshot instants (mean over intruders): %1$.4g +- %2$.2g N; "
                  "the run's summary.json averages every step\n",
                  drag["mean"].get<double>(), drag["stderr"].get<double>(),
                  drag["samples"].get<int>());
    out << line;
  }
  if (m["network"].contains("cell")) {
    const auto& c = m["network"]["cell"];
    std::snprintf(line, sizeof(line), "whole cell: Z = %.3f, N = %.0f, rho = %.3f\n",
                  c["Z"]["mean"].get<double>(), c["N"]["mean"].get<double>(),
                  c["rho"]["mean"].get<double>());
    out << line;
  }
  out << "pattern: " << m["trajectories"]["pattern"].get<std::string>() << "\n";
  return out.str();
}

}  // namespace granbox
