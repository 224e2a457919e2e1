# box2d engine benchmark: steps scenes/single_velocity.toml and prints ms/step, simulated
# seconds per wall second and Box2D's own profile. Figures: bench/RESULTS.md.
add_executable(box2d_bench ${CMAKE_CURRENT_LIST_DIR}/box2d_bench.cpp)
target_link_libraries(box2d_bench PRIVATE granbox_box2d granbox_engines granbox_scene granbox_prep)
target_compile_definitions(box2d_bench PRIVATE GRANBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
