# The only code that includes <box2d/...>.
add_library(granbox_box2d STATIC
  box2d_checkpoint.cpp
  box2d_engine.cpp
  box2d_freeze.cpp
  box2d_readout.cpp
  contact_impulses.cpp
  contact_readout.cpp
  pair_listener.cpp
  world_builder.cpp)
target_link_libraries(granbox_box2d PUBLIC granbox_core PRIVATE box2d::box2d)
