granbox_add_test(NAME determinism_test SOURCES determinism_test.cpp
  LIBS granbox_engines granbox_prep granbox_scene)
