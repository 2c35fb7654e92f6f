// `sptune compare-lmi [--ts 0.001] [--out DIR]`: the SISO ISMC benchmark of
// thesis 6.3.5 — LQR, the Choi-type LMI design (SDPA), the thesis' GA design,
// a rerun of the thesis GA and sptune's GA design, side by side. Writes
// comparison.json, comparison.md, one trace CSV per design and SVG plots of
// x1, x2, x3, s and u (thesis Figs 6.3-6.7).
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/gnuplot_svg.hpp"
#include "cli/run_folder.hpp"
#include "lib/config/atomic_file.hpp"
#include "lib/config/csv_field.hpp"
#include "lib/config/input_error.hpp"
#include "optim/siso/lmi_comparison.hpp"

namespace sptune::cli {
namespace {

struct CompareArgs {
  LmiComparisonOptions options;
  std::string out;
};

std::string trace_csv(const ComparedDesign& d) {
  const std::size_t n = d.trace.t.size();
  std::size_t step = std::max<std::size_t>(1, n / 2000);  // about 2000 rows: plots stay light
  if (step % 2 == 0) ++step;  // odd, so a period-2 chatter is not aliased away
  std::ostringstream o;
  o.precision(8);
  o << csv_line({"t", "x1", "x2", "x3", "s", "u"});  // numbers only below: never quoted
  for (std::size_t k = 0; k < n; k += step)
    o << d.trace.t[k] << ',' << d.trace.x[k](0) << ',' << d.trace.x[k](1) << ',' << d.trace.x[k](2) << ','
      << d.trace.s[k] << ',' << d.trace.u[k] << '\n';
  return o.str();
}

// sptune's final GA front: genes and objectives, one design per row.
std::string front_csv(const LmiComparison& c) {
  std::ostringstream o;
  o.precision(10);
  std::vector<std::string> header{"g1", "g2", "K1"};
  if (c.options.optimise_K) header.insert(header.end(), {"k1", "k2", "k3"});
  header.insert(header.end(), {"ise", "tv_u", "u_m"});
  o << csv_line(header);  // numbers only below: never quoted
  for (const auto& p : c.sptune_front) {
    for (std::size_t i = 0; i < p.x.size(); ++i) o << (i ? "," : "") << p.x[i];
    for (double f : p.objectives) o << ',' << f;
    o << '\n';
  }
  return o.str();
}

int plot_signals(const LmiComparison& c, const std::filesystem::path& dir, bool quiet) {
  if (!gnuplot_available()) {
    if (!quiet) std::cerr << "sptune: note: gnuplot not found, no SVG plots (apt-get install gnuplot-nox)\n";
    return 0;
  }
  const std::string head = "set terminal svg size 900,520 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
                           "set datafile separator ','\nset key outside right\nset grid\nset xlabel 't (s)'\n";
  struct Signal {
    const char* name;
    int column;
    const char* title;
  };
  const Signal signals[] = {{"x1", 2, "state x1 (thesis Fig. 6.3)"},
                            {"x2", 3, "state x2 (thesis Fig. 6.4)"},
                            {"x3", 4, "state x3 (thesis Fig. 6.5)"},
                            {"s", 5, "sliding variable s (thesis Fig. 6.6)"},
                            {"u", 6, "control u (thesis Fig. 6.7)"}};
  int written = 0;
  for (const Signal& s : signals) {
    std::string plot = head + "set title '" + s.title + "'\nplot ";
    bool first = true;
    // Drawn in reverse, so the smooth LQR and LMI lines end on top of the chattering bands.
    for (auto it = c.designs.rbegin(); it != c.designs.rend(); ++it) {
      const ComparedDesign& d = *it;
      if (s.column == 5 && !d.has_surface) continue;
      plot += std::string(first ? "" : ", ") + "'" + (dir / ("trace_" + d.name + ".csv")).string() +
              "' using 1:" + std::to_string(s.column) + " with lines lw 1.1 title '" + d.name + "'";
      first = false;
    }
    std::string error;
    if (render_svg(plot + "\n", dir / (std::string(s.name) + ".svg"), error))
      ++written;
    else if (!quiet)
      std::cerr << "sptune: warning: plot " << s.name << ".svg failed: " << error << "\n";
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
  for (const auto& d : c.designs) write_file_atomically(dir / ("trace_" + d.name + ".csv"), trace_csv(d));
  write_file_atomically(dir / "comparison.json", comparison_json(c).dump(2) + "\n");
  write_file_atomically(dir / "sptune_ga_front.csv", front_csv(c));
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
