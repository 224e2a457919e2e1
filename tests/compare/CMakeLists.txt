# The compare suite (docs/compare.md): box2d against dem on small cells, default suite. Too
# slow under the sanitizers: label compare_nosan (one label; the asan preset's exclude regex
# "long|nosan" matches it); compare_verdict_test runs the same code there.
granbox_add_test(NAME compare_suite_test SOURCES compare_suite_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS compare_nosan TIMEOUT 900)
add_dependencies(compare_suite_test granbox)
granbox_add_test(NAME compare_verdict_test SOURCES compare_verdict_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(compare_verdict_test granbox)
granbox_add_test(NAME compare_paper_test SOURCES compare_paper_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS long TIMEOUT 7200)
add_dependencies(compare_paper_test granbox)
