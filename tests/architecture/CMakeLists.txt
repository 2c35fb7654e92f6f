# Pins the layering: {cli, python} -> optim -> {lib, ga} -> base, runtime -> lib; ga and lib never
# include each other; inside lib, config <- model <- {fuzzy, nn} <- control
# <- sim <- {scenario, siso} (check_layering.cmake).
add_test(NAME architecture.layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# The check itself: on a tree with one planted upward include (planted/,
# outside every target and outside the tree the check above reads) it must
# fail and name the file.
add_test(NAME architecture.layering_catches_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/planted -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(architecture.layering_catches_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "layering violations:.*lib/config/planted\\.hpp: #include \"lib/sim/trajectory\\.hpp\"")
# The hybrid SMC runs on leg sensors alone: its compiled code must not reach
# forward kinematics (the loop's own estimator is outside the controller).
# Controllers may reach only their own library and those below it.
add_test(NAME architecture.hybrid_sync_smc_needs_no_forward_kinematics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/no_forward_kinematics.py ${CMAKE_NM}
                 hybrid_sync_smc.cpp
                 "$<TARGET_OBJECTS:sptune_control>" "$<TARGET_OBJECTS:sptune_fuzzy>" "$<TARGET_OBJECTS:sptune_nn>"
                 "$<TARGET_OBJECTS:sptune_model>" "$<TARGET_OBJECTS:sptune_config>"
         COMMAND_EXPAND_LISTS)
