# dem engine benchmark: particle-steps per CPU-second on the 0.4 m x 0.4 m, phi = 0.76 cell
# with basal friction, 1 and 2 threads in one run (bench/RESULTS.md, "dem engine").
add_executable(dem_bench ${CMAKE_CURRENT_LIST_DIR}/dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE granbox_dem granbox_engines granbox_prep granbox_core)

# Peer comparison (granbox side); bench/peers/run_liggghts_comparison.sh runs both peers.
add_executable(dem_peer ${CMAKE_CURRENT_LIST_DIR}/peers/dem_peer.cpp)
target_include_directories(dem_peer PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(dem_peer PRIVATE granbox_dem granbox_engines granbox_core)
target_include_directories(dem_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR})
