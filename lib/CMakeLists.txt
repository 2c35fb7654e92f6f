# sptune_core: the simulation and control core (model, sim, control, ...).
# Knows nothing of ga/ or optim/.

# The thesis platform scenario is compiled in as the default scenario.
set(SPTUNE_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/thesis/platform.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPTUNE_DEFAULT_SCENARIO})
file(READ ${SPTUNE_DEFAULT_SCENARIO} SPTUNE_DEFAULT_SCENARIO_TEXT)
configure_file(scenario/embedded_default.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp @ONLY)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/version.hpp @ONLY)

add_library(sptune_core
  config/did_you_mean.cpp
  config/json_loader.cpp
  model/rotation.cpp
  model/platform_spec.cpp
  model/platform.cpp
  model/leg_kinematics.cpp
  model/forward_kinematics.cpp
  model/platform_dynamics.cpp
  model/disturbance.cpp
  sim/cvode_integrator.cpp
  scenario/scenario_file.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp
)
add_library(sptune::core ALIAS sptune_core)
set_target_properties(sptune_core PROPERTIES EXPORT_NAME core)
target_include_directories(sptune_core PUBLIC
  $<BUILD_INTERFACE:${SPTUNE_INCLUDE_ROOT}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sptune>)
target_link_libraries(sptune_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE SUNDIALS::cvode_shared)
sptune_warnings(sptune_core)
install(TARGETS sptune_core EXPORT sptuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sptune/lib)
