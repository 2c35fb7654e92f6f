// sptune: robust controller design for Stewart platforms.
// Exit status: 0 success, 1 a computation failed (reported), 2 bad input.
#include <iostream>

#include <cstring>

#include "cli/commands.hpp"
#include "cli/mpi_run.hpp"
#include "cli/thread_environment.hpp"
#include "lib/config/input_error.hpp"
#include "lib/version.hpp"

int main(int argc, char** argv) {
  sptune::cli::share_threads_with_the_machine(argv);
  if (const int ranks = sptune::cli::launcher_ranks(); ranks > 1) {
    bool mpi = false;
    for (int i = 1; i < argc; ++i) mpi = mpi || std::strcmp(argv[i], "--mpi") == 0;
    if (!mpi) {
      std::cerr << "sptune: error: " << sptune::cli::mpirun_without_flag_message(ranks) << '\n';
      return 2;
    }
  }
  CLI::App app{"sptune: design robust controllers for Stewart platform manipulators"};
  app.set_version_flag("--version", std::string("sptune ") + sptune::kVersion);
  sptune::cli::GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "print less on stderr");
  app.require_subcommand(0, 1);
  app.fallthrough();

  sptune::cli::add_summary_command(app, global);
  sptune::cli::add_validate_command(app, global);
  sptune::cli::add_model_command(app, global);
  sptune::cli::add_fk_command(app, global);
  sptune::cli::add_fk_train_command(app, global);
  sptune::cli::add_schema_command(app, global);
  sptune::cli::add_simulate_command(app, global);
  sptune::cli::add_step_command(app, global);
  sptune::cli::add_design_command(app, global);
  sptune::cli::add_export_command(app, global);
  sptune::cli::add_ga_bench_command(app, global);
  sptune::cli::add_compare_lmi_command(app, global);
  sptune::cli::add_reproduce_command(app, global);
  sptune::cli::add_verify_command(app, global);
  sptune::cli::add_report_command(app, global);

  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) sptune::cli::run_default(global);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const sptune::InputError& e) {
    std::cerr << "sptune: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sptune: internal error: " << e.what() << '\n';
    return 1;
  }
  return global.exit_status;
}
