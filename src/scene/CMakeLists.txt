add_library(granbox_scene STATIC
  nearest_name.cpp
  scene_document.cpp
  scene_io.cpp
  scene_keys.cpp
  scene_materials.cpp
  scene_reader.cpp
  scene_writer.cpp
  sweep.cpp
  toml_access.cpp)
target_link_libraries(granbox_scene PUBLIC granbox_core PRIVATE tomlplusplus::tomlplusplus)
