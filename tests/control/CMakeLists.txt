sptune_add_test(control_tests SOURCES closed_loop_test.cpp controller_registry_test.cpp hybrid_sync_smc_test.cpp hybrid_sync_smc_sliding_test.cpp
                        fuzzy_controllers_test.cpp task_nfsmc_test.cpp joint_ismc_test.cpp
                        pose_free_sensing_test.cpp switching_margin_test.cpp
                LIBS sptune_core)
target_compile_definitions(control_tests PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
