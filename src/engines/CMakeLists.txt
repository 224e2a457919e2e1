add_subdirectory(box2d)
add_subdirectory(dem)

# The registry (registry.cpp: one row per engine) above the engines; the interface (engine.h)
# is a header the engine folders include, so nothing in them links back up to this library.
# The rows register with the scene format (scene/engine_catalogue.h) from a static initialiser,
# so programs link the registry whole through granbox_engines: every program that reads scenes
# links it, and nothing needs to call into registry.cpp for its rows to be there.
add_library(granbox_engine_registry STATIC registry.cpp)
target_link_libraries(granbox_engine_registry PUBLIC granbox_core granbox_scene
  PRIVATE granbox_box2d granbox_dem)
add_library(granbox_engines INTERFACE)
target_link_libraries(granbox_engines INTERFACE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,granbox_engine_registry>")
