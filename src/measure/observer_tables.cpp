// The time-series tables of MeasureObserver (columns documented in docs/measurements.md).
#include "measure/measures.h"

namespace granbox {
namespace {

const char* kRegionPrefix[3] = {"cell", "roi", "mroi"};

CsvTable drag_table(const std::vector<SampleRecord>& records,
                    const std::vector<std::string>& roles) {
  CsvTable t;
  t.header = {"t_s", "step"};
  for (const std::string& r : roles) t.header.push_back("drag_" + r + "_N");
  t.header.push_back("drag_mean_N");
  for (const SampleRecord& s : records) {
    std::vector<double> row = {s.time, static_cast<double>(s.step)};
    row.insert(row.end(), s.drag.begin(), s.drag.end());
    row.push_back(mean_of(s.drag));
    t.rows.push_back(std::move(row));
  }
  return t;
}

CsvTable network_table(const std::vector<SampleRecord>& records) {
  CsvTable t;
  t.header = {"t_s"};
  for (const char* p : kRegionPrefix)
    for (const char* q : {"particles", "Z", "N", "rattlers", "Z_nr", "R11", "R12", "R22", "rho"})
      t.header.push_back(std::string(p) + "_" + q);
  for (const SampleRecord& s : records) {
    if (!s.has_contacts) continue;
    std::vector<double> row = {s.time};
    for (const NetworkStats& n : s.network) {
      const double v[] = {static_cast<double>(n.particles),
                          n.coordination,
                          static_cast<double>(n.non_rattlers),
                          static_cast<double>(n.rattlers),
                          n.coordination_nr,
                          n.r11,
                          n.r12,
                          n.r22,
                          n.anisotropy};
      row.insert(row.end(), std::begin(v), std::end(v));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

CsvTable chains_table(const std::vector<SampleRecord>& records) {
  CsvTable t;
  t.header = {"t_s",
              "contacts",
              "load_bearing",
              "dissipative",
              "mean_force_N",
              "load_bearing_force_fraction",
              "dissipative_force_fraction",
              "intruders_connected",
              "lb_to_left",
              "lb_to_right",
              "lb_to_bottom",
              "lb_to_top"};
  for (const SampleRecord& s : records) {
    if (!s.has_contacts) continue;
    const ChainStats& c = s.chains;
    t.rows.push_back({s.time, double(c.contacts), double(c.load_bearing), double(c.dissipative),
                      c.mean_force, c.load_bearing_force_fraction, c.dissipative_force_fraction,
                      double(c.intruders_connected), double(c.intruder_to_wall[0]),
                      double(c.intruder_to_wall[1]), double(c.intruder_to_wall[2]),
                      double(c.intruder_to_wall[3])});
  }
  return t;
}

CsvTable trajectory_table(const std::vector<SampleRecord>& records,
                          const std::vector<std::string>& roles,
                          const std::vector<IntruderPair>& pairs) {
  CsvTable t;
  t.header = {"t_s"};
  for (const std::string& r : roles)
    for (const char* q : {"_x_m", "_y_m", "_vx_m_s", "_vy_m_s"}) t.header.push_back(r + q);
  for (const IntruderPair& p : pairs)
    for (const char* q : {"_dx_m", "_dy_m", "_dist_m"}) t.header.push_back(p.name + q);
  for (const SampleRecord& s : records) {
    std::vector<double> row = {s.time};
    for (std::size_t k = 0; k < s.positions.size(); ++k)
      row.insert(row.end(), {s.positions[k].x(), s.positions[k].y(), s.velocities[k].x(),
                             s.velocities[k].y()});
    for (const PairSeparation& p : s.pairs) row.insert(row.end(), {p.dx, p.dy, p.distance});
    t.rows.push_back(std::move(row));
  }
  return t;
}

CsvTable cavity_table(const std::vector<SampleRecord>& records,
                      const std::vector<std::string>& roles) {
  CsvTable t;
  t.header = {"t_s"};
  for (const std::string& r : roles) {
    t.header.push_back(r + "_cavity_area_m2");
    t.header.push_back(r + "_front_phi");
  }
  for (const SampleRecord& s : records) {
    if (!s.has_cavity) continue;
    std::vector<double> row = {s.time};
    for (const IntruderCavity& c : s.cavities)
      row.insert(row.end(), {c.cavity_area, c.front_packing_fraction});
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

std::vector<std::string> MeasureObserver::table_names() {
  return {"drag.csv", "network.csv", "chains.csv", "trajectories.csv", "cavity.csv"};
}

std::vector<CsvTable> MeasureObserver::tables() const {
  return {drag_table(records_, roles_), network_table(records_), chains_table(records_),
          trajectory_table(records_, roles_, pairs_), cavity_table(records_, roles_)};
}

}  // namespace granbox
