granbox_add_test(NAME cli_test SOURCES cli_test.cpp bad_input_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(cli_test granbox)
