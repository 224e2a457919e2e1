# granbox_compare: box2d against dem from two runs' summaries (compare.h; docs/compare.md).
add_library(granbox_compare STATIC compare.cpp)
target_include_directories(granbox_compare PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The measured quantities (names, summary paths, units) come from measure/quantities.h.
target_link_libraries(granbox_compare PUBLIC granbox_core granbox_measure nlohmann_json::nlohmann_json)
