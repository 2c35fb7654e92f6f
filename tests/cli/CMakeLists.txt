sptune_add_test(cli_tests SOURCES cli_test.cpp design_cli_test.cpp crash_safety_test.cpp bad_input_matrix_test.cpp compare_lmi_cli_test.cpp reproduce_cli_test.cpp fuzzy_cli_test.cpp nfsmc_cli_test.cpp fk_cli_test.cpp verify_cli_test.cpp mpi_cli_test.cpp
                        run_command.cpp LIBS sptune_core
                # whole-program runs (the quick studies) take minutes under AddressSanitizer
                TIMEOUT 600)
add_dependencies(cli_tests sptune)
target_compile_definitions(cli_tests PRIVATE
  SPTUNE_EXE="$<TARGET_FILE:sptune>"
  SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SPTUNE_SANITIZE)
  target_compile_definitions(cli_tests PRIVATE SPTUNE_SANITIZED=1)
endif()
