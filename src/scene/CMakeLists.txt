add_library(granbox_scene STATIC
  key_table.cpp
  nearest_name.cpp
  scene_document.cpp
  scene_format_doc.cpp
  scene_io.cpp
  scene_keys.cpp
  scene_materials.cpp
  scene_reader.cpp
  scene_tables.cpp
  scene_writer.cpp
  sweep.cpp
  toml_access.cpp)
# The reader takes engine and law names and the engines' scene checks from the engine registry
# (engines/registry.h names no engine type; the rows link the engines in).
target_link_libraries(granbox_scene PUBLIC granbox_core PRIVATE granbox_engines
  tomlplusplus::tomlplusplus)
