# The `sptune` command-line program: thin subcommands over the libraries.
# The input side of the subcommands, which the fuzz harnesses (tests/fuzz/)
# run too: scenario and controller choice, and the model and fk requests.
add_library(sptune_cli_input STATIC cli_input.cpp simulation_runner.cpp model_request.cpp fk_request.cpp)
target_link_libraries(sptune_cli_input PUBLIC sptune_optim sptune_core)
sptune_warnings(sptune_cli_input)

add_executable(sptune
  main.cpp
  summary_command.cpp
  validate_command.cpp
  model_command.cpp
  fk_command.cpp
  fk_train_command.cpp
  schema_command.cpp
  simulate_command.cpp
  step_command.cpp
  design_command.cpp
  export_command.cpp
  run_folder.cpp
  gnuplot_svg.cpp
  ga_bench_command.cpp
  compare_lmi_command.cpp
  reproduce_command.cpp
  verify_command.cpp
  report_command.cpp
  progress_line.cpp
  mpi_run.cpp
  thread_environment.cpp
)
# MPI first: sequential MUMPS (through SDPA) exports MPI_ stubs (ga/mpi_evaluator.hpp).
target_link_libraries(sptune PRIVATE sptune_ga_mpi sptune_cli_input sptune_report sptune_studies sptune_optim sptune_core sptune_ga_openmp CLI11::CLI11
                      ${CMAKE_DL_LIBS})
sptune_warnings(sptune)
if(SPTUNE_PCH)
  sptune_precompile(sptune <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense> <string> <vector>)
endif()
install(TARGETS sptune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
