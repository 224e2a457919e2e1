add_subdirectory(box2d)
add_subdirectory(dem)

# The engine and law registries against the scene format (ARCHITECTURE.md, "How to add").
granbox_add_test(NAME engine_registry_test
  SOURCES registry_test.cpp
  LIBS granbox_scene granbox_engines granbox_dem granbox_core tomlplusplus::tomlplusplus)
