# tools/quickstart against recording stand-ins for cmake/ctest (no real build).
add_test(NAME tools.quickstart_builds_what_each_mode_needs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quickstart_targets_test.sh ${PROJECT_SOURCE_DIR})
