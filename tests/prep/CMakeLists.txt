granbox_add_test(NAME prep_test
  SOURCES intruder_layout_test.cpp validate_request_test.cpp prepare_packing_test.cpp
          packing_file_test.cpp scene_files_test.cpp full_cell_test.cpp
  LIBS granbox_prep granbox_scene granbox_engines)
