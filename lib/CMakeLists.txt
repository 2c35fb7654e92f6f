# sptune_core: the simulation and control core (model, sim, control, ...).
# Knows nothing of ga/ or optim/.

# Scenarios compiled into the binary: the thesis platform (the default of
# summary/model/fk and the platform of scenarios that omit one) and the
# default scenarios of the subcommands.
set(SPTUNE_EMBEDDED_SCENARIOS
  "platform=thesis/platform.json"
  "simulate=thesis/ch5_fast_loaded.json"
  "design=examples/robust_task_ismc.json"
  "verify=thesis/verify_task_ismc.json")
# Every thesis preset too, named by its path ("thesis/ch5_fast_cases",
# "thesis/controllers/task_smc"): the studies of `sptune reproduce` run from
# any folder with the scenarios they were committed with.
# Fuzzy systems (.fis, .fll) keep their extension in the name; controller
# files refer to them by path relative to themselves.
file(GLOB_RECURSE SPTUNE_THESIS_FILES RELATIVE ${PROJECT_SOURCE_DIR}/scenarios CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/scenarios/thesis/*.json ${PROJECT_SOURCE_DIR}/scenarios/thesis/*.fis
     ${PROJECT_SOURCE_DIR}/scenarios/thesis/*.fll)
list(SORT SPTUNE_THESIS_FILES)
foreach(file IN LISTS SPTUNE_THESIS_FILES)
  string(REGEX REPLACE "\\.json$" "" key "${file}")
  list(APPEND SPTUNE_EMBEDDED_SCENARIOS "${key}=${file}")
endforeach()
set(SPTUNE_EMBEDDED_ENTRIES "")
foreach(entry IN LISTS SPTUNE_EMBEDDED_SCENARIOS)
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 0 key)
  list(GET parts 1 file)
  set(path ${PROJECT_SOURCE_DIR}/scenarios/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} text)
  string(APPEND SPTUNE_EMBEDDED_ENTRIES
         "    {\"${key}\", \"scenarios/${file}\", R\"sptune_json(${text})sptune_json\"},\n")
endforeach()
configure_file(scenario/embedded_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp @ONLY)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/version.hpp @ONLY)

include(sim/sim_sources.cmake)
include(control/control_sources.cmake)

add_library(sptune_core
  config/did_you_mean.cpp
  config/name_choice.cpp
  config/json_loader.cpp
  config/atomic_file.cpp
  config/csv_field.cpp
  config/json_file.cpp
  config/referenced_file.cpp
  fuzzy/fuzzy_text_check.cpp
  fuzzy/fuzzy_system.cpp
  fuzzy/compiled_fuzzy.cpp
  fuzzy/fuzzy_system_spec.cpp
  fuzzy/fuzzy_tuning.cpp
  nn/two_layer_network.cpp
  nn/sliding_network.cpp
  nn/mlp.cpp
  nn/mlp_training.cpp
  nn/fk_network.cpp
  nn/fk_training.cpp
  nn/network_forward_kinematics.cpp
  model/rotation.cpp
  model/platform_spec.cpp
  model/platform.cpp
  model/leg_kinematics.cpp
  model/forward_kinematics.cpp
  model/platform_dynamics.cpp
  model/disturbance.cpp
  ${SPTUNE_SIM_SOURCES}
  ${SPTUNE_CONTROL_SOURCES}
  siso/choi_plant.cpp
  siso/siso_ismc.cpp
  siso/siso_simulation.cpp
  siso/ideal_sliding_motion.cpp
  siso/pendulum_plant.cpp
  siso/pendulum_sliding_control.cpp
  siso/pendulum_simulation.cpp
  scenario/scenario_file.cpp
  scenario/prepared_scenario.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp
)
add_library(sptune::core ALIAS sptune_core)
set_target_properties(sptune_core PROPERTIES EXPORT_NAME core)
target_include_directories(sptune_core PUBLIC
  $<BUILD_INTERFACE:${SPTUNE_INCLUDE_ROOT}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sptune>)
target_link_libraries(sptune_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::fuzzylite
                                  PRIVATE SUNDIALS::cvode_shared NLopt::nlopt OpenMP::OpenMP_CXX)
sptune_warnings(sptune_core)
install(TARGETS sptune_core EXPORT sptuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sptune/lib)
