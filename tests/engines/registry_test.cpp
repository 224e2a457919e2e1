// The registries and the scene format agree (ARCHITECTURE.md, "How to add"): every engine row
// and every law row is a value the scene reader accepts, builds what it names and survives the
// resolved-scene writer; a name outside the registries is refused with the registry's list;
// the rows' scene checks (periodic support, the dem time-step rule) run in the reader, at the
// line of the key at fault.
#include "engines/registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"
#include "core/rayleigh.h"
#include "engines/dem/dem_settings.h"
#include "engines/dem/law_registry.h"
#include "engines/engine.h"
#include "scene/scene_io.h"
#include "scene/scene_keys.h"

namespace granbox {
namespace {

using ::testing::HasSubstr;

std::string engine_scene(std::string_view engine) {
  return "[cell]\nLx = 0.1\nLy = 0.1\n[run]\nengine = \"" + std::string(engine) + "\"\n";
}

// One intruder and two grains, apart, sized as the scene says.
Packing tiny_packing(const Scene& s) {
  Packing p;
  p.length_x = s.cell.length_x;
  p.length_y = s.cell.length_y;
  p.periodic_x = s.cell.periodic_x;
  p.intruder_count = 1;
  p.disks = {{Vec2(0.05, 0.05), 0.5 * s.intruders.diameter, BodyKind::intruder},
             {Vec2(0.02, 0.02), 0.5 * s.grains.small_diameter, BodyKind::small_grain},
             {Vec2(0.08, 0.08), 0.5 * s.grains.large_diameter, BodyKind::large_grain}};
  return p;
}

// The scene field that holds run.<engine>.normal_law. A new engine with laws adds its field
// here (the test fails until it does).
std::string normal_law_of(const Scene& s, std::string_view engine) {
  if (engine == "dem") return dem_settings(s.run).normal_law;
  ADD_FAILURE() << "engine " << engine << " has laws: add its normal_law field to this test";
  return "";
}

// The keys a law requires (its parameters without a usable default), as scene text. A new law
// with required parameters adds them here (the test fails until it does).
std::string required_law_keys(std::string_view engine, std::string_view law) {
  if (engine == "dem" && law == "hooke") return "[run.dem.hooke]\ncharacteristic_velocity = 0.1\n";
  if (engine == "dem" && law == "walton_braun")
    return "[run.dem.walton_braun]\nloading_stiffness = 1000.0\n";
  return "";
}

TEST(EngineRegistry, EveryRowIsASceneValueThatBuildsItsEngine) {
  ASSERT_FALSE(engine_rows().empty());
  for (const EngineRow& row : engine_rows()) {
    SCOPED_TRACE(std::string(row.name));
    const Scene scene = read_scene_string(engine_scene(row.name), "engine.toml");
    EXPECT_EQ(scene.run.engine, row.name);
    EXPECT_EQ(read_scene_string(write_scene_toml(scene), "back.toml").run.engine, row.name);
    const std::unique_ptr<Engine> engine = make_engine(scene, tiny_packing(scene));
    EXPECT_EQ(engine->name(), row.name);
    EXPECT_EQ(engine->dt(), row.time_step(scene));
    engine->step();
    EXPECT_EQ(engine->steps(), 1);
  }
}

TEST(EngineRegistry, UnknownEngineIsRefusedWithTheRegistrysNames) {
  try {
    read_scene_string(engine_scene("bullet"), "engine.toml");
    FAIL() << "an unknown engine was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.engine");
    EXPECT_EQ(e.line(), 5);
    for (const EngineRow& row : engine_rows())
      EXPECT_THAT(e.what(), HasSubstr("\"" + std::string(row.name) + "\""));
  }
}

TEST(EngineRegistry, EngineSettingsTablesBelongToRegisteredEngines) {
  const std::vector<std::string_view> names = engine_names();
  for (const scene_detail::TableSchema& t : scene_detail::scene_schema()) {
    if (t.path != "run") continue;
    for (std::string_view table : t.tables)
      EXPECT_NE(std::find(names.begin(), names.end(), table), names.end())
          << "[run." << table << "] is not an engine's settings table";
  }
}

TEST(LawRegistry, EveryLawRowIsASceneValueThatRuns) {
  int laws = 0;
  for (const EngineRow& row : engine_rows()) {
    if (!row.normal_laws) continue;
    for (std::string_view law : row.normal_laws()) {
      SCOPED_TRACE(std::string(row.name) + " " + std::string(law));
      const std::string text = engine_scene(row.name) + "[run." + std::string(row.name) +
                               "]\nnormal_law = \"" + std::string(law) + "\"\n" +
                               required_law_keys(row.name, law);
      const Scene scene = read_scene_string(text, "law.toml");
      EXPECT_EQ(normal_law_of(scene, row.name), law);
      const Scene back = read_scene_string(write_scene_toml(scene), "back.toml");
      EXPECT_EQ(normal_law_of(back, row.name), law);
      const std::unique_ptr<Engine> engine = make_engine(scene, tiny_packing(scene));
      engine->step();
      ++laws;
    }
  }
  EXPECT_GE(laws, 2);  // hertz and hertz_disk at least
}

TEST(LawRegistry, TheDemRowNamesExactlyTheLawRegistry) {
  const EngineRow* dem = find_engine("dem");
  ASSERT_NE(dem, nullptr);
  ASSERT_NE(dem->normal_laws, nullptr);
  std::vector<std::string_view> rows;
  for (const dem::NormalLawEntry& e : dem::normal_laws()) rows.emplace_back(e.name);
  const std::span<const std::string_view> names = dem->normal_laws();
  EXPECT_EQ(std::vector<std::string_view>(names.begin(), names.end()), rows);
}

TEST(LawRegistry, UnknownLawIsRefusedWithTheRegistrysNames) {
  try {
    read_scene_string("[run.dem]\nnormal_law = \"linear_spring\"\n", "law.toml");
    FAIL() << "an unknown law was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.normal_law");
    EXPECT_EQ(e.line(), 2);
    for (const dem::NormalLawEntry& law : dem::normal_laws())
      EXPECT_THAT(e.what(), HasSubstr("\"" + std::string(law.name) + "\""));
  }
}

