add_library(granbox_output STATIC append_file.cpp snapshot_io.cpp run_output.cpp output_record.cpp
  snapshot_files.cpp)
target_link_libraries(granbox_output PUBLIC granbox_core PRIVATE nlohmann_json::nlohmann_json)
# Viewer dumps (LAMMPS dump custom/local, VTK) are kept in their own list.
include(${CMAKE_CURRENT_SOURCE_DIR}/dumps.cmake OPTIONAL)
