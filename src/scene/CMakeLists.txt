add_library(granbox_scene STATIC
  engine_catalogue.cpp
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
# The reader takes the engines' names, key tables and scene checks from the rows the engine
# registry registers (engine_catalogue.h); the scene library names and links no engine.
target_link_libraries(granbox_scene PUBLIC granbox_core PRIVATE tomlplusplus::tomlplusplus)