TEST(EngineChecks, PeriodicCellsAreRefusedByRowsWithoutThem) {
  int refusing = 0;
  for (const EngineRow& row : engine_rows()) {
    SCOPED_TRACE(std::string(row.name));
    const std::string periodic =
        "[cell]\nLx = 0.1\nLy = 0.1\nperiodic_x = true\n[run]\nengine = \"" +
        std::string(row.name) + "\"\n";
    if (row.no_periodic_reason.empty()) {
      EXPECT_TRUE(read_scene_string(periodic, "p.toml").cell.periodic_x);
      continue;
    }
    ++refusing;
    try {
      read_scene_string(periodic, "p.toml");
      ADD_FAILURE() << "a periodic cell was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "cell.periodic_x");
      EXPECT_EQ(e.line(), 4);
      EXPECT_THAT(e.what(), HasSubstr(std::string(row.no_periodic_reason)));
    }
    try {  // the same refusal when --set turns it on
      read_scene_string(engine_scene(row.name), "p.toml", {"cell.periodic_x=true"});
      ADD_FAILURE() << "a periodic cell given by --set was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "cell.periodic_x");
    }
  }
  EXPECT_GE(refusing, 1);  // box2d
}

// The rule is 20% of the Rayleigh time refused, 10% warned about (the paper used under 10%).
TEST(EngineChecks, DemStepRuleRefusesAbove20AndWarnsAbove10Percent) {
  const Scene base = read_scene_string(engine_scene("dem"), "dt.toml");
  const double rayleigh = scene_rayleigh_time(base);
  const auto with_dt = [&](double share) {
    return engine_scene("dem") + "[run.dem]\ndt = " + format_plain(share * rayleigh) + "\n";
  };
  EXPECT_TRUE(scene_warnings(read_scene_string(with_dt(0.09), "dt.toml")).empty());
  const std::vector<std::string> warnings =
      scene_warnings(read_scene_string(with_dt(0.15), "dt.toml"));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("above 10% of the Rayleigh time"));
  EXPECT_THROW(read_scene_string(with_dt(0.21), "dt.toml"), InputError);

  // The engine's own guard (a scene built in code) applies the same rule.
  Scene in_code = base;
  dem_settings(in_code.run).dt = 0.19 * rayleigh;
  EXPECT_NO_THROW(make_engine(in_code, tiny_packing(in_code)));
  dem_settings(in_code.run).dt = 0.21 * rayleigh;
  try {
    make_engine(in_code, tiny_packing(in_code));
    ADD_FAILURE() << "the dem engine accepted dt = 21% of the Rayleigh time";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.dt");
  }
}

}  // namespace
}  // namespace granbox
