add_subdirectory(box2d)
add_subdirectory(dem)

# The registry (registry.cpp: one row per engine) above the engines; the interface (engine.h)
# is a header the engine folders include, so nothing in them links back up to this library.
add_library(granbox_engines STATIC registry.cpp)
target_link_libraries(granbox_engines PUBLIC granbox_core PRIVATE granbox_box2d granbox_dem)
