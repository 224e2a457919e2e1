# Renderer benchmark: 10k disks + 15k chain segments at 1920x1080; prints render, readback and
# PNG encode times and end-to-end frames/s. Figures: bench/RESULTS.md, section "renderer".
if(TARGET granbox_render)
  add_executable(render_bench ${CMAKE_CURRENT_LIST_DIR}/render_bench.cpp)
  target_link_libraries(render_bench PRIVATE granbox_render granbox_output)
endif()
