# sptune_precompile(TARGET HEADERS...): TARGET compiles with a precompiled
# header of HEADERS (docs/building.md): the test executables' shared PCHs
# (tests/CMakeLists.txt) and, with SPTUNE_PCH, the CLI and the design
# libraries, whose sources all include the same heavy third-party headers
# (CLI11 alone costs about 5 s of every command's compile, nlohmann-json and
# Eigen 1.5 s each).
option(SPTUNE_PCH "Precompiled headers for the CLI and the design libraries" ON)
function(sptune_precompile target)
  target_precompile_headers(${target} PRIVATE ${ARGN})
  # clang records the headers' mtimes in a PCH and refuses it when they differ:
  # a PCH that ccache restores for a fresh clone (new mtimes) would stop the build.
  target_compile_options(${target} PRIVATE "$<$<CXX_COMPILER_ID:Clang>:SHELL:-Xclang -fno-pch-timestamp>")
endfunction()
