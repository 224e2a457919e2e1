# granbox_sweep: a series' sweep directory, the local sweep and sweep-case (docs/sweep.md).
add_library(granbox_sweep STATIC sweep_dir.cpp sweep_local.cpp sweep_case.cpp)
target_include_directories(granbox_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granbox_sweep PUBLIC granbox_scene granbox_process
  nlohmann_json::nlohmann_json Threads::Threads)
