# sptune_nn: neural networks (the sliding network of the NFSMC, the MLP and
# its L-BFGS training, neural forward kinematics). Includes config/ and
# model/, never fuzzy/.
sptune_lib_folder(nn
  two_layer_network.cpp
  sliding_network.cpp
  mlp.cpp
  mlp_training.cpp
  fk_network.cpp
  fk_training.cpp
  network_forward_kinematics.cpp
)
target_link_libraries(sptune_nn PUBLIC sptune_model PRIVATE NLopt::nlopt OpenMP::OpenMP_CXX)
