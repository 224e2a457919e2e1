granbox_add_test(NAME scene_test
  SOURCES scene_defaults_test.cpp scene_errors_test.cpp scene_override_test.cpp
          scene_files_test.cpp scene_format_doc_test.cpp scene_fuzz_test.cpp sweep_test.cpp
  LIBS granbox_scene granbox_engines tomlplusplus::tomlplusplus)
