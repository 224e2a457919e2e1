// RunSpec::engines (core/engine_settings.h): each engine's settings held by type, defaults until
// set, copied deeply, and equal when they hold the same values (one never set = its defaults).
#include "core/engine_settings.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace {

struct Alpha {
  double dt = 1.0;
  bool operator==(const Alpha&) const = default;
};
struct Beta {
  std::string law = "a";
  bool operator==(const Beta&) const = default;
};

TEST(EngineSettings, UnsetSettingsReadAsTheirDefaults) {
  const granbox::EngineSettings none;
  EXPECT_EQ(none.get<Alpha>().dt, 1.0);
  EXPECT_EQ(none.get<Beta>().law, "a");
}

TEST(EngineSettings, EachTypeHasItsOwnEntry) {
  granbox::EngineSettings s;
  s.get<Alpha>().dt = 2.0;
  s.get<Beta>().law = "b";
  EXPECT_EQ(s.get<Alpha>().dt, 2.0);
  EXPECT_EQ(std::as_const(s).get<Beta>().law, "b");
}

TEST(EngineSettings, CopiesAreDeepAndEqualityIsByValue) {
  granbox::EngineSettings a;
  a.get<Alpha>().dt = 2.0;
  granbox::EngineSettings b = a;
  EXPECT_EQ(a, b);
  b.get<Alpha>().dt = 3.0;
  EXPECT_EQ(a.get<Alpha>().dt, 2.0);
  EXPECT_NE(a, b);
  b = a;
  EXPECT_EQ(b.get<Alpha>().dt, 2.0);
}

TEST(EngineSettings, AnEntryAtItsDefaultsEqualsNoEntry) {
  granbox::EngineSettings set, unset;
  set.get<Beta>();  // made with its defaults
  EXPECT_EQ(set, unset);
  EXPECT_EQ(unset, set);
  set.get<Beta>().law = "c";
  EXPECT_NE(set, unset);
  EXPECT_NE(unset, set);
}

}  // namespace
