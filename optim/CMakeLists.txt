# sptune_optim: design problems on top of the core and the GA engine.
add_library(sptune_optim INTERFACE)
add_library(sptune::optim ALIAS sptune_optim)
set_target_properties(sptune_optim PROPERTIES EXPORT_NAME optim)
target_link_libraries(sptune_optim INTERFACE sptune_core sptune_ga NLopt::nlopt)
install(TARGETS sptune_optim EXPORT sptuneTargets)
