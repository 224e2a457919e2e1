if(GRANBOX_FUZZ)
  # libFuzzer targets (clang only), built by scripts/fuzz.sh: the scene reader, and the
  # checkpoint, packing and snapshot readers (readers.cpp).
  foreach(target scene checkpoint packing snapshot)
    add_executable(${target}_fuzz ${target}_fuzz.cpp readers.cpp)
    target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target}_fuzz PRIVATE granbox_app granbox_scene granbox_prep)
  endforeach()
else()
  # Replays every corpus and every saved crash input in the default suite.
  granbox_add_test(NAME fuzz_regression_test SOURCES regression_test.cpp readers.cpp
    LIBS granbox_app granbox_scene granbox_prep)
endif()
