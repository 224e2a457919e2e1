// MeasureObserver and analyze_snapshots end to end on a small synthetic run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/doc_blocks.h"
#include "lattices.h"
#include "measure/measures.h"
#include "measure/quantities.h"
#include "output/snapshot_io.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

Scene duo_scene() {
  Scene scene;
  scene.intruders.arrangement = Arrangement::type_IV;
  scene.intruders.dy = 0.04;
  scene.driving.mode = DrivingMode::velocity;
  scene.run.drag_skip = 0.5;
  return scene;
}

// Two intruders side by side in y, pushed along x through a 10 x 10 square lattice: the
// contact forces on the intruders give drag 1 + k % 2 (upper) and 2 (lower) at sample k.
Snapshot sample(int k) {
  Snapshot s = test::square_lattice(10, 0.002);
  for (BodyState& b : s.bodies) b.id += 2;
  for (ContactRecord& c : s.contacts) {
    c.i += 2;
    if (!is_wall(c.j)) c.j += 2;
  }
  s.intruder_count = 2;
  s.bodies.insert(s.bodies.begin(),
                  {test::disk(0, 0.1 + 0.001 * k, 0.18, 0.008, BodyKind::intruder),
                   test::disk(1, 0.1 + 0.001 * k, 0.22, 0.008, BodyKind::intruder)});
  s.bodies[0].contact_force = Vec2(-2.0, 0.3);
  s.bodies[1].contact_force = Vec2(-1.0 - k % 2, 0.0);
  s.time = 0.1 * k;
  s.step = 100 * k;
  return s;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Observer, AveragesDragOverTheWindowAndWritesTables) {
  const fs::path dir = fs::path(GRANBOX_BINARY_DIR) / "measure_observer_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  MeasureObserver observer(duo_scene());
  for (int k = 0; k < 40; ++k) observer.on_sample(sample(k));
  nlohmann::json summary = {{"scene", "duo"}};
  observer.finish(summary, dir.string());

  EXPECT_EQ(summary["scene"], "duo");  // what was there stays
  const nlohmann::json& m = summary["measures"];
  // Window [0.5, 3.9] s: samples 5..39. Lower intruder 2 N always; upper alternates 2, 1
  // starting with k = 5 (2 N): 18 x 2 + 17 x 1 over 35 samples.
  EXPECT_DOUBLE_EQ(m["drag_at_snapshots"]["per_intruder"]["lower"]["mean"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(m["drag_at_snapshots"]["per_intruder"]["lower"]["stderr"].get<double>(), 0.0);
  EXPECT_NEAR(m["drag_at_snapshots"]["per_intruder"]["upper"]["mean"].get<double>(), 53.0 / 35.0,
              1e-12);
  EXPECT_EQ(m["drag_at_snapshots"]["mean_over_intruders"]["samples"].get<int>(), 35);
  EXPECT_DOUBLE_EQ(m["network"]["cell"]["Z"]["mean"].get<double>(), 400.0 / 102.0);
  EXPECT_EQ(m["trajectories"]["pattern"], "separation_kept");
  EXPECT_EQ(m["pattern"], "separation_kept");
  EXPECT_NEAR(m["trajectories"]["pairs"][0]["final_dy_m"].get<double>(), 0.04, 1e-12);
  EXPECT_TRUE(m["cavity"].contains("upper"));

  for (const std::string& name : MeasureObserver::table_names())
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  const std::string drag = read_text((dir / "drag.csv").string());
  EXPECT_EQ(drag.substr(0, drag.find('\n')), "t_s,step,drag_lower_N,drag_upper_N,drag_mean_N");
  EXPECT_EQ(std::count(drag.begin(), drag.end(), '\n'), 41);
  EXPECT_NE(read_text((dir / "network.csv").string()).find("cell_Z,"), std::string::npos);
  EXPECT_NE(observer.summary_text().find("separation_kept"), std::string::npos);
}

TEST(Observer, EmptyContactListsCountOnlyWhenContactsWereAskedFor) {
  MeasureObserver asked(duo_scene()), not_asked(duo_scene());
  for (int k = 0; k < 8; ++k) {
    Snapshot s = sample(k);
    s.contacts.clear();
    asked.on_sample(s, true);
    not_asked.on_sample(s);
  }
  EXPECT_EQ(asked.tables()[1].rows.size(), 8u);
  EXPECT_DOUBLE_EQ(asked.summary_json()["network"]["cell"]["Z"]["mean"].get<double>(), 0.0);
  EXPECT_EQ(asked.summary_json()["network"]["cell"]["N"]["mean"].get<double>(), 0.0);
  EXPECT_TRUE(not_asked.tables()[1].rows.empty());
  EXPECT_TRUE(not_asked.summary_json()["network"].empty());
}

// The classifier reads its thresholds from the scene (measure.pattern): the duo keeps 2.5 d_int
// between centres, separation_kept by default, a clump once contact_gap allows 3 d_int.
TEST(Observer, PatternThresholdsComeFromTheScene) {
  Scene scene = duo_scene();
  MeasureObserver by_default(scene);
  scene.measure.pattern.contact_gap = 2.0;
  MeasureObserver wide_gap(scene);
  for (int k = 0; k < 12; ++k) {
    by_default.on_sample(sample(k));
    wide_gap.on_sample(sample(k));
  }
  EXPECT_EQ(by_default.summary_json()["pattern"], "separation_kept");
  EXPECT_EQ(wide_gap.summary_json()["pattern"], "clump");
}

TEST(Observer, AnalyzeRunReproducesTheRunsTables) {
  const fs::path dir = fs::path(GRANBOX_BINARY_DIR) / "measure_analyze_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "snapshots");
  MeasureObserver live(duo_scene());
  std::vector<std::string> files;
  for (int k = 0; k < 12; ++k) {
    const Snapshot s = sample(k);
    live.on_sample(s);
    files.push_back((dir / "snapshots" / snapshot_file_name(s.step)).string());
    write_snapshot_file(s, files.back());
  }
  std::size_t next = 0;
  const nlohmann::json summary = analyze_snapshots(
      duo_scene(),
      [&](Snapshot& s) {
        if (next == files.size()) return false;
        s = read_snapshot_file(files[next++]);
        return true;
      },
      (dir / "out").string());
  EXPECT_EQ(summary["measures"], live.summary_json());
  const std::vector<CsvTable> tables = live.tables();
  const std::vector<std::string> names = MeasureObserver::table_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_EQ(read_text((dir / "out" / names[k]).string()), tables[k].text()) << names[k];
  // Fields every 10 samples: samples 0 and 10.
  EXPECT_TRUE(fs::exists(dir / "out" / "fields" / field_file_name(0)));
  EXPECT_TRUE(fs::exists(dir / "out" / "fields" / field_file_name(1000)));
  EXPECT_FALSE(fs::exists(dir / "out" / "fields" / field_file_name(100)));
}

}  // namespace
}  // namespace granbox

