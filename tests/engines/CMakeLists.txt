add_subdirectory(box2d)
add_subdirectory(dem)
