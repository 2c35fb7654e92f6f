# sptune_ga: the NSGA-II engine. Knows nothing of platforms (never links
# sptune_core, never includes lib/ or optim/): problems come in through
# ga/problem.hpp. Its random generator is base/'s. The OpenMP evaluator is
# a separate target so the engine itself needs no OpenMP; the MPI evaluator
# (sptune_ga_mpi, below) is a third.
add_library(sptune_ga
  random.cpp
  gene.cpp
  problem.cpp
  serial_evaluator.cpp
  population.cpp
  non_dominated_sort.cpp
  crowding_distance.cpp
  sbx_crossover.cpp
  polynomial_mutation.cpp
  tournament_selection.cpp
  initialisation.cpp
  elitist_survival.cpp
  hypervolume.cpp
  igd.cpp
  nsga2_options.cpp
  nsga2_summary.cpp
  nsga2.cpp
  checkpoint.cpp
  stop_signal.cpp
  problems/zdt.cpp
  problems/dtlz2.cpp
  problems/binh_korn.cpp
  problems/constr_ex.cpp
  problems/registry.cpp
)
add_library(sptune::ga ALIAS sptune_ga)
set_target_properties(sptune_ga PROPERTIES EXPORT_NAME ga)
target_include_directories(sptune_ga PUBLIC
  $<BUILD_INTERFACE:${SPTUNE_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sptune>)
# Checkpoints only; the JSON type does not appear in ga/ headers.
target_link_libraries(sptune_ga PUBLIC sptune_base PRIVATE nlohmann_json::nlohmann_json)
sptune_warnings(sptune_ga)

add_library(sptune_ga_openmp openmp_evaluator.cpp)
add_library(sptune::ga_openmp ALIAS sptune_ga_openmp)
set_target_properties(sptune_ga_openmp PROPERTIES EXPORT_NAME ga_openmp)
target_link_libraries(sptune_ga_openmp PUBLIC sptune_ga OpenMP::OpenMP_CXX)
sptune_warnings(sptune_ga_openmp)

# The MPI task farm (Open MPI); only the CLI links it.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX REQUIRED)
add_library(sptune_ga_mpi mpi_evaluator.cpp)
add_library(sptune::ga_mpi ALIAS sptune_ga_mpi)
set_target_properties(sptune_ga_mpi PROPERTIES EXPORT_NAME ga_mpi)
target_link_libraries(sptune_ga_mpi PUBLIC sptune_ga_openmp MPI::MPI_CXX)
sptune_warnings(sptune_ga_mpi)

install(TARGETS sptune_ga sptune_ga_openmp EXPORT sptuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
