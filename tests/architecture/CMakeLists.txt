# Pins the layering: cli -> optim -> {lib, ga}; ga and lib never include each other.
add_test(NAME architecture.layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# The hybrid SMC runs on leg sensors alone: its compiled code must not reach
# forward kinematics (the loop's own estimator is outside the controller).
add_test(NAME architecture.hybrid_sync_smc_needs_no_forward_kinematics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/no_forward_kinematics.py ${CMAKE_NM}
                 control/hybrid_sync_smc.cpp "$<TARGET_OBJECTS:sptune_core>"
         COMMAND_EXPAND_LISTS)
