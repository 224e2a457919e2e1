add_executable(granbox main.cpp scene_commands.cpp run_command.cpp run_loop.cpp)
target_include_directories(granbox PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granbox PRIVATE granbox_scene granbox_prep granbox_engines granbox_measure
  granbox_output CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
