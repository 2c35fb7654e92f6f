# sptune_sim: the sampled closed loop (RK4, CVODE and ARKODE plant, leg sensors),
# trajectories, metrics and traces. Includes everything up to control/;
# SUNDIALS stays inside.
sptune_lib_folder(sim
  sundials_context.cpp
  cvode_integrator.cpp
  arkode_erk_integrator.cpp
  # the sampled closed loop
  rk4_integrator.cpp
  plant_ode.cpp
  sim_options.cpp
  leg_sensor.cpp
  state_estimator.cpp
  control_log.cpp
  closed_loop.cpp
  # trajectories, metrics and traces
  ch5_trajectory.cpp
  helix_trajectory.cpp
  step_trajectory.cpp
  custom_trajectory.cpp
  circle_trajectory.cpp
  pose_table.cpp
  trajectory_spec.cpp
  dof_name.cpp
  metrics_options.cpp
  metrics_accumulator.cpp
  force_spectrum.cpp
  trace_recorder.cpp
)
target_link_libraries(sptune_sim PUBLIC sptune_control PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared)
