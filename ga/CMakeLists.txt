# sptune_ga: the NSGA-II engine. Knows nothing of platforms (never links sptune_core).
add_library(sptune_ga INTERFACE)
add_library(sptune::ga ALIAS sptune_ga)
set_target_properties(sptune_ga PROPERTIES EXPORT_NAME ga)
target_include_directories(sptune_ga INTERFACE
  $<BUILD_INTERFACE:${SPTUNE_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sptune>)
install(TARGETS sptune_ga EXPORT sptuneTargets)
