#pragma once
// The names of the scene format's enumerated values, in the order of the enums of
// core/scene.h (index = enum value). Engine and law names are not here: the scene reader
// takes them from the engine rows (engine_catalogue.h) and the engines.
#include <string_view>
#include <vector>

namespace granbox::scene_detail {

inline const std::vector<std::string_view>& split_names() {
  static const std::vector<std::string_view> names = {"area", "count"};
  return names;
}
inline const std::vector<std::string_view>& arrangement_names() {
  static const std::vector<std::string_view> names = {"single",   "type_I",  "type_II",
                                                      "type_III", "type_IV", "list"};
  return names;
}
inline const std::vector<std::string_view>& driving_mode_names() {
  static const std::vector<std::string_view> names = {"velocity", "thrust"};
  return names;
}

}  // namespace granbox::scene_detail
