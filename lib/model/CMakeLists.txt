# sptune_model: the platform (kinematics, dynamics, actuators, disturbance),
# the reference sample, seeded random streams. Includes config/ and base/.
sptune_lib_folder(model
  rotation.cpp
  platform_spec.cpp
  platform.cpp
  leg_kinematics.cpp
  forward_kinematics.cpp
  platform_dynamics.cpp
  disturbance.cpp
)
target_link_libraries(sptune_model PUBLIC sptune_config sptune_base Eigen3::Eigen)
