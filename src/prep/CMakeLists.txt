add_library(granbox_prep STATIC
  grain_counts.cpp
  intruder_layout.cpp
  packing_checks.cpp
  packing_file.cpp
  packing_prep.cpp
  random_placement.cpp
  soft_disks.cpp
  validate_request.cpp)
target_link_libraries(granbox_prep PUBLIC granbox_core)
