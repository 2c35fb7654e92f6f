# Google Benchmark programs (build the release preset; run them by hand:
# build/release/bench/<name>). Speed is reported here, never in tests.
#
# sptune_add_bench(NAME SOURCES... LIBS... [SMOKE args...] [SMOKE_LAUNCHER command...])
# Every program also runs once in the Release suite, as the ctest test
# bench_smoke.NAME (label bench_smoke), so that none rots between the times
# someone measures with it: with SMOKE's arguments (default
# --benchmark_min_time=0, which in Google Benchmark 1.7 is one iteration of
# each benchmark that does not fix its own count; heavy programs add a
# --benchmark_filter), under SMOKE_LAUNCHER if given. A benchmark that calls
# SkipWithError, or a filter that matches nothing, fails it. The speeds these
# runs print mean nothing. Left out of the smoke runs (each takes from 5 s to
# a minute, and the code they time is in the test suite): sim_bench's other
# integrator and case combinations and its leg-sensor comparison,
# design_bench's other designs, its 1-thread runs and its whole default design
# with the certificate (about two minutes), fuzzy_bench's and
# nfsmc_bench's 5 s ch5_fast comparisons, fk_bench's training (but for a one-iteration
# LM-against-L-BFGS pair), siso_bench's
# whole comparison, verify_bench's 1-thread run and mpi_bench's design
# generation (and so its predicted efficiencies, which need it).
set(SPTUNE_BENCH_SMOKE --benchmark_min_time=0)
function(sptune_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;SMOKE;SMOKE_LAUNCHER" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  sptune_warnings(${name})
  if(NOT ARG_SMOKE)
    set(ARG_SMOKE ${SPTUNE_BENCH_SMOKE})
  endif()
  sptune_bench_smoke(${name} ${ARG_SMOKE_LAUNCHER} $<TARGET_FILE:${name}> ${ARG_SMOKE})
endfunction()

# sptune_bench_smoke(NAME command...): the smoke test of one program.
function(sptune_bench_smoke name)
  add_test(NAME bench_smoke.${name} COMMAND ${ARGN})
  set_tests_properties(bench_smoke.${name} PROPERTIES LABELS bench_smoke TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")
endfunction()

sptune_add_bench(kinematics_bench SOURCES kinematics_bench.cpp LIBS sptune_core)
sptune_add_bench(dynamics_bench SOURCES dynamics_bench.cpp LIBS sptune_core)
sptune_add_bench(sim_bench SOURCES sim_bench.cpp LIBS sptune_core
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=^BM_Ch5FastTaskIsmc/1/0/0/)  # Ts = 1 ms, RK4, thesis gains
sptune_add_bench(design_bench SOURCES design_bench.cpp LIBS sptune_optim
                 SMOKE ${SPTUNE_BENCH_SMOKE} "--benchmark_filter=(TaskIsmc|DefaultDesign).*/threads:2/")
target_compile_definitions(design_bench PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
# The C++ side of bench/python/evaluate_overhead.py (docs/python.md).
sptune_add_bench(design_batch_bench SOURCES design_batch_bench.cpp LIBS sptune_optim
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=Short --benchmark_repetitions=1)
sptune_add_bench(siso_bench SOURCES siso_bench.cpp LIBS sptune_optim
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=-BM_WholeComparison)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ga/CMakeLists.txt)
  add_subdirectory(ga)
endif()
sptune_add_bench(fuzzy_bench SOURCES fuzzy_bench.cpp LIBS sptune_core
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=-BM_Ch5Fast)
target_compile_definitions(fuzzy_bench PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
sptune_add_bench(nfsmc_bench SOURCES nfsmc_bench.cpp LIBS sptune_core
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=-BM_Ch5Fast)
target_compile_definitions(nfsmc_bench PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
sptune_add_bench(fk_bench SOURCES fk_bench.cpp LIBS sptune_core
                 SMOKE ${SPTUNE_BENCH_SMOKE} "--benchmark_filter=BM_EstimatePerMethod|BM_TrainLmVsLbfgs/1/50/")
target_compile_definitions(fk_bench PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
sptune_add_bench(verify_bench SOURCES verify_bench.cpp LIBS sptune_optim
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=/2/)  # 1000 samples on 2 threads: about 12 s
target_compile_definitions(verify_bench PRIVATE SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Two ranks, oversubscribed as the MPI CLI tests run them (as root too).
sptune_add_bench(mpi_bench SOURCES mpi_bench.cpp LIBS sptune_ga_mpi sptune_optim
                 SMOKE ${SPTUNE_BENCH_SMOKE} --benchmark_filter=BM_EmptyTaskRoundTrip --benchmark_color=false
                 SMOKE_LAUNCHER ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2)
target_compile_definitions(mpi_bench PRIVATE SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_tests_properties(bench_smoke.mpi_bench PROPERTIES
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
# The controller runtime's step time (median, p99.9, worst of 10^6 steps) and
# allocations per controller type (docs/deployment.md). Not a Google
# Benchmark: percentiles over a fixed count of steps. Its smoke run (fewer
# steps) fails when a step allocates.
add_executable(runtime_step_bench runtime_step_bench.cpp counting_allocator.cpp)
target_link_libraries(runtime_step_bench PRIVATE sptune_runtime sptune_core)
target_compile_definitions(runtime_step_bench PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
sptune_warnings(runtime_step_bench)
sptune_bench_smoke(runtime_step_bench $<TARGET_FILE:runtime_step_bench> --steps 20000)
