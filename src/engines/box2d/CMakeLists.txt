# The only code that includes <box2d/...>.
add_library(granbox_box2d STATIC
  box2d_checkpoint.cpp
  box2d_engine.cpp
  box2d_freeze.cpp
  box2d_readout.cpp
  box2d_settings.cpp
  contact_impulses.cpp
  contact_readout.cpp
  pair_listener.cpp
  world_builder.cpp)
# box2d_settings.cpp declares the run.box2d key table with the scene format's rows.
target_link_libraries(granbox_box2d PUBLIC granbox_core PRIVATE granbox_scene tomlplusplus::tomlplusplus box2d::box2d)
