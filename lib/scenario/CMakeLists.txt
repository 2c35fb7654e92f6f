# sptune_scenario: scenario files (platform, controller, cases, options) and
# the scenarios compiled into the binary, by name. Includes everything up
# to sim/, never siso/.
configure_file(embedded_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp @ONLY)
sptune_lib_folder(scenario
  scenario_file.cpp
  prepared_scenario.cpp
  case_selection.cpp
  plausibility.cpp
  gains_file.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp
)
target_link_libraries(sptune_scenario PUBLIC sptune_sim)
