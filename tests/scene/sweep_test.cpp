// The series reader (src/scene/sweep.h): the [sweep] forms expand into the right
// cases, and every bad series is refused with its file, line and key before anything runs.
#include "scene/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "scene/scene_io.h"

namespace granbox {
namespace {

using ::testing::HasSubstr;

// A tiny base scene; line numbers below count from here.
const std::string kBase =
    "name = \"base\"\n"            // 1
    "[cell]\n"                     // 2
    "Lx = 0.1\n"                   // 3
    "Ly = 0.1\n"                   // 4
    "[intruders]\n"                // 5
    "arrangement = \"type_IV\"\n"  // 6
    "dx = 0.0\n"                   // 7
    "dy_d = 2.0\n"                 // 8
    "[run]\n"                      // 9
    "duration = 0.5\n";            // 10

constexpr double kDiameter = 0.016;  // the default intruder diameter, m (docs/physical-setup.md)

InputError refusal(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    read_series_string(text, "series.toml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, "", "");
}

TEST(Series, ParameterFormGivesOneCasePerValue) {
  const Series s = read_series_string(
      kBase + "[sweep]\nparameter = \"intruders.dy_d\"\nvalues = [1.25, 3.0, 4]\n", "s.toml");
  EXPECT_EQ(s.form, "parameter");
  EXPECT_EQ(s.name, "base");
  ASSERT_EQ(s.cases.size(), 3u);
  const double expected[] = {1.25, 3.0, 4.0};
  const char* names[] = {"dy_d=1.25", "dy_d=3", "dy_d=4"};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.cases[k].name, names[k]);
    EXPECT_DOUBLE_EQ(s.cases[k].scene.intruders.dy, expected[k] * kDiameter);
    EXPECT_DOUBLE_EQ(s.cases[k].scene.cell.length_x, 0.1);  // the base stays
    ASSERT_EQ(s.cases[k].values.size(), 1u);
    EXPECT_EQ(s.cases[k].values[0].key, "intruders.dy_d");
  }
  EXPECT_EQ(s.cases[2].values[0].kind, SweepValue::Kind::integer);
}

TEST(Series, NamesAndSeriesName) {
  const Series s = read_series_string(kBase +
                                          "[sweep]\nname = \"gaps\"\nparameter = \"run.seed\"\n"
                                          "values = [7, 8]\nnames = [\"a\", \"b\"]\n",
                                      "s.toml");
  EXPECT_EQ(s.name, "gaps");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "a");
  EXPECT_EQ(s.cases[1].name, "b");
  EXPECT_EQ(s.cases[0].scene.run.seed, 7u);
  EXPECT_EQ(s.cases[1].scene.run.seed, 8u);
}

TEST(Series, ZipPairsTheKthValues) {
  const Series s = read_series_string(kBase +
                                          "[sweep.zip]\nintruders.dy_d = [1.5, 2.5]\n"
                                          "\"run.seed\" = [3, 4]\n",
                                      "s.toml");
  EXPECT_EQ(s.form, "zip");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "dy_d=1.5_seed=3");
  EXPECT_DOUBLE_EQ(s.cases[0].scene.intruders.dy, 1.5 * kDiameter);
  EXPECT_EQ(s.cases[0].scene.run.seed, 3u);
  EXPECT_DOUBLE_EQ(s.cases[1].scene.intruders.dy, 2.5 * kDiameter);
  EXPECT_EQ(s.cases[1].scene.run.seed, 4u);
}

TEST(Series, NamedCasesLayPartialScenesOverTheBase) {
  const Series s = read_series_string(kBase +
                                          "[[sweep.case]]\nname = \"fast\"\n"
                                          "driving.velocity = 7.5e-3\n"
                                          "[[sweep.case]]\nname = \"wide\"\n"
                                          "cell = { Lx = 0.2 }\nrun.engine = \"dem\"\n",
                                      "s.toml");
  EXPECT_EQ(s.form, "cases");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "fast");
  EXPECT_DOUBLE_EQ(s.cases[0].scene.driving.velocity, 7.5e-3);
  EXPECT_DOUBLE_EQ(s.cases[0].scene.cell.length_x, 0.1);
  EXPECT_EQ(s.cases[0].scene.run.engine, "box2d");
  EXPECT_DOUBLE_EQ(s.cases[1].scene.cell.length_x, 0.2);
  EXPECT_DOUBLE_EQ(s.cases[1].scene.cell.length_y, 0.1);  // the rest of [cell] stays
  EXPECT_EQ(s.cases[1].scene.run.engine, "dem");
  EXPECT_EQ(s.cases[1].values.size(), 2u);
}

