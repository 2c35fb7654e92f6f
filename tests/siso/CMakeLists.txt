sptune_add_test(siso_tests SOURCES siso_simulation_test.cpp pendulum_nfsmc_test.cpp LIBS sptune_core)
target_compile_definitions(siso_tests PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
