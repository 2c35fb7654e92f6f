# The run report (optim/report/): the library's tests, and the pages of the
# committed results in headless Chromium (Debian chromium).
sptune_add_test(report_tests SOURCES report_test.cpp LIBS sptune_report sptune_optim sptune_core)
target_compile_definitions(report_tests PRIVATE SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(SPTUNE_CHROMIUM chromium)
if(NOT SPTUNE_CHROMIUM)
  set(SPTUNE_CHROMIUM chromium)  # the test fails naming the package to install
endif()
add_test(NAME report.browser
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
                 --sptune $<TARGET_FILE:sptune> --results ${PROJECT_SOURCE_DIR}/results
                 --out ${CMAKE_CURRENT_BINARY_DIR}/pages --chromium ${SPTUNE_CHROMIUM})
set_tests_properties(report.browser PROPERTIES TIMEOUT 300)
