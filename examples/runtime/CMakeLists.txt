# An out-of-tree program over the installed controller runtime:
#   cmake -S examples/runtime -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && build-example/sptune_replay gains.json control.csv --scenario s.json
# Only a C compiler and the runtime are needed (docs/deployment.md).
cmake_minimum_required(VERSION 3.25)
project(sptune_runtime_example LANGUAGES C)
find_package(sptune 0.1 REQUIRED COMPONENTS runtime)
add_executable(sptune_replay replay.c)
target_link_libraries(sptune_replay PRIVATE sptune::runtime)
set_target_properties(sptune_replay PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
