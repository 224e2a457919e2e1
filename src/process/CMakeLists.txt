# granbox_process: this executable, the stop signals and the child processes (process.h).
add_library(granbox_process STATIC process.cpp)
target_include_directories(granbox_process PUBLIC ${PROJECT_SOURCE_DIR}/src)
