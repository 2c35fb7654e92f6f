sptune_add_test(cli_tests SOURCES cli_test.cpp design_cli_test.cpp crash_safety_test.cpp bad_input_matrix_test.cpp compare_lmi_cli_test.cpp reproduce_cli_test.cpp fuzzy_cli_test.cpp nfsmc_cli_test.cpp fk_cli_test.cpp verify_cli_test.cpp mpi_cli_test.cpp sampled_design_cli_test.cpp validate_agreement_test.cpp gains_scenario_cli_test.cpp reproduce_interrupted_test.cpp export_readback_test.cpp committed_designs_test.cpp every_controller_design_test.cpp full_disk_test.cpp report_cli_test.cpp
                        run_command.cpp LIBS sptune_optim sptune_core
                # whole-program runs (the quick studies) take minutes under AddressSanitizer
                TIMEOUT 600)
add_dependencies(cli_tests sptune)
target_compile_definitions(cli_tests PRIVATE
  SPTUNE_EXE="$<TARGET_FILE:sptune>"
  SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPTUNE_CXX="${CMAKE_CXX_COMPILER}")
if(SPTUNE_SANITIZE)
  target_compile_definitions(cli_tests PRIVATE SPTUNE_SANITIZED=1)
endif()

# sptune beside busy processes (bench/thread_sharing.py) is a benchmark, run by
# hand: on 2 cores its short form gave wall/CPU from 2.5 to 4.0 on the same
# build and an idle machine, too noisy for a pass/fail test (docs/user-guide.md).
