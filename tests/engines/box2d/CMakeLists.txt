# box2d engine tests: analytic single-body and two-body checks, a dense block, determinism.
granbox_add_test(NAME box2d_engine_test
  SOURCES basal_test.cpp drive_test.cpp contact_test.cpp block_test.cpp freeze_test.cpp
  LIBS granbox_box2d granbox_engines granbox_core)
granbox_add_test(NAME box2d_checkpoint_test
  SOURCES checkpoint_test.cpp
  LIBS granbox_box2d granbox_engines granbox_core)
