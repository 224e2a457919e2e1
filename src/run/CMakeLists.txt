# granbox_run: one run of a scene: the loop (stepping, end conditions, summary), checkpoints,
# runaway detection, and the run's own observers (intruders.csv, frames).
add_library(granbox_run STATIC run_loop.cpp checkpoint.cpp runaway.cpp intruder_table.cpp
  engine_table.cpp resumable_csv.cpp run_snapshots.cpp
  frames.cpp)
target_include_directories(granbox_run PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granbox_run PUBLIC granbox_scene granbox_prep granbox_engines
  granbox_measure granbox_output granbox_dumps nlohmann_json::nlohmann_json)
if(GRANBOX_BUILD_RENDER)
  target_link_libraries(granbox_run PUBLIC granbox_render)
  target_compile_definitions(granbox_run PRIVATE GRANBOX_HAVE_RENDER)
endif()
