sptune_add_test(optim_tests SOURCES lqr_test.cpp lmi_test.cpp choi_lmi_test.cpp siso_design_problems_test.cpp fixed_step_certificate_test.cpp
                reproduction_report_test.cpp verify_test.cpp design_parameter_path_test.cpp robust_design_test.cpp design_parts_test.cpp base_seed_test.cpp front_choice_test.cpp claim_rule_test.cpp LIBS sptune_studies sptune_optim)
target_compile_definitions(optim_tests PRIVATE SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
