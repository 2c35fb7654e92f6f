# sptune_ceres_lm: the Levenberg-Marquardt plugin (lib/nn/lm_plugin_abi.h),
# a module that sptune_nn loads with dlopen when a network is trained by
# Levenberg-Marquardt, so Ceres and its dependencies load into that process
# only. It includes nothing of sptune but the C interface.
find_package(Ceres 2.1 REQUIRED)
add_library(sptune_ceres_lm MODULE ceres_lm_plugin.cpp)
target_include_directories(sptune_ceres_lm PRIVATE ${SPTUNE_INCLUDE_ROOT})
target_link_libraries(sptune_ceres_lm PRIVATE Ceres::ceres)
# Only the entry point is exported; the static Ceres inside stays the plugin's own.
set_target_properties(sptune_ceres_lm PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(sptune_ceres_lm PRIVATE "LINKER:--exclude-libs,ALL")
sptune_warnings(sptune_ceres_lm)
install(TARGETS sptune_ceres_lm LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/sptune)
