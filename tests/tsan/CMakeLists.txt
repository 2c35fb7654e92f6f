# The parallel regions of design, certificate, proof, verification and
# training on two threads (parallel_regions_test.cpp): the ThreadSanitizer
# tree runs them (label "tsan"), the Release tree too (each result against its
# one-thread result). The ASan tree leaves them out: the same determinism is
# tested there by DesignCli, SampledDesignCli, FkNetwork and the verify tests.
if(NOT SPTUNE_SANITIZE)
  sptune_add_test(tsan_parallel_tests SOURCES parallel_regions_test.cpp LIBS sptune_optim LABELS tsan TIMEOUT 600)
  target_compile_definitions(tsan_parallel_tests PRIVATE SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
