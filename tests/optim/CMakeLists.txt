sptune_add_test(optim_tests SOURCES lqr_test.cpp lmi_test.cpp choi_lmi_test.cpp siso_design_problems_test.cpp LIBS sptune_optim)
