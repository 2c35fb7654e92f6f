sptune_add_test(sim_tests
  SOURCES ch5_trajectory_test.cpp helix_trajectory_test.cpp step_trajectory_test.cpp custom_trajectory_test.cpp
          trajectory_spec_test.cpp metrics_test.cpp trace_recorder_test.cpp leg_sensor_network_test.cpp
          cvode_integrator_test.cpp arkode_erk_integrator_test.cpp plausibility_test.cpp circle_and_csv_trajectory_test.cpp soak_test.cpp
  LIBS sptune_core)
target_compile_definitions(sim_tests PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
# Its own binary: it replaces the global operator new to count allocations.
sptune_add_test(sim_no_allocation_tests SOURCES no_allocation_test.cpp LIBS sptune_core)
target_compile_definitions(sim_no_allocation_tests PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
