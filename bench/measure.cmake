# Measurement cost per sample on a ~7,900-grain lattice snapshot with contacts (network over
# three regions, chains, trajectories, cavity, fields, dumps). Figures: bench/RESULTS.md,
# section "measurements".
add_executable(measure_bench ${CMAKE_CURRENT_LIST_DIR}/measure_bench.cpp)
target_link_libraries(measure_bench PRIVATE granbox_measure granbox_dumps)
