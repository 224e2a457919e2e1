// The time-series tables of MeasureObserver (columns documented in docs/measurements.md).
#include "measure/measures.h"
#include "measure/quantities.h"

namespace granbox {
namespace {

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

// The table of one quantity group (quantities.h): t_s, then each region's or role's columns.
CsvTable group_table(const QuantityGroup& g, const std::vector<SampleRecord>& records,
                     const std::vector<std::string>& roles) {
  std::vector<std::string> prefixes;
  if (g.scope == QuantityGroup::Scope::cell) prefixes = {""};
  if (g.scope == QuantityGroup::Scope::per_region)
    prefixes.assign(std::begin(kRegionPrefixes), std::end(kRegionPrefixes));
  if (g.scope == QuantityGroup::Scope::per_intruder) prefixes = roles;
  std::vector<const Quantity*> columns;
  for (const Quantity& q : sample_quantities())
    if (q.group == g.name) columns.push_back(&q);
  CsvTable t;
  t.header = {"t_s"};
  for (const std::string& p : prefixes)
    for (const Quantity* q : columns)
      t.header.push_back(p.empty() ? std::string(q->column) : p + "_" + std::string(q->column));
  for (const SampleRecord& s : records) {
    if (!g.valid(s)) continue;
    std::vector<double> row = {s.time};
    for (std::size_t k = 0; k < prefixes.size(); ++k)
      for (const Quantity* q : columns) row.push_back(q->value(s, k));
    t.rows.push_back(std::move(row));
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

}  // namespace

std::vector<std::string> MeasureObserver::table_names() {
  return {"drag.csv", "network.csv", "chains.csv", "trajectories.csv", "cavity.csv"};
}

std::vector<CsvTable> MeasureObserver::tables() const {
  return {drag_table(records_, roles_), group_table(quantity_group("network"), records_, roles_),
          group_table(quantity_group("chains"), records_, roles_),
          trajectory_table(records_, roles_, pairs_),
          group_table(quantity_group("cavity"), records_, roles_)};
}

}  // namespace granbox
