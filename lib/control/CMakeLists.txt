# sptune_control: the controllers and their registry. Includes config/,
# model/, fuzzy/ and nn/; never the simulation that runs them (sim/).
sptune_lib_folder(control
  controller.cpp
  joint_reference.cpp
  task_space_law.cpp
  controller_registry.cpp
  independent_pid.cpp
  task_smc.cpp
  task_ismc.cpp
  joint_ismc.cpp
  computed_torque_pd.cpp
  hybrid_sync_smc.cpp
  fuzzy_switching.cpp
  task_fsmc.cpp
  task_fsmc_pi.cpp
  fuzzy_pid.cpp
  task_nfsmc.cpp
  switching_margin.cpp
)
target_link_libraries(sptune_control PUBLIC sptune_model sptune_fuzzy sptune_nn)
