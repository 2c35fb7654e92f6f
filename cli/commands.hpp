#pragma once
// Each subcommand registers itself on the app; the callbacks parse, call the
// library and print. Input errors propagate as sptune::InputError to main().
#include <CLI/CLI.hpp>

namespace sptune::cli {

// Options every subcommand sees, and the exit status a command may set when a
// computation fails (1) without the input being wrong.
struct GlobalOptions {
  bool quiet = false;
  int exit_status = 0;
};

void add_summary_command(CLI::App& app, GlobalOptions& global);
void add_validate_command(CLI::App& app, GlobalOptions& global);
void add_model_command(CLI::App& app, GlobalOptions& global);
void add_fk_command(CLI::App& app, GlobalOptions& global);
void add_fk_train_command(CLI::App& app, GlobalOptions& global);
void add_schema_command(CLI::App& app, GlobalOptions& global);
void add_simulate_command(CLI::App& app, GlobalOptions& global);
void add_step_command(CLI::App& app, GlobalOptions& global);
void add_design_command(CLI::App& app, GlobalOptions& global);
void add_export_command(CLI::App& app, GlobalOptions& global);
void add_ga_bench_command(CLI::App& app, GlobalOptions& global);
void add_compare_lmi_command(CLI::App& app, GlobalOptions& global);
void add_reproduce_command(CLI::App& app, GlobalOptions& global);
void add_verify_command(CLI::App& app, GlobalOptions& global);
void add_report_command(CLI::App& app, GlobalOptions& global);

// The default action when no subcommand is given.
void run_default(GlobalOptions& global);

}  // namespace sptune::cli
