sptune_add_test(model_tests
  SOURCES rotation_test.cpp leg_kinematics_test.cpp forward_kinematics_test.cpp platform_spec_test.cpp platform_dynamics_test.cpp energy_conservation_test.cpp actuator_test.cpp
  LIBS sptune_core)
