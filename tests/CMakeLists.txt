# granbox_add_test(NAME name SOURCES a.cpp ... LIBS lib ... [LABELS l ...] [TIMEOUT s])
# One GoogleTest executable per area; each TEST becomes a ctest test.
# Label "long" marks physics runs that the default suite (and CI) skips.
function(granbox_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  target_include_directories(${T_NAME} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})  # support/
  target_compile_definitions(${T_NAME} PRIVATE
    GRANBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRANBOX_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# Areas whose tests are built (all by default; a developer may narrow it while iterating).
set(GRANBOX_TEST_AREAS "unit;scene;prep;engines;measure;cli;render;fuzz;reliability;compare" CACHE STRING
  "test areas to build (subdirectories of tests/)")
foreach(area IN LISTS GRANBOX_TEST_AREAS)
  if(area STREQUAL "render" AND NOT GRANBOX_BUILD_RENDER)
    continue()
  endif()
  add_subdirectory(${area})
endforeach()