namespace granbox {
namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// The rows of measure/quantities.h are what the tables and the summary hold: every summary
// row's path leads to a time average, every column is in its file's header in row order, and
// nothing else is (a hand-added column or entry fails here).
TEST(Quantities, TablesAndSummaryAreTheRows) {
  const fs::path dir = fs::path(GRANBOX_BINARY_DIR) / "measure_quantities_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  MeasureObserver observer(duo_scene());
  for (int k = 0; k < 10; ++k) observer.on_sample(sample(k));
  nlohmann::json summary;
  observer.finish(summary, dir.string());
  const nlohmann::json& m = summary["measures"];
  for (const QuantityGroup& g : quantity_groups()) {
    SCOPED_TRACE(std::string(g.name));
    std::vector<std::string> where = {""};
    if (g.scope == QuantityGroup::Scope::per_region)
      where.assign(std::begin(kRegionNames), std::end(kRegionNames));
    if (g.scope == QuantityGroup::Scope::per_intruder) where = observer.roles();
    std::vector<std::string> prefixes = where;
    if (g.scope == QuantityGroup::Scope::per_region)
      prefixes.assign(std::begin(kRegionPrefixes), std::end(kRegionPrefixes));
    std::string header = "t_s";
    std::size_t summarised = 0;
    for (std::size_t k = 0; k < where.size(); ++k)
      for (const Quantity& q : sample_quantities()) {
        if (q.group != g.name) continue;
        header += "," + (prefixes[k].empty() ? "" : prefixes[k] + "_") + std::string(q.column);
        if (q.summary.empty()) continue;
        ++summarised;
        const nlohmann::json* node = &summary;
        for (const std::string& key : summary_path(q, where[k])) {
          ASSERT_TRUE(node->contains(key)) << key;
          node = &(*node)[key];
        }
        EXPECT_TRUE((*node)["mean"].is_number());
      }
    EXPECT_EQ(first_line(read_text((dir / (std::string(g.name) + ".csv")).string())), header);
    std::size_t entries = 0;
    const nlohmann::json& group = m[std::string(g.name)];
    if (g.scope == QuantityGroup::Scope::cell)
      entries = group.size();
    else
      for (const auto& [name, value] : group.items()) entries += value.size();
    EXPECT_EQ(entries, summarised);
  }
  EXPECT_THROW(summary_quantity("network", "rattlers"), std::out_of_range);  // CSV only
  EXPECT_EQ(summary_path(summary_quantity("chains", "load_bearing")),
            (std::vector<std::string>{"measures", "chains", "load_bearing"}));
}

// docs/measurements.md's quantity table and the report's quantities.json are the rows.
TEST(Quantities, DocsAndReportDataAreCurrent) {
  const std::string source = GRANBOX_SOURCE_DIR;
  const std::string doc = read_text(source + "/docs/measurements.md");
  ASSERT_FALSE(doc.empty());
  EXPECT_EQ(regenerate_doc_blocks(doc, "quantities", quantities_markdown), doc)
      << "run 'granbox quantities --update docs/measurements.md'";
  EXPECT_EQ(read_text(source + "/python/granbox_report/quantities.json"),
            quantities_json().dump(2) + "\n")
      << "run 'granbox quantities --json > python/granbox_report/quantities.json'";
}

}  // namespace
}  // namespace granbox
