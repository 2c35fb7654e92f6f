# SDPA, the semidefinite programming solver (GPL-2+; Debian libsdpa-dev).
# Debian ships it as a static library built against sequential MUMPS and
# LAPACK, so those come along. Defines the imported target SDPA::sdpa.
find_path(SDPA_INCLUDE_DIR sdpa_call.h)
find_library(SDPA_LIBRARY NAMES libsdpa.a sdpa)
set(_sdpa_deps dmumps_seq mumps_common_seq mpiseq_seq pord_seq)
set(_sdpa_dep_libs "")
foreach(dep IN LISTS _sdpa_deps)
  find_library(SDPA_${dep}_LIBRARY ${dep})
  list(APPEND _sdpa_dep_libs SDPA_${dep}_LIBRARY)
endforeach()
find_package(LAPACK QUIET)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SDPA REQUIRED_VARS SDPA_LIBRARY SDPA_INCLUDE_DIR ${_sdpa_dep_libs} LAPACK_FOUND)
if(SDPA_FOUND AND NOT TARGET SDPA::sdpa)
  add_library(SDPA::sdpa UNKNOWN IMPORTED)
  set(_sdpa_link "")
  foreach(dep IN LISTS _sdpa_deps)
    list(APPEND _sdpa_link ${SDPA_${dep}_LIBRARY})
  endforeach()
  set_target_properties(SDPA::sdpa PROPERTIES
    IMPORTED_LOCATION ${SDPA_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${SDPA_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES "${_sdpa_link};${LAPACK_LIBRARIES};gfortran;pthread")
endif()
