# sptune_precompile(TARGET HEADERS...): TARGET compiles with a precompiled
# header of HEADERS (docs/building.md). Only for targets with many sources
# that all include the same heavy third-party headers (CLI11 alone costs
# about 5 s of every command's compile, nlohmann-json and Eigen 1.5 s each):
# the PCH parses them once per target instead of once per source.
option(SPTUNE_PCH "Precompiled headers for the CLI and the design libraries" ON)
function(sptune_precompile target)
  if(NOT SPTUNE_PCH)
    return()
  endif()
  target_precompile_headers(${target} PRIVATE ${ARGN})
  # clang records the headers' mtimes in a PCH and refuses it when they differ:
  # a PCH that ccache restores for a fresh clone (new mtimes) would stop the build.
  target_compile_options(${target} PRIVATE "$<$<CXX_COMPILER_ID:Clang>:SHELL:-Xclang -fno-pch-timestamp>")
endfunction()
