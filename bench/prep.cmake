# Packing preparation benchmark: prepares the paper's cells and prints seconds.
add_executable(prep_bench ${CMAKE_CURRENT_LIST_DIR}/prep_bench.cpp)
target_link_libraries(prep_bench PRIVATE granbox_prep)
