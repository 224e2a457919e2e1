granbox_add_test(NAME determinism_test SOURCES determinism_test.cpp
  LIBS granbox_engines granbox_prep granbox_scene)
granbox_add_test(NAME runaway_run_test SOURCES runaway_run_test.cpp
  LIBS granbox_app TIMEOUT 600)
# Renders in-process (OSMesa), so it links the suppressions of Mesa's per-context leaks.
granbox_add_test(NAME frames_failure_test
  SOURCES frames_failure_test.cpp ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp
  LIBS granbox_app)
# Resumes, packings and summaries that are never silently wrong, through the command line.
granbox_add_test(NAME trust_test SOURCES trust_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(trust_test granbox)
