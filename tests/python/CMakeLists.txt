# The Python module's pytest suite (python3-pytest), one CTest test per test
# file, run by the Debian interpreter against the package in the build tree.
# SPTUNE_CLI is the sptune binary the tests compare with; SPTUNE_SOURCE_DIR
# the repository (scenarios, examples).
file(GLOB SPTUNE_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${SPTUNE_PYTEST_FILES})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python.${stem}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${stem} PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SPTUNE_CLI=$<TARGET_FILE:sptune>;SPTUNE_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_WAIT_POLICY=passive")
endforeach()
