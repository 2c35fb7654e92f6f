# sptune_nn: neural networks (the sliding network of the NFSMC, the MLP and
# its L-BFGS (NLopt) and Levenberg-Marquardt (Ceres) training, neural forward kinematics). Includes config/ and
# model/, never fuzzy/.
sptune_lib_folder(nn
  two_layer_network.cpp
  sliding_network.cpp
  mlp.cpp
  mlp_training.cpp
  mlp_lm_training.cpp
  fk_network.cpp
  fk_training.cpp
  network_forward_kinematics.cpp
)
target_link_libraries(sptune_nn PUBLIC sptune_model PRIVATE NLopt::nlopt Ceres::ceres OpenMP::OpenMP_CXX)
