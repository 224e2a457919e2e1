add_library(granbox_measure STATIC
  statistics.cpp network.cpp chains.cpp trajectories.cpp cavity.cpp fields.cpp csv.cpp drag_measure.cpp
  observer.cpp observer_tables.cpp observer_summary.cpp analyze.cpp quantities.cpp)
# Depends on core only: snapshot files are read by the app, files written with core's
# atomic write.
target_link_libraries(granbox_measure PUBLIC granbox_core nlohmann_json::nlohmann_json)
