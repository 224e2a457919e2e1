if(GRANBOX_FUZZ)
  # libFuzzer target (clang only), built by scripts/fuzz.sh.
  add_executable(scene_fuzz scene_fuzz.cpp)
  target_compile_options(scene_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(scene_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(scene_fuzz PRIVATE granbox_scene granbox_prep)
else()
  # Replays the corpus and every saved crash input in the default suite.
  granbox_add_test(NAME fuzz_regression_test SOURCES regression_test.cpp
    LIBS granbox_scene granbox_prep)
endif()
