sptune_add_test(siso_tests SOURCES siso_simulation_test.cpp LIBS sptune_core)
