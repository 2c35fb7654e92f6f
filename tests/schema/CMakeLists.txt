# Outputs and committed scenarios against their JSON Schemas. Debian's
# python3-jsonschema (tools/apt-packages.txt) under /usr/bin/python3.
add_test(NAME schema.outputs_and_scenarios_validate
         COMMAND ${CMAKE_COMMAND} -DSPTUNE=$<TARGET_FILE:sptune> -DROOT=${PROJECT_SOURCE_DIR}
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR} -DPYTHON=/usr/bin/python3
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_outputs.cmake)
