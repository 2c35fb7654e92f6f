# libFuzzer harnesses, one per loader (tests/fuzz/README.md), built in the
# sanitizer tree (preset asan: SPTUNE_FUZZ with SPTUNE_SANITIZE) beside the
# GoogleTest suite. Each is two ctest tests, labelled "fuzz": the committed
# corpus replayed input by input, and a short fuzzing run from it
# (SPTUNE_FUZZ_SECONDS, default 10 s; a new seed each run, printed) whose new
# inputs go to the build tree, never to the committed corpus.
set(SPTUNE_FUZZ_SECONDS 10 CACHE STRING "Seconds each harness fuzzes in its ctest run")
set(SPTUNE_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# 0: libFuzzer draws a seed for each run and prints it ("INFO: Seed: N"), so
# every CI run explores other inputs; -DSPTUNE_FUZZ_SEED=N replays one.
set(SPTUNE_FUZZ_SEED 0 CACHE STRING "libFuzzer -seed of the short fuzzing runs (0 = a new one each run)")

# name: harness file <name>_fuzzer.cpp, corpus/<name>/; JSON harnesses use json.dict.
function(sptune_fuzzer name)
  cmake_parse_arguments(ARG "JSON" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  sptune_warnings(fuzz_${name})
  set(corpus ${SPTUNE_FUZZ_CORPUS}/${name})
  file(GLOB seeds CONFIGURE_DEPENDS ${corpus}/*)
  list(SORT seeds)
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/new-corpus/${name})
  file(MAKE_DIRECTORY ${scratch})
  set(options -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024)
  if(ARG_JSON)
    list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/json.dict)
  endif()
  # Scenarios name their fuzzy systems relative to themselves: run where the thesis presets lie.
  set(where ${PROJECT_SOURCE_DIR}/scenarios/thesis)
  add_test(NAME fuzz.${name}.corpus COMMAND fuzz_${name} ${options} ${seeds} WORKING_DIRECTORY ${where})
  add_test(NAME fuzz.${name}.run
           COMMAND fuzz_${name} ${options} -max_total_time=${SPTUNE_FUZZ_SECONDS} -seed=${SPTUNE_FUZZ_SEED} -print_final_stats=1
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${name}- ${scratch} ${corpus}
           WORKING_DIRECTORY ${where})
  # libFuzzer reports and stops by itself: no abort_on_error, which the
  # GoogleTest suite of the same tree gets (CMakePresets.json); and fuzzylite's
  # leaks on refused files are suppressed for the harnesses alone.
  set_tests_properties(fuzz.${name}.corpus fuzz.${name}.run PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endfunction()

sptune_fuzzer(scenario JSON LIBS sptune_cli_input sptune_optim sptune_core)
sptune_fuzzer(controller JSON LIBS sptune_optim sptune_core)
sptune_fuzzer(uncertainty JSON LIBS sptune_cli_input sptune_optim sptune_core)
sptune_fuzzer(checkpoint JSON LIBS sptune_optim sptune_core)
target_compile_definitions(fuzz_checkpoint PRIVATE SPTUNE_EXAMPLE_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios/examples")
sptune_fuzzer(model_request JSON LIBS sptune_cli_input sptune_core)
sptune_fuzzer(fk_request JSON LIBS sptune_cli_input sptune_core)
sptune_fuzzer(fk_network JSON LIBS sptune_core)
sptune_fuzzer(fuzzy_system LIBS sptune_core)
sptune_fuzzer(runtime_open JSON LIBS sptune_runtime_static sptune_core)

# The leak suppression is narrow: fuzzylite's leaks on the regression inputs
# (given to it directly) are suppressed, a forgotten engine is reported.
add_executable(fuzzylite_leak_probe fuzzylite_leak_probe.cpp)
target_link_libraries(fuzzylite_leak_probe PRIVATE PkgConfig::fuzzylite)
sptune_warnings(fuzzylite_leak_probe)
file(GLOB regressions CONFIGURE_DEPENDS ${SPTUNE_FUZZ_CORPUS}/fuzzy_system/regression-*)
file(GLOB fll_seed CONFIGURE_DEPENDS ${SPTUNE_FUZZ_CORPUS}/fuzzy_system/seed-*)
add_test(NAME fuzz.lsan.FuzzyliteRefusalLeaksAreSuppressed COMMAND fuzzylite_leak_probe ${regressions})
add_test(NAME fuzz.lsan.AForgottenEngineIsStillReported COMMAND fuzzylite_leak_probe --forget-engine ${fll_seed})
set(lsan_env "ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=1")
set_tests_properties(fuzz.lsan.FuzzyliteRefusalLeaksAreSuppressed PROPERTIES LABELS fuzz ENVIRONMENT "${lsan_env}"
                     PASS_REGULAR_EXPRESSION "[1-9][0-9]* refused by fuzzylite.*Suppressions used")
set_tests_properties(fuzz.lsan.AForgottenEngineIsStillReported PROPERTIES LABELS fuzz ENVIRONMENT "${lsan_env}"
                     PASS_REGULAR_EXPRESSION "Direct leak of")
