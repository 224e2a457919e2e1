granbox_add_test(NAME cli_test SOURCES cli_test.cpp bad_input_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(cli_test granbox)

granbox_add_test(NAME sweep_cli_test SOURCES sweep_test.cpp
  LIBS granbox_scene nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(sweep_cli_test granbox)
