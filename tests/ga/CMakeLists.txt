# GA engine tests. ga_tests needs only sptune_ga; the thread-count
# determinism tests need the OpenMP evaluator.
sptune_add_test(ga_tests
  SOURCES test_random.cpp test_genes.cpp test_non_dominated_sort.cpp test_crowding_distance.cpp
          test_operators.cpp test_hypervolume.cpp test_initialisation.cpp test_problems.cpp test_nsga2.cpp
          test_checkpoint.cpp test_bad_input.cpp test_stop_signal.cpp test_architecture.cpp
  LIBS sptune_ga nlohmann_json::nlohmann_json)
target_compile_definitions(ga_tests PRIVATE SPTUNE_GA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../ga")

# Also the ThreadSanitizer suite (preset tsan, label "tsan"): the evaluator's
# workers on shared problems, and a canary that must be caught racing.
sptune_add_test(ga_openmp_tests SOURCES test_determinism.cpp LIBS sptune_ga_openmp LABELS tsan)
if(SPTUNE_SANITIZE_THREAD)
  add_executable(tsan_canary tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE OpenMP::OpenMP_CXX)
  add_test(NAME GaTsan.CanaryRaceIsReported COMMAND tsan_canary)
  set_tests_properties(GaTsan.CanaryRaceIsReported PROPERTIES LABELS tsan
                       PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race")
endif()

# `sptune ga-bench`: one JSON line on success, exit status 2 on bad input.
if(TARGET sptune)
  function(ga_cli_test name status regex)
    add_test(NAME GaCli.${name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sptune> "-DARGS=${ARGN}" -DEXPECT_STATUS=${status}
                     "-DREGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
  endfunction()
  ga_cli_test(BenchPrintsOneJsonLine 0
    "^{\"engine_seconds\":[0-9.e-]+,\"evaluations\":420,\"evaluator\":\"openmp[(]1[)]\",\"front_size\":[0-9]+,\"generations\":20,\"hypervolume\":0[.][0-9]+,.*\"problem\":\"zdt1\",\"reference_point\":\\[1[.]1,1[.]1\\],\"seed\":7,.*\"wall_seconds\":[0-9.e-]+}\n$"
    ga-bench --problem zdt1 --pop 20 --generations 20 --seed 7)
  ga_cli_test(BenchOddPopulationIsBadInput 2 "population = 7: must be an even number >= 4"
    ga-bench --problem zdt1 --pop 7 --generations 5)
  ga_cli_test(BenchUnknownProblemIsBadInput 2 "zdt5 not in"
    ga-bench --problem zdt5)
endif()
