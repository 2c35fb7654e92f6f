# sptune_nn: neural networks (the sliding network of the NFSMC, the MLP and
# its L-BFGS (NLopt) and Levenberg-Marquardt training, neural forward
# kinematics). Includes config/ and model/, never fuzzy/. Levenberg-Marquardt
# runs in a plugin over Ceres (ceres_lm/, loaded with dlopen on first use):
# Ceres and its dependencies are not linked into sptune_nn.
sptune_lib_folder(nn
  two_layer_network.cpp
  sliding_network.cpp
  mlp.cpp
  mlp_training.cpp
  mlp_lm_training.cpp
  lm_plugin.cpp
  fk_network.cpp
  fk_training.cpp
  network_forward_kinematics.cpp
)
target_link_libraries(sptune_nn PUBLIC sptune_model PRIVATE NLopt::nlopt OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
add_subdirectory(ceres_lm)
add_dependencies(sptune_nn sptune_ceres_lm)  # whatever can train with it finds it built
set_property(SOURCE lm_plugin.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SPTUNE_LM_PLUGIN_BUILT="$<TARGET_FILE:sptune_ceres_lm>"
             SPTUNE_LM_PLUGIN_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/sptune/sptune_ceres_lm.so")
