# granbox_app: the commands and the run loop, as a library so tests can link them.
add_library(granbox_app STATIC scene_commands.cpp run_command.cpp run_loop.cpp runaway.cpp
  intruder_table.cpp command_support.cpp
  checkpoint.cpp analyze_command.cpp frames.cpp
  render_command.cpp sweep_command.cpp sweep_local.cpp sweep_case.cpp sweep_dir.cpp
  report_command.cpp compare.cpp compare_command.cpp install_paths.cpp)
# What granbox ships beside the binary (install_paths.h): installed, <bin>/../share/granbox;
# an executable in the build tree reads the source tree's python/ and scripts/.
file(RELATIVE_PATH granbox_data_from_bin "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/granbox")
set_source_files_properties(install_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRANBOX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";GRANBOX_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";GRANBOX_DATA_FROM_BIN=\"${granbox_data_from_bin}\";GRANBOX_VERSION=\"${PROJECT_VERSION}\"")
target_include_directories(granbox_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granbox_app PUBLIC granbox_scene granbox_prep granbox_engines granbox_measure
  granbox_output granbox_dumps nlohmann_json::nlohmann_json Threads::Threads)

if(GRANBOX_BUILD_RENDER)
  target_link_libraries(granbox_app PUBLIC granbox_render)
  target_compile_definitions(granbox_app PRIVATE GRANBOX_HAVE_RENDER)
endif()

add_executable(granbox main.cpp)
if(GRANBOX_BUILD_RENDER)
  # OSMesa's own allocations live until exit; the hook keeps LeakSanitizer on our code.
  target_sources(granbox PRIVATE ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
endif()
target_link_libraries(granbox PRIVATE granbox_app CLI11::CLI11)
install(TARGETS granbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