TEST(Series, CasesWithAParameterGiveTheirProduct) {
  const Series s = read_series_string(kBase +
                                          "[sweep]\nparameter = \"driving.thrust\"\n"
                                          "values = [0.1, 0.25]\n"
                                          "[[sweep.case]]\nname = \"single\"\n"
                                          "intruders.arrangement = \"single\"\n"
                                          "intruders.dy_d = 0.0\n"
                                          "[[sweep.case]]\nname = \"IV\"\n"
                                          "[sweep.case.run]\nseed = 5\n",
                                      "s.toml", {"driving.mode=\"thrust\""});
  EXPECT_EQ(s.form, "product");
  ASSERT_EQ(s.cases.size(), 4u);
  const char* names[] = {"single_thrust=0.1", "single_thrust=0.25", "IV_thrust=0.1",
                         "IV_thrust=0.25"};
  const double thrust[] = {0.1, 0.25, 0.1, 0.25};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(s.cases[k].name, names[k]);
    EXPECT_DOUBLE_EQ(s.cases[k].scene.driving.thrust, thrust[k]);
    EXPECT_EQ(s.cases[k].values.back().key, "driving.thrust");  // the case's own values first
  }
  EXPECT_EQ(s.cases[0].scene.intruders.arrangement, Arrangement::single);
  EXPECT_EQ(s.cases[0].values.size(), 3u);
  EXPECT_EQ(s.cases[3].scene.intruders.arrangement, Arrangement::type_IV);  // the base's
  EXPECT_EQ(s.cases[3].scene.run.seed, 5u);
  EXPECT_EQ(s.cases[1].scene.run.seed, s.cases[0].scene.run.seed);
}

TEST(Series, CasesWithAZipGiveTheirProduct) {
  const Series s = read_series_string(kBase +
                                          "[sweep.zip]\nrun.seed = [1, 2]\n"
                                          "intruders.dy_d = [1.5, 2.5]\n"
                                          "[[sweep.case]]\nname = \"a\"\n"
                                          "[[sweep.case]]\nname = \"b\"\nrun.duration = 0.25\n",
                                      "s.toml");
  EXPECT_EQ(s.form, "product");
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.cases[0].name, "a_dy_d=1.5_seed=1");
  EXPECT_EQ(s.cases[3].name, "b_dy_d=2.5_seed=2");
  EXPECT_DOUBLE_EQ(s.cases[3].scene.intruders.dy, 2.5 * kDiameter);
  EXPECT_DOUBLE_EQ(s.cases[3].scene.run.duration, 0.25);
  EXPECT_DOUBLE_EQ(s.cases[1].scene.run.duration, 0.5);
}

TEST(Series, SetAppliesToEveryCaseAfterItsValues) {
  const Series s =
      read_series_string(kBase + "[sweep]\nparameter = \"run.duration\"\nvalues = [1.0, 2.0]\n",
                         "s.toml", {"run.duration=0.25", "run.engine=\"dem\""});
  for (const SweepCase& c : s.cases) {
    EXPECT_DOUBLE_EQ(c.scene.run.duration, 0.25);
    EXPECT_EQ(c.scene.run.engine, "dem");
  }
}

TEST(Series, AFileWithoutSweepIsOneCase) {
  const Series s = read_series_string(kBase, "s.toml");
  EXPECT_EQ(s.form, "scene");
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_EQ(s.cases[0].name, "base");
  EXPECT_TRUE(s.cases[0].values.empty());
}

TEST(Series, TheSceneReaderRefusesASeries) {
  try {
    read_scene_string(kBase + "\n[sweep]\nparameter = \"run.seed\"\nvalues = [1]\n", "s.toml");
    FAIL() << "a series read as a scene";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sweep");
    EXPECT_EQ(e.line(), 12);
    EXPECT_THAT(e.what(), HasSubstr("granbox sweep"));
  }
}

struct BadSeries {
  std::string label;
  std::string sweep;    // appended to kBase (its first line is line 11)
  std::string key;      // expected InputError::key()
  int line;             // expected InputError::line()
  std::string message;  // expected substring of what()
};

std::ostream& operator<<(std::ostream& os, const BadSeries& c) { return os << c.label; }

class BadSeriesTest : public ::testing::TestWithParam<BadSeries> {};

TEST_P(BadSeriesTest, IsRefusedWithFileLineAndKey) {
  const BadSeries& c = GetParam();
  const InputError e = refusal(kBase + c.sweep);
  EXPECT_EQ(e.file(), "series.toml");
  EXPECT_EQ(e.key(), c.key);
  EXPECT_EQ(e.line(), c.line);
  EXPECT_THAT(e.what(), HasSubstr(c.message));
}

