# GA benchmarks (release preset; run by hand from build/release/bench/ga/;
# smoke-tested in the Release suite, bench/CMakeLists.txt).
sptune_add_bench(ga_throughput_bench SOURCES ga_throughput_bench.cpp LIBS sptune_ga_openmp
                 SMOKE 1 4 1)  # generations, population, repeats: its own main, no Google Benchmark flags

# The pagmo2 comparison needs pagmo (Debian: libpagmo-dev); skipped without it.
find_package(Pagmo QUIET)
if(Pagmo_FOUND)
  add_executable(ga_vs_pagmo ga_vs_pagmo.cpp)
  target_link_libraries(ga_vs_pagmo PRIVATE sptune_ga Pagmo::pagmo)
  sptune_warnings(ga_vs_pagmo)
  sptune_bench_smoke(ga_vs_pagmo $<TARGET_FILE:ga_vs_pagmo> 1 8 2)  # seeds, population, generations
else()
  message(STATUS "pagmo2 not found: bench/ga/ga_vs_pagmo is skipped")
endif()
