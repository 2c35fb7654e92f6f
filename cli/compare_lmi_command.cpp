// `sptune compare-lmi [--ts 0.001] [--out DIR]`: the SISO ISMC benchmark of
// thesis 6.3.5 — LQR, the Choi-type LMI design (SDPA), the thesis' GA design,
// a rerun of the thesis GA and sptune's GA design, side by side. Writes
// comparison.json, comparison.md, one trace CSV per design and SVG plots of
// x1, x2, x3, s and u (thesis Figs 6.3-6.7).
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/gnuplot_svg.hpp"
#include "cli/run_folder.hpp"
#include "lib/config/atomic_file.hpp"
#include "lib/config/input_error.hpp"
#include "optim/siso/lmi_comparison_files.hpp"

namespace sptune::cli {
namespace {

struct CompareArgs {
  LmiComparisonOptions options;
  std::string out;
};

int plot_signals(const LmiComparison& c, const std::filesystem::path& dir, bool quiet) {
  if (!gnuplot_available()) {
    if (!quiet) std::cerr << "sptune: note: gnuplot not found, no SVG plots (apt-get install gnuplot-nox)\n";
    return 0;
  }
  int written = 0;
  for (const auto& [name, script] : lmi_plot_scripts(c, dir)) {
    std::string error;
    if (render_svg(script, dir / name, error))
      ++written;
    else if (!quiet)
      std::cerr << "sptune: warning: plot " << name << " failed: " << error << "\n";
  }
  return written;
}

void run_compare(CompareArgs a, GlobalOptions& global) {
  a.options.validate();  // bad options fail before any folder or simulation
  const std::filesystem::path dir = prepare_run_folder(a.out, "compare-lmi", "siso");
  if (!global.quiet) a.options.progress = [](const std::string& line) { std::cerr << "sptune: " << line << "\n"; };
  LmiComparison c;
  try {
    c = run_lmi_comparison(a.options);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // no feasible design: a result, not a crash
    std::cerr << "sptune: error: " << e.what() << "\n";
    global.exit_status = 1;
    return;
  }
  for (const auto& d : c.designs) write_file_atomically(dir / lmi_trace_file(d), lmi_trace_csv(d));
  write_file_atomically(dir / "comparison.json", comparison_json(c).dump(2) + "\n");
  write_file_atomically(dir / "sptune_ga_front.csv", lmi_front_csv(c));
  const std::string md = comparison_markdown(c);
  write_file_atomically(dir / "comparison.md", md);
  const int plots = plot_signals(c, dir, global.quiet);
  if (!global.quiet) {
    std::cout << md;
    std::cerr << "sptune: wrote comparison.json, comparison.md, " << c.designs.size() << " traces and " << plots
              << " plots to " << dir.string() << " (" << std::lround(c.seconds * 10) / 10.0 << " s)\n";
  } else {
    std::cout << dir.string() << "\n";
  }
}

}  // namespace

void add_compare_lmi_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("compare-lmi",
                                 "SISO ISMC benchmark (thesis 6.3.5): LMI design vs the thesis GA vs sptune's GA");
  auto a = std::make_shared<CompareArgs>();
  LmiComparisonOptions& o = a->options;
  cmd->add_option("--ts", o.sample_period, "controller sample period, s")->check(CLI::Range(1e-5, 1e-2));
  cmd->add_option("--horizon", o.horizon, "simulated time, s")->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--out", a->out, "output folder (default runs/<time>-compare-lmi-siso)");
  cmd->add_option("--seed", o.seed, "seed of both GA runs");
  cmd->add_option("--threads", o.threads, "evaluation threads (0 = all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--population", o.population, "sptune GA population (even)")->check(CLI::Range(4, 100000));
  cmd->add_option("--generations", o.generations, "sptune GA generations")->check(CLI::Range(1, 100000));
  cmd->add_option("--thesis-generations", o.thesis_generations, "generations of the thesis GA rerun (thesis: 100)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--refine-evaluations", o.refine_evaluations, "BOBYQA evaluations after the GA (0 = none)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--prefer", o.prefer, "weights of ISE, TV(u), u_m for sptune's chosen design, e.g. 1,2,1 "
                  "(default: the knee)")
      ->delimiter(',');
  cmd->add_option("--u-max", o.u_max, "actuator limit: sptune's design keeps |u| <= this along the run (0 = none)");
  cmd->add_flag("--fixed-k{false}", o.optimise_K, "keep the LQR gain K in sptune's GA (default: tune K too)");
  cmd->callback([a, &global] { run_compare(*a, global); });
}

}  // namespace sptune::cli
