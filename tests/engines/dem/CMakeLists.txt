# dem engine tests
granbox_add_test(NAME dem_engine_test
  SOURCES collision_test.cpp basal_test.cpp conservation_test.cpp law_test.cpp golden_test.cpp
          determinism_test.cpp hertz_disk_test.cpp locality_test.cpp work_split_test.cpp
          sleeping_test.cpp hooke_test.cpp walton_braun_test.cpp thread_team_test.cpp
  LIBS granbox_dem granbox_engines granbox_scene granbox_prep granbox_core)
target_include_directories(dem_engine_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dem_engine_test PRIVATE
  GRANBOX_DEM_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden_forces.yaml")

granbox_add_test(NAME dem_engine_long_test
  SOURCES long_determinism_test.cpp
  LIBS granbox_dem granbox_engines granbox_core
  LABELS long)
target_include_directories(dem_engine_long_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
