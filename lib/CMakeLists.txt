# The simulation and control core: one static library per folder, each
# linking (and so allowed to include) only the folders below it:
#   config  <-  model  <-  {fuzzy, nn}  <-  control  <-  sim  <-  {scenario, siso}
# Siblings in braces never include each other. Knows nothing of ga/ or
# optim/; builds on base/. tests/architecture checks the includes.

# sptune_lib_folder(NAME SOURCES...): the library sptune_NAME of lib/NAME
# (alias sptune::NAME), installed in the sptuneTargets export set. Each
# folder states its own links.
function(sptune_lib_folder name)
  add_library(sptune_${name} ${ARGN})
  add_library(sptune::${name} ALIAS sptune_${name})
  # libsptune_lib_NAME.a: libsptune_control is the controller runtime's name.
  set_target_properties(sptune_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME sptune_lib_${name})
  target_include_directories(sptune_${name} PUBLIC
    $<BUILD_INTERFACE:${SPTUNE_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sptune>)
  sptune_warnings(sptune_${name})
  install(TARGETS sptune_${name} EXPORT sptuneTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# Files compiled into the binary: the thesis platform (the default of
# summary/model/fk and the platform of scenarios that omit one) and the
# default scenarios of the subcommands, by name, and the two task-space ISMC
# designs by their paths: over sampled uncertainty (the default) and over
# two fixed cases.
set(SPTUNE_EMBEDDED_SCENARIOS
  "platform=thesis/platform.json"
  "simulate=thesis/ch5_fast_loaded.json"
  "design=examples/sampled_task_ismc.json"
  "examples/sampled_task_ismc=examples/sampled_task_ismc.json"
  "examples/robust_task_ismc=examples/robust_task_ismc.json"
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
# The texts, once per file, go to lib/config (embedded_documents.cpp, read by
# path); the names go to lib/scenario (embedded_scenarios.cpp).
set(SPTUNE_EMBEDDED_DOCUMENT_ENTRIES "")
set(SPTUNE_EMBEDDED_SCENARIO_ENTRIES "")
set(embedded_files "")
foreach(entry IN LISTS SPTUNE_EMBEDDED_SCENARIOS)
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 0 key)
  list(GET parts 1 file)
  string(APPEND SPTUNE_EMBEDDED_SCENARIO_ENTRIES "    {\"${key}\", \"scenarios/${file}\"},\n")
  if(file IN_LIST embedded_files)
    continue()
  endif()
  list(APPEND embedded_files "${file}")
  set(path ${PROJECT_SOURCE_DIR}/scenarios/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} text)
  string(APPEND SPTUNE_EMBEDDED_DOCUMENT_ENTRIES
         "    {\"scenarios/${file}\", R\"sptune_json(${text})sptune_json\"},\n")
endforeach()

add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(fuzzy)
add_subdirectory(nn)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(siso)

# sptune_core (sptune::core): all of the core, for programs that use it as a
# whole (optim/, cli/, the tests), with the usage requirements it has always
# had (Eigen, nlohmann_json, fuzzylite).
add_library(sptune_core INTERFACE)
add_library(sptune::core ALIAS sptune_core)
set_target_properties(sptune_core PROPERTIES EXPORT_NAME core)
target_link_libraries(sptune_core INTERFACE
  sptune_scenario sptune_siso sptune_sim sptune_control sptune_fuzzy sptune_nn sptune_model sptune_config
  PkgConfig::fuzzylite)
install(TARGETS sptune_core EXPORT sptuneTargets)
