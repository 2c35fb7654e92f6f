# Sources of lib/control, included by lib/CMakeLists.txt.
set(SPTUNE_CONTROL_SOURCES
  control/controller.cpp
  control/task_space_law.cpp
  control/controller_registry.cpp
  control/independent_pid.cpp
  control/task_smc.cpp
  control/task_ismc.cpp
  control/joint_ismc.cpp
  control/computed_torque_pd.cpp
  control/hybrid_sync_smc.cpp
  control/fuzzy_switching.cpp
  control/task_fsmc.cpp
  control/task_fsmc_pi.cpp
  control/fuzzy_pid.cpp
  control/task_nfsmc.cpp
)
