# Google Benchmark programs (build the release preset; run them by hand:
# build/release/bench/<name>). Speed is reported here, never in tests.
function(sptune_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  sptune_warnings(${name})
endfunction()

sptune_add_bench(kinematics_bench SOURCES kinematics_bench.cpp LIBS sptune_core)
sptune_add_bench(dynamics_bench SOURCES dynamics_bench.cpp LIBS sptune_core)
sptune_add_bench(sim_bench SOURCES sim_bench.cpp LIBS sptune_core)
sptune_add_bench(design_bench SOURCES design_bench.cpp LIBS sptune_optim)
sptune_add_bench(siso_bench SOURCES siso_bench.cpp LIBS sptune_optim)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ga/CMakeLists.txt)
  add_subdirectory(ga)
endif()
sptune_add_bench(fuzzy_bench SOURCES fuzzy_bench.cpp LIBS sptune_core)
target_compile_definitions(fuzzy_bench PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
