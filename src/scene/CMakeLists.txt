add_library(granbox_scene STATIC scene_io.cpp)
target_link_libraries(granbox_scene PUBLIC granbox_core PRIVATE tomlplusplus::tomlplusplus)
