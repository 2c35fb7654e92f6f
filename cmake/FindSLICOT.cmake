# SLICOT, the control-theory Fortran library (GPL-2+; Debian libslicot-dev).
# Defines the imported target SLICOT::slicot (with LAPACK/BLAS).
find_library(SLICOT_LIBRARY slicot)
find_package(LAPACK QUIET)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SLICOT REQUIRED_VARS SLICOT_LIBRARY LAPACK_FOUND)
if(SLICOT_FOUND AND NOT TARGET SLICOT::slicot)
  add_library(SLICOT::slicot UNKNOWN IMPORTED)
  set_target_properties(SLICOT::slicot PROPERTIES
    IMPORTED_LOCATION ${SLICOT_LIBRARY}
    INTERFACE_LINK_LIBRARIES "${LAPACK_LIBRARIES};gfortran")
endif()
