# The Python package `sptune` (pybind11): <build>/python/sptune holds
# __init__.py, the type hints and the extension module _core, so
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import sptune"
# imports it from the build tree; `cmake --install` puts the package in the
# interpreter's site directory (docs/python.md). Built against the Debian
# interpreter, whose NumPy and pybind11 packages tools/apt-packages.txt lists.
set(SPTUNE_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/sptune)
pybind11_add_module(sptune_python MODULE
  module.cpp
  json_objects.cpp
  errors_binding.cpp
  scenario_binding.cpp
  controller_argument.cpp
  simulation_binding.cpp
  design_problem_handle.cpp
  design_problem_binding.cpp
  design_run_binding.cpp
  verification_binding.cpp
  study_binding.cpp
)
set_target_properties(sptune_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SPTUNE_PYTHON_PACKAGE})
target_include_directories(sptune_python PRIVATE ${SPTUNE_INCLUDE_ROOT})
target_link_libraries(sptune_python PRIVATE sptune_studies)
sptune_warnings(sptune_python)
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(sptune/${file} ${SPTUNE_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

# Where `cmake --install` puts the package: the interpreter's own site
# directory under the install prefix (/usr/local/lib/python3.11/dist-packages
# for Debian's python3 and the default prefix), else the prefix's
# lib/python3.X/site-packages (then add it to PYTHONPATH).
if(NOT SPTUNE_PYTHON_SITE_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c "import site, sys, sysconfig
p = sys.argv[1].rstrip('/')
print(next((d for d in site.getsitepackages() if d.startswith(p + '/')),
           sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': p, 'base': p})))" ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE SPTUNE_PYTHON_SITE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
endif()
message(STATUS "Python module sptune installs into ${SPTUNE_PYTHON_SITE_DIR}")
install(TARGETS sptune_python LIBRARY DESTINATION ${SPTUNE_PYTHON_SITE_DIR}/sptune COMPONENT python)
install(FILES sptune/__init__.py sptune/__init__.pyi sptune/py.typed DESTINATION ${SPTUNE_PYTHON_SITE_DIR}/sptune
        COMPONENT python)
