add_subdirectory(box2d)
add_subdirectory(dem)

add_library(granbox_engines STATIC engine.cpp)
target_link_libraries(granbox_engines PUBLIC granbox_core PRIVATE granbox_box2d granbox_dem)
