# Tests for render: pixels of small known scenes, PNG round trip, frame sink, frame schedule.
granbox_add_test(NAME render_test
  SOURCES render_cpu_test.cpp render_pixels_test.cpp frame_sink_test.cpp deflate_runs_test.cpp ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp
  LIBS granbox_render)
# stb_image (the independent PNG decoder) is compiled header-only inside the test.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB_FOR_TESTS REQUIRED stb)
target_include_directories(render_test PRIVATE ${STB_FOR_TESTS_INCLUDE_DIRS})
