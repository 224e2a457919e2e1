add_library(granbox_dem STATIC dem_engine.cpp)
target_link_libraries(granbox_dem PUBLIC granbox_core PRIVATE OpenMP::OpenMP_CXX)
