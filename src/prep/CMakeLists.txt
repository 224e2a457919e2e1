add_library(granbox_prep STATIC packing_prep.cpp)
target_link_libraries(granbox_prep PUBLIC granbox_core)
