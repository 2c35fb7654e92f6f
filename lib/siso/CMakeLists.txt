# sptune_siso: the single-input benchmarks (Choi's plant with ISMC, the
# pendulum with SMC/FSMC/NFSMC). Includes everything up to sim/, never
# scenario/.
sptune_lib_folder(siso
  choi_plant.cpp
  siso_ismc.cpp
  siso_simulation.cpp
  ideal_sliding_motion.cpp
  pendulum_plant.cpp
  pendulum_sliding_control.cpp
  pendulum_simulation.cpp
)
target_link_libraries(sptune_siso PUBLIC sptune_sim)
