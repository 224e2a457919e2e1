# The engine by role (dem_engine_impl.h lists them), its set-up, contact list and law registry.
add_library(granbox_dem STATIC
  dem_engine.cpp
  dem_integrator.cpp
  dem_threading.cpp
  dem_readout.cpp
  dem_checkpoint.cpp
  dem_test_hooks.cpp
  dem_setup.cpp
  dem_settings.cpp
  contact_list.cpp
  law_registry.cpp
  thread_team.cpp)
# dem_settings.cpp declares the run.dem key table with the scene format's rows.
target_link_libraries(granbox_dem PUBLIC granbox_core PRIVATE granbox_scene tomlplusplus::tomlplusplus Threads::Threads)
# sqrt without errno handling: same results, no branch to the library call.
target_compile_options(granbox_dem PRIVATE -fno-math-errno)
