# One static library per layer; explicit file lists (no globs).
add_library(granbox_core STATIC core/scene.cpp core/atomic_file.cpp)
target_include_directories(granbox_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granbox_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

add_subdirectory(scene)
add_subdirectory(prep)
add_subdirectory(engines)
add_subdirectory(measure)
add_subdirectory(output)
add_subdirectory(app)
