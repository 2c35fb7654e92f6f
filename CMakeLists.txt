cmake_minimum_required(VERSION 3.25)
project(sptune VERSION 0.1.0
        DESCRIPTION "Robust controller design for Stewart platforms by multi-objective evolutionary optimisation"
        LANGUAGES C CXX)  # C: the controller runtime's header is C99, and its tests and example are C programs

# The controller runtime's C ABI version (runtime/include/sptune/control.h):
# the shared library's SONAME, raised on any incompatible change.
set(SPTUNE_CONTROL_ABI 1)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, when installed (tools/apt-packages.txt), for every compile: CI
# builds fresh clones on one machine, and the cache in ~/.cache/ccache outlives
# them (docs/building.md). Paths under the source tree are hashed relative to
# it, so a clone in another folder hits the cache too (trees with debug info
# hash their folder as well); the tests' precompiled headers need the
# sloppiness. -DCMAKE_CXX_COMPILER_LAUNCHER= (empty) does without.
if(NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SPTUNE_CCACHE ccache)
  if(SPTUNE_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR}
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${SPTUNE_CCACHE})
  endif()
endif()

option(SPTUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPTUNE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SPTUNE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SPTUNE_FUZZ "Also build the libFuzzer harnesses of tests/fuzz (clang only; with SPTUNE_SANITIZE: preset asan)" OFF)
option(SPTUNE_SANITIZE_THREAD "Build with ThreadSanitizer (clang and libomp; the OpenMP evaluator's tests)" OFF)
option(SPTUNE_BUILD_PYTHON "Build the Python module sptune (pybind11) and its pytest suite" ON)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/PrecompiledHeaders.cmake)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode arkode)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(SLICOT REQUIRED)  # Riccati equations (LQR)
find_package(SDPA REQUIRED)    # semidefinite programs (LMI designs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(fuzzylite REQUIRED IMPORTED_TARGET fuzzylite)  # fuzzy inference, .fis/.fll
if(SPTUNE_BUILD_PYTHON)
  # The Debian interpreter, whose python3-numpy and pybind11 packages the
  # module builds and runs against (another python3 may come first on PATH).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()

# Eigen must not thread its own products: OpenMP is on in several targets,
# and Eigen's threaded products split their sums by thread count, so results
# would depend on --threads. The project's parallelism is over independent
# work (simulations, loss chunks), each computed serially. BLAS (OpenBLAS)
# gets one thread and idle OpenMP workers sleep, set at run time by
# cli/thread_environment.cpp (docs/user-guide.md, section 8).
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

if(SPTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # No UBSan checks inside Eigen's headers (the file says why; docs/building.md).
    add_compile_options(-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/sanitizers/ubsan-ignorelist.txt)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

if(SPTUNE_SANITIZE_THREAD)
  if(SPTUNE_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPTUNE_SANITIZE_THREAD needs clang (whose libomp TSan understands through Archer) "
                        "and cannot be combined with SPTUNE_SANITIZE")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

set(SPTUNE_FUZZ_COVERAGE full CACHE STRING
    "SPTUNE_FUZZ's instrumentation of all code: full (-fsanitize=fuzzer-no-link) or edges (the same without trace-cmp)")
set_property(CACHE SPTUNE_FUZZ_COVERAGE PROPERTY STRINGS full edges)
if(SPTUNE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPTUNE_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage counters in all code, which guide libFuzzer through the loaders;
  # only the harnesses link the fuzzer driver (tests/fuzz/CMakeLists.txt). The
  # other programs of the tree (sptune, the GoogleTest suite) carry the
  # counters unused: the sanitizer runtime defines them.
  if(SPTUNE_FUZZ_COVERAGE STREQUAL "full")
    add_compile_options(-fsanitize=fuzzer-no-link)
  elseif(SPTUNE_FUZZ_COVERAGE STREQUAL "edges")
    # fuzzer-no-link without trace-cmp, whose call at every comparison made
    # GoogleTest executables 2.2-2.4 times slower under ASan (docs/building.md):
    # for the tree that also runs the suite (preset asan). Comparisons of text
    # still reach libFuzzer through the sanitizers' memcmp/strcmp hooks.
    add_compile_options(-fsanitize-coverage=inline-8bit-counters,indirect-calls,pc-table,stack-depth
                        -fno-builtin-bcmp -fno-builtin-memcmp -fno-builtin-memmem -fno-builtin-strcmp
                        -fno-builtin-strncmp -fno-builtin-strstr -fno-builtin-strcasecmp
                        -fno-builtin-strncasecmp -fno-builtin-strcasestr)
  else()
    message(FATAL_ERROR "SPTUNE_FUZZ_COVERAGE = ${SPTUNE_FUZZ_COVERAGE}: full or edges")
  endif()
endif()

# Headers are included from the repository root ("lib/model/kinematics.hpp",
# "ga/nsga2.hpp"), so every include says which layer it comes from.
set(SPTUNE_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(base)
add_subdirectory(lib)
add_subdirectory(ga)
add_subdirectory(optim)
add_subdirectory(cli)
add_subdirectory(runtime)
if(SPTUNE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SPTUNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPTUNE_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()

# --- install + exported CMake package sptune:: ---------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY base lib ga optim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sptune
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT sptuneTargets NAMESPACE sptune:: FILE sptuneTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sptune)
configure_package_config_file(cmake/sptuneConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/sptuneConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sptune)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sptuneConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sptuneConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/sptuneConfigVersion.cmake
              cmake/FindSDPA.cmake cmake/FindSLICOT.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sptune)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sptune OPTIONAL)

# --- Debian package (CPack): `cpack --config build/release/CPackConfig.cmake` --
# sptune_<version>_<arch>.deb: the CLI, the controller runtime (header, shared
# and static library, CMake package, pkg-config) and the core's headers and
# libraries, under /usr. Its Depends come from the binaries (dpkg-shlibdeps).
# The Python module is left out: Debian keeps modules under
# /usr/lib/python3/dist-packages, which its install rule does not choose
# (docs/deployment.md).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sptune)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "sptune developers")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_CURRENT_BINARY_DIR};sptune;Unspecified;/")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_LICENSE GPL-3.0-or-later)
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
include(CPack)
