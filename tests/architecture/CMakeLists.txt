# Pins the layering: cli -> optim -> {lib, ga}; ga and lib never include each other.
add_test(NAME architecture.layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