INSTANTIATE_TEST_SUITE_P(
    Series, BadSeriesTest,
    ::testing::Values(
        BadSeries{"UnknownSweepKey", "[sweep]\nparameter = \"run.seed\"\nvalues = [1]\nvalue = 2\n",
                  "sweep.value", 14, "did you mean 'values'?"},
        BadSeries{"NoForm", "[sweep]\nname = \"x\"\n", "sweep", 11, "give one of"},
        BadSeries{"TwoForms",
                  "[sweep]\nparameter = \"run.seed\"\nvalues = [1]\n[sweep.zip]\nrun.seed = [1]\n",
                  "sweep.zip", 14, "give one of"},
        BadSeries{"ValuesAlone", "[sweep]\nvalues = [1]\n[[sweep.case]]\nname = \"a\"\n",
                  "sweep.values", 12, "goes with sweep.parameter"},
        BadSeries{"ParameterNotAKey", "[sweep]\nparameter = \"intruders.dy_dd\"\nvalues = [1]\n",
                  "sweep.parameter", 12, "did you mean 'dy_d'?"},
        BadSeries{"ParameterNotATable", "[sweep]\nparameter = \"intruder.dy_d\"\nvalues = [1]\n",
                  "sweep.parameter", 12, "did you mean 'intruders'?"},
        BadSeries{"NoValues", "[sweep]\nparameter = \"run.seed\"\n", "sweep.parameter", 12,
                  "needs sweep.values"},
        BadSeries{"EmptyValues", "[sweep]\nparameter = \"run.seed\"\nvalues = []\n", "sweep.values",
                  13, "at least one"},
        BadSeries{"BadValueInOneCase",
                  "[sweep]\nparameter = \"intruders.dy_d\"\nvalues = [2.0,\n -1.0]\n",
                  "intruders.dy_d", 14, "case 'dy_d=-1': "},
        BadSeries{"WrongTypeInOneCase",
                  "[sweep]\nparameter = \"run.seed\"\nvalues = [1, \"two\"]\n", "run.seed", 13,
                  "case 'seed=two': "},
        BadSeries{"ZipLengths", "[sweep.zip]\nintruders.dy_d = [2.0, 3.0]\nrun.seed = [1]\n",
                  "sweep.zip.run.seed", 13, "holds 1 values, but sweep.zip.intruders.dy_d holds 2"},
        BadSeries{"ZipNotArray", "[sweep.zip]\nrun.seed = 1\n", "sweep.zip.run.seed", 12,
                  "expected an array of values"},
        BadSeries{"ZipUnknownKey", "[sweep.zip]\nrun.sed = [1]\n", "sweep.zip.run.sed", 12,
                  "did you mean 'seed'?"},
        BadSeries{"NamesCount",
                  "[sweep]\nparameter = \"run.seed\"\nvalues = [1, 2]\nnames = [\"a\"]\n",
                  "sweep.names", 14, "holds 1 names for 2 cases"},
        BadSeries{"DuplicateNames",
                  "[sweep]\nparameter = \"run.seed\"\nvalues = [1, 2]\nnames = [\"a\", \"a\"]\n",
                  "sweep.names", 13, "two cases are named 'a'"},
        BadSeries{"ReservedName", "[[sweep.case]]\nname = \"logs\"\n", "sweep.case.name", 12,
                  "cannot name a run directory"},
        BadSeries{"SlashInName", "[[sweep.case]]\nname = \"a/b\"\n", "sweep.case.name", 12,
                  "cannot name a run directory"},
        BadSeries{"CaseWithoutName", "[[sweep.case]]\nrun.seed = 2\n", "sweep.case.name", 11,
                  "case 1 has no name"},
        BadSeries{"UnknownKeyInCase", "[[sweep.case]]\nname = \"a\"\nrun.sed = 2\n", "run.sed", 13,
                  "did you mean 'seed'?"},
        BadSeries{"ProductCaseSetsTheSweptKey",
                  "[sweep]\nparameter = \"run.seed\"\nvalues = [1, 2]\n"
                  "[[sweep.case]]\nname = \"a\"\n[[sweep.case]]\nname = \"b\"\nrun.seed = 3\n",
                  "sweep.case.run.seed", 16,
                  "case 'b' sets run.seed, which sweep.parameter sweeps"},
        BadSeries{"ProductWithNames",
                  "[sweep]\nparameter = \"run.seed\"\nvalues = [1]\nnames = [\"x\"]\n"
                  "[[sweep.case]]\nname = \"a\"\n",
                  "sweep.names", 14, "each [[sweep.case]] has its own name"},
        BadSeries{"ConflictInCase", "[[sweep.case]]\nname = \"a\"\nintruders.dy = 0.03\n",
                  "intruders.dy_d", 8, "case 'a': "}),
    [](const ::testing::TestParamInfo<BadSeries>& info) { return info.param.label; });

