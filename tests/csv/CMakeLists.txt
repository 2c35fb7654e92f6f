# Every CSV output kind (design, simulate, verify, compare-lmi) read by a real CSV
# parser: Python's csv module under /usr/bin/python3.
add_test(NAME csv.outputs_have_consistent_fields
         COMMAND ${CMAKE_COMMAND} -DSPTUNE=$<TARGET_FILE:sptune> -DROOT=${PROJECT_SOURCE_DIR}
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR} -DPYTHON=/usr/bin/python3
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv_outputs.cmake)
