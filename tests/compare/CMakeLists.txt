# The compare suite (docs/compare.md): box2d against dem on small cells, default suite.
granbox_add_test(NAME compare_suite_test SOURCES compare_suite_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 900)
add_dependencies(compare_suite_test granbox)
