# One static library per layer; explicit file lists (no globs).
add_library(granbox_core STATIC core/scene.cpp core/atomic_file.cpp core/bounded_read.cpp
                                core/doc_blocks.cpp)
target_include_directories(granbox_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granbox_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(granbox_core PUBLIC GRANBOX_VERSION="${PROJECT_VERSION}")

add_subdirectory(scene)
add_subdirectory(prep)
add_subdirectory(engines)
add_subdirectory(measure)
add_subdirectory(output)
add_subdirectory(process)
add_subdirectory(run)
add_subdirectory(compare)
add_subdirectory(sweep)
add_subdirectory(app)
