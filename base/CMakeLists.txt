# sptune_base: what both the GA engine (ga/) and the simulation core (lib/)
# build on, below both: the random generator every seeded stream uses.
# Header-only; includes nothing of the project.
add_library(sptune_base INTERFACE)
add_library(sptune::base ALIAS sptune_base)
set_target_properties(sptune_base PROPERTIES EXPORT_NAME base)
target_include_directories(sptune_base INTERFACE
  $<BUILD_INTERFACE:${SPTUNE_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sptune>)
install(TARGETS sptune_base EXPORT sptuneTargets)
