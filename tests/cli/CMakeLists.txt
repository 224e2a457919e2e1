granbox_add_test(NAME cli_test SOURCES cli_test.cpp bad_input_test.cpp run_outputs_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(cli_test granbox)

granbox_add_test(NAME sweep_cli_test SOURCES sweep_test.cpp
  LIBS granbox_app granbox_scene nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(sweep_cli_test granbox)

# A real one-node Slurm (munged + slurmctld + slurmd on localhost) runs a 3-case sweep;
# skipped (exit 77, with the reason) where Slurm cannot start.
add_test(NAME slurm_sweep_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:granbox>)
set_tests_properties(slurm_sweep_test PROPERTIES SKIP_RETURN_CODE 77 LABELS "unit;slurm"
  TIMEOUT 600 RUN_SERIAL TRUE)

# The Python reader of run and sweep directories (python/granbox_report), on real runs.
if(EXISTS /usr/bin/python3)
  add_test(NAME python_report_test
    COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/python -v)
  set_tests_properties(python_report_test PROPERTIES LABELS "unit" TIMEOUT 300
    ENVIRONMENT "GRANBOX=$<TARGET_FILE:granbox>;PYTHONPATH=${PROJECT_SOURCE_DIR}/python")
endif()

# granbox never deletes or overwrites what it did not write: run/compare --force, analyze -o,
# two cooperating sweeps into one directory.
granbox_add_test(NAME data_safety_test SOURCES data_safety_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(data_safety_test granbox)

# granbox installed into a temporary prefix runs check, run and report from elsewhere.
add_test(NAME install_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_test PROPERTIES LABELS "unit" TIMEOUT 300)

# A hostile file system (FIFOs, devices, sparse files, links outside, foreign snapshots, other
# commands' outputs, bad options): one refusal each, never a hang (issue 38).
granbox_add_test(NAME hostile_fs_test SOURCES hostile_fs_test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(hostile_fs_test granbox)
