# Benchmark programs (one .cmake list per area); figures go to bench/RESULTS.md.
foreach(area prep box2d dem measure render)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