TEST(Series, SweepMustBeATable) {
  const InputError e = refusal("sweep = 3\n" + kBase);
  EXPECT_EQ(e.key(), "sweep");
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.what(), HasSubstr("expected a table [sweep], got an integer"));
}

TEST(Series, SetCannotChangeTheSweep) {
  const InputError e =
      refusal(kBase + "[sweep]\nparameter = \"run.seed\"\nvalues = [1]\n", {"sweep.values=[2]"});
  EXPECT_EQ(e.key(), "sweep");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("--set cannot change the [sweep] table"));
}

TEST(Series, ABadSetNamesTheCaseAndLineZero) {
  const InputError e =
      refusal(kBase + "[sweep]\nparameter = \"run.seed\"\nvalues = [1]\n", {"run.duration=-1"});
  EXPECT_EQ(e.key(), "run.duration");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("(given by --set)"));
}

// The study's series (scenes/paper/) read, with as many cases as docs/physical-setup.md lists.
TEST(Series, PaperSeriesHaveThePapersCases) {
  const std::string dir = std::string(GRANBOX_SOURCE_DIR) + "/scenes/paper/";
  const std::map<std::string, std::size_t> expected = {{"single_velocity.toml", 1},
                                                       {"duo_velocity_dy.toml", 11},
                                                       {"thrust_type_I.toml", 10},
                                                       {"thrust_type_II.toml", 6},
                                                       {"thrust_type_III.toml", 3},
                                                       {"thrust_type_IV.toml", 5},
                                                       {"packing_fraction.toml", 4},
                                                       {"sensitivity.toml", 4},
                                                       {"thrust_map.toml", 48},
                                                       {"velocity_decisive.toml", 48},
                                                       {"velocity_decisive_long.toml", 48},
                                                       {"dt_study.toml", 12}};
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(expected.count(name)) << name << " has no expected case count here";
    const Series s = read_series_file(entry.path().string());
    EXPECT_EQ(s.cases.size(), expected.at(name)) << name;
    ++files;
  }
  EXPECT_EQ(files, expected.size());
  // (Dy - d_int)/d_int = 0 ... 5 of the constant-velocity series.
  const Series duo = read_series_file(dir + "duo_velocity_dy.toml");
  const double gaps[] = {0, 0.25, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5};
  for (int k = 0; k < 11; ++k)
    EXPECT_NEAR((duo.cases[k].scene.intruders.dy - kDiameter) / kDiameter, gaps[k], 1e-12);
  // Type III: three grain initialisations.
  const Series iii = read_series_file(dir + "thrust_type_III.toml");
  EXPECT_NE(iii.cases[0].scene.run.seed, iii.cases[1].scene.run.seed);
  EXPECT_NE(iii.cases[1].scene.run.seed, iii.cases[2].scene.run.seed);
}

// Damaged series files read or raise InputError: never another exception, never a crash.
TEST(SeriesFuzz, DamagedSeriesReadOrRaiseInputError) {
  const std::string alphabet = "=[]\"'.,#0123456789eE-+ \nabcxyz_{}";
  std::mt19937 rng(2026);
  int refused = 0, read = 0;
  for (const char* file : {"sensitivity.toml", "thrust_type_I.toml", "duo_velocity_dy.toml"}) {
    std::ifstream in(std::string(GRANBOX_SOURCE_DIR) + "/scenes/paper/" + file);
    std::ostringstream original;
    original << in.rdbuf();
    ASSERT_FALSE(original.str().empty()) << file;
    for (int trial = 0; trial < 400; ++trial) {
      std::string text = original.str();
      for (int e = 0, edits = 1 + static_cast<int>(rng() % 3); e < edits; ++e) {
        const std::size_t at = rng() % text.size();
        if (rng() % 2)
          text.erase(at, 1);
        else
          text[at] = alphabet[rng() % alphabet.size()];
      }
      try {
        const Series series = read_series_string(text, "fuzz.toml");
        EXPECT_FALSE(series.cases.empty());
        ++read;
      } catch (const InputError& e) {
        ++refused;
        EXPECT_GE(e.line(), 0);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
      }
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(read, 100);
}

}  // namespace
}  // namespace granbox
