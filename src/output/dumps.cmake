# Viewer dumps: LAMMPS/LIGGGHTS dump custom + dump local (OVITO), VTK XML PolyData (ParaView).
add_library(granbox_dumps STATIC
  ${CMAKE_CURRENT_LIST_DIR}/lammps_dump.cpp ${CMAKE_CURRENT_LIST_DIR}/vtk_dump.cpp
  ${CMAKE_CURRENT_LIST_DIR}/viewer_dumps.cpp)
target_link_libraries(granbox_dumps PUBLIC granbox_core PRIVATE granbox_output)
