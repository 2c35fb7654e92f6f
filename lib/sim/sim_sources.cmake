# Sources of lib/sim, included by lib/CMakeLists.txt.
set(SPTUNE_SIM_SOURCES
  sim/cvode_integrator.cpp
  # the sampled closed loop
  sim/rk4_integrator.cpp
  sim/plant_ode.cpp
  sim/sim_options.cpp
  sim/leg_sensor.cpp
  sim/closed_loop.cpp
  # trajectories, metrics and traces
  sim/ch5_trajectory.cpp
  sim/helix_trajectory.cpp
  sim/step_trajectory.cpp
  sim/custom_trajectory.cpp
  sim/trajectory_spec.cpp
  sim/dof_name.cpp
  sim/metrics_options.cpp
  sim/metrics_accumulator.cpp
  sim/trace_recorder.cpp
)
