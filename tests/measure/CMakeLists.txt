# Tests for measure (src/measure) and the viewer dumps (src/output/dumps.cmake).
granbox_add_test(NAME measure_test
  SOURCES network_test.cpp chains_test.cpp statistics_test.cpp drag_test.cpp
          trajectories_test.cpp cavity_fields_test.cpp observer_test.cpp dumps_test.cpp
          drag_measure_test.cpp
  LIBS granbox_measure granbox_dumps granbox_output)
