# GoogleTest suite, one executable per area, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Test sources at -O1 in optimised builds: the code under test is the
# libraries', which keep the build type's -O3; -O3 made the tests' own code
# a fifth slower to compile and no faster to run, -O0 ran it up to 21 times
# slower (docs/building.md). Debug builds (the sanitizer trees) keep their
# -O1 -g1.
set(SPTUNE_TEST_OPTIMIZATION "-O1" CACHE STRING
    "Optimisation flags of tests/ in Release, RelWithDebInfo and MinSizeRel builds (empty: the build type's)")
separate_arguments(sptune_test_optimization UNIX_COMMAND "${SPTUNE_TEST_OPTIMIZATION}")
foreach(flag IN LISTS sptune_test_optimization)
  add_compile_options("$<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:${flag}>")
endforeach()

# Precompiled headers (docs/building.md). Test executables that link the
# same libraries get the same compile flags (only their own -D paths differ,
# which both compilers accept), so they share one PCH, built by an object
# library per set of libraries (sptune_test_pch_<libs>): every test of that
# set with several sources, or declared after one, reuses it (REUSE_FROM).
# GCC ignores, and clang refuses or crashes on, a PCH built with other flags
# (-fopenmp, -fPIE): hence one PCH per set of libraries, and the object
# library compiled as an executable is (-fPIE). An object library rather than
# an executable, so that the tests' compiles need not wait for the libraries
# to be linked. Test folders must not add flags of their own.
option(SPTUNE_TEST_PCH "Precompiled headers for the test executables" ON)
set(SPTUNE_TEST_PCH_HEADERS <gtest/gtest.h> <nlohmann/json.hpp>
    <algorithm> <cmath> <filesystem> <fstream> <sstream> <string> <vector>)
# Tests of the core (or above) also get Eigen and the core's most included headers.
set(SPTUNE_TEST_PCH_CORE_HEADERS <Eigen/Dense> [["lib/scenario/scenario_file.hpp"]] [["lib/model/platform.hpp"]])
set(SPTUNE_TEST_PCH_GA_HEADERS [["ga/nsga2.hpp"]])
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp
     CONTENT "// Translation unit of the tests' precompiled header (tests/CMakeLists.txt).\n")

# sptune_test_pch(TARGET SOURCE_COUNT LIBS...): TARGET uses the PCH of its libraries.
function(sptune_test_pch target sources)
  if(NOT SPTUNE_TEST_PCH)
    return()
  endif()
  string(MAKE_C_IDENTIFIER "${ARGN}" key)
  set(owner sptune_test_pch_${key})
  if(NOT TARGET ${owner})
    if(sources LESS 2)
      return()  # a PCH of its own would cost about one source file's compile and save nothing
    endif()
    add_library(${owner} OBJECT EXCLUDE_FROM_ALL ${PROJECT_BINARY_DIR}/tests/test_pch.cpp)
    target_link_libraries(${owner} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    sptune_warnings(${owner})
    get_target_property(pic ${target} POSITION_INDEPENDENT_CODE)
    set_target_properties(${owner} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    if(pic)
      target_compile_options(${owner} PRIVATE ${CMAKE_CXX_COMPILE_OPTIONS_PIE})
    endif()
    set(headers ${SPTUNE_TEST_PCH_HEADERS})
    foreach(lib IN LISTS ARGN)
      if(lib MATCHES "^sptune_ga")
        list(APPEND headers ${SPTUNE_TEST_PCH_GA_HEADERS})
      elseif(lib MATCHES "^sptune_")
        list(APPEND headers ${SPTUNE_TEST_PCH_CORE_HEADERS})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES headers)
    sptune_precompile(${owner} ${headers})
  endif()
  target_precompile_headers(${target} REUSE_FROM ${owner})
endfunction()

# sptune_add_test(NAME SOURCES... LIBS libs... [TIMEOUT seconds] [LABELS label])
function(sptune_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  sptune_warnings(${name})
  list(LENGTH ARG_SOURCES sources)
  sptune_test_pch(${name} ${sources} ${ARG_LIBS})
  set(properties TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)  # one label: a list would be split among the properties
    list(APPEND properties LABELS ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

add_subdirectory(model)
add_subdirectory(config)
add_subdirectory(cli)
add_subdirectory(architecture)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ga/CMakeLists.txt)
  add_subdirectory(ga)
endif()
foreach(area fuzzy nn sim control schema siso optim csv tools tsan runtime report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

if(SPTUNE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The libFuzzer harnesses (SPTUNE_FUZZ, clang) in the same tree as the suite:
# the coverage counters of -fsanitize=fuzzer-no-link cost the GoogleTest
# binaries nothing but a little speed, and the libraries are compiled once.
if(SPTUNE_FUZZ)
  add_subdirectory(fuzz)
endif()
