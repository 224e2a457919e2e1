#pragma once
// Tests that read our files with independent readers (LAMMPS, VTK, ffmpeg) skip when the reader
// is absent, unless GRANBOX_REQUIRE_READERS is set (CI, .ci/run): scripts/install-test-tools.sh
// should then have installed it, and the test fails instead of skipping.
#include <gtest/gtest.h>

#include <cstdlib>

// In a TEST body: skips (or, with GRANBOX_REQUIRE_READERS, fails) with `why`.
#define GRANBOX_READER_MISSING(why)                                                \
  do {                                                                             \
    if (std::getenv("GRANBOX_REQUIRE_READERS"))                                    \
      FAIL() << why                                                                \
             << " (GRANBOX_REQUIRE_READERS is set: scripts/install-test-tools.sh " \
                "should have installed it)";                                       \
    GTEST_SKIP() << why;                                                           \
  } while (0)
