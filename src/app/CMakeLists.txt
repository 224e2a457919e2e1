# granbox_app: the command line (main.cpp parses; one *_command.cpp per subcommand), as a
# library so tests can link it. The roles it calls live beside it: src/run (one run),
# src/sweep, src/compare, src/process (this executable, signals, child processes).
add_library(granbox_app STATIC scene_commands.cpp run_command.cpp command_support.cpp
  analyze_command.cpp render_command.cpp sweep_command.cpp report_command.cpp
  compare_command.cpp install_paths.cpp options.cpp)
# What granbox ships beside the binary (install_paths.h): installed, <bin>/../share/granbox;
# an executable in the build tree reads the source tree's python/ and scripts/.
file(RELATIVE_PATH granbox_data_from_bin "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/granbox")
set_source_files_properties(install_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRANBOX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";GRANBOX_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";GRANBOX_DATA_FROM_BIN=\"${granbox_data_from_bin}\"")
target_include_directories(granbox_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granbox_app PUBLIC CLI11::CLI11 granbox_run granbox_sweep granbox_compare granbox_process
  granbox_scene granbox_prep granbox_engines granbox_measure granbox_output granbox_dumps
  nlohmann_json::nlohmann_json Threads::Threads)

if(GRANBOX_BUILD_RENDER)
  target_link_libraries(granbox_app PUBLIC granbox_render)
endif()

add_executable(granbox main.cpp)
if(GRANBOX_BUILD_RENDER)
  # OSMesa's own allocations live until exit; the hook keeps LeakSanitizer on our code.
  target_sources(granbox PRIVATE ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
endif()
target_link_libraries(granbox PRIVATE granbox_app CLI11::CLI11)
install(TARGETS granbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
