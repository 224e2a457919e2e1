#pragma once
// Exact comparison of two Scenes (the writer must be lossless): every field but source_path,
// by the structs' defaulted operator== (core/scene.h), so a field added later is compared too.
// A difference is shown as the two resolved scenes, line by line.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/scene.h"
#include "scene/scene_io.h"

namespace granbox::testing {

// The lines of the resolved-scene text where a and b differ ("-a" / "+b").
inline std::string scene_difference(const Scene& a, const Scene& b) {
  std::istringstream sa(write_scene_toml(a)), sb(write_scene_toml(b));
  std::string la, lb, out;
  while (true) {
    const bool more_a = static_cast<bool>(std::getline(sa, la));
    const bool more_b = static_cast<bool>(std::getline(sb, lb));
    if (!more_a && !more_b) break;
    if (!more_a) la.clear();
    if (!more_b) lb.clear();
    if (la != lb) out += "-" + la + "\n+" + lb + "\n";
  }
  return out.empty() ? "(the resolved texts agree: a field the writer does not write differs)"
                     : out;
}

// Every field except source_path.
inline void expect_same_scene(const Scene& a, const Scene& b) {
  Scene b_as_a = b;
  b_as_a.source_path = a.source_path;
  EXPECT_TRUE(a == b_as_a) << scene_difference(a, b_as_a);
}

}  // namespace granbox::testing
