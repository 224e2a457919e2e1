# OSMesa renderer (the only code that includes GL/OSMesa headers). Depends on granbox_core only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

add_library(granbox_render STATIC
  palette.cpp
  view.cpp
  world_layers.cpp
  overlay.cpp
  osmesa_context.cpp
  gl_pipeline.cpp
  renderer.cpp
  png.cpp
  deflate_runs.cpp
  ffmpeg_pipe.cpp
  frame_sink.cpp
  frame_schedule.cpp)
target_include_directories(granbox_render PUBLIC ${PROJECT_SOURCE_DIR})
# stb_easy_font is header-only (static functions), so only stb's include directory is taken
# from pkg-config, not libstb.so. PNG files are written with libdeflate directly (render/png.cpp).
target_include_directories(granbox_render PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(granbox_render
  PUBLIC granbox_core Threads::Threads
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBDEFLATE)
