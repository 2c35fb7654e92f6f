sptune_add_test(nn_tests SOURCES mlp_test.cpp mlp_lm_training_test.cpp fk_network_test.cpp LIBS sptune_core)
