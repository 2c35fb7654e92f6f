// `sptune reproduce [STUDY ...] [--quick] [--out DIR] [--threads N] [--list]
// [--report]`: regenerates the thesis studies (optim/studies/) into
// <out>/<study>/ and <out>/REPRODUCTION.md from their study.json files.
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/gnuplot_svg.hpp"
#include "cli/progress_line.hpp"
#include "cli/run_folder.hpp"
#include "lib/config/atomic_file.hpp"
#include "lib/config/input_error.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/studies/reproduction_report.hpp"
#include "optim/studies/study_record.hpp"
#include "optim/studies/study_registry.hpp"

namespace sptune::cli {
namespace {

struct ReproduceArgs {
  std::vector<std::string> studies;
  std::string out;
  bool quick = false, list = false, report_only = false, no_plots = false, certify = false;
  int threads = 0;
  std::uint64_t seed = 1;
};

// Files of an earlier run of the study, so a rerun leaves no stale plot.
void remove_previous_outputs(const std::filesystem::path& dir) {
  const auto record = dir / "study.json";
  if (!std::filesystem::exists(record)) return;
  try {
    const nlohmann::json doc = read_json_file(record);
    for (const auto& f : doc.value("files", nlohmann::json::array()))
      if (f.is_string() && f.get<std::string>().find("..") == std::string::npos)
        std::filesystem::remove(dir / f.get<std::string>());
  } catch (const InputError&) {
    // Not a study record: leave the folder's files alone, overwrite ours.
  }
  std::filesystem::remove(record);
  std::filesystem::remove(dir / "timing.json");
}

// A study runs in a staging folder beside its own and its files move into
// place only when it has finished: a run that is interrupted, killed or
// fails leaves the previous record whole (and its staging folder, which the
// next run of that study clears).
std::filesystem::path staging_folder(const std::filesystem::path& dir) {
  return dir.parent_path() / ("." + dir.filename().string() + ".staging");
}

void move_into_place(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  // A sub-folder (a design's outputs) replaces the earlier run's whole.
  if (std::filesystem::is_directory(from) && std::filesystem::is_directory(to)) std::filesystem::remove_all(to, ec);
  std::filesystem::rename(from, to, ec);
  if (ec) throw InputError(to.string(), "cannot move the study's output into place: " + ec.message());
}

void move_staged_outputs(const std::filesystem::path& staging, const std::filesystem::path& dir) {
  remove_previous_outputs(dir);
  // study.json last: a folder with a record always has the record's files.
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(staging))
    if (e.path().filename() != "study.json") files.push_back(e.path());
  for (const auto& f : files) move_into_place(f, dir / f.filename());
  move_into_place(staging / "study.json", dir / "study.json");
  std::filesystem::remove(staging);
}

void write_report(const std::filesystem::path& out, bool quiet) {
  write_file_atomically(out / "REPRODUCTION.md", reproduction_report(thesis_studies(), out));
  for (const auto& problem : unexplained_differences(thesis_studies(), out))
    std::cerr << "sptune: warning: " << problem << "\n";
  write_run_report(out, quiet);
  if (!quiet) std::cerr << "sptune: wrote " << (out / "REPRODUCTION.md").string() << " and report.html\n";
}

// Each study's expected share of the run: its wall time in the output root's
// last run (timing.json), else the mean of those known; the time left weighs
// the studies still to run by it.
std::vector<double> expected_seconds(const std::vector<const StudyDefinition*>& chosen, const std::filesystem::path& root) {
  std::vector<double> w(chosen.size(), 0.0);
  double known = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    try {
      const auto t = read_json_file(root / chosen[i]->name / "timing.json");
      w[i] = t.at("wall_seconds").get<double>();
      if (w[i] > 0) known += w[i], ++n;
    } catch (const std::exception&) {
      w[i] = 0.0;  // no earlier run: weighed by the mean below
    }
  }
  for (double& x : w)
    if (!(x > 0)) x = n ? known / n : 1.0;
  return w;
}

void run_reproduce(const ReproduceArgs& a, GlobalOptions& global) {
  if (a.list) {
    for (const auto& s : thesis_studies())
      std::printf("%-20s %-50s %s\n", s.name.c_str(), s.section.c_str(), s.title.c_str());
    return;
  }
  // Every name is checked before anything runs.
  std::vector<const StudyDefinition*> chosen;
  for (const auto& name : a.studies) chosen.push_back(&find_study(name));
  if (chosen.empty())
    for (const auto& s : thesis_studies()) chosen.push_back(&s);

  std::string out = a.out;
  if (out.empty() && a.quick) {
    std::string pattern = (std::filesystem::temp_directory_path() / "sptune-reproduce-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw InputError(pattern, "cannot create a temporary folder");
    out = pattern;
  }
  if (out.empty()) out = "results";
  const std::filesystem::path root = prepare_run_folder(out, "reproduce", "all");
  if (a.report_only) {
    write_report(root, global.quiet);
    return;
  }
  const bool plots = !a.no_plots && gnuplot_available();
  if (!a.no_plots && !plots && !global.quiet)
    std::cerr << "sptune: note: gnuplot not found, no SVG plots (apt-get install gnuplot-nox)\n";
  const auto t_all = std::chrono::steady_clock::now();
  const std::vector<double> weight = expected_seconds(chosen, root);
  double weight_total = 0.0, weight_done = 0.0;
  for (double w : weight) weight_total += w;
  ProgressLine progress(!global.quiet, 0.0);
  std::size_t done = 0;
  for (const StudyDefinition* s : chosen) {
    const std::filesystem::path dir = prepare_run_folder((root / s->name).string(), "reproduce", s->name);
    const std::filesystem::path staging = staging_folder(dir);
    std::filesystem::remove_all(staging);  // of an earlier run that did not finish
    (void)prepare_run_folder(staging.string(), "reproduce", s->name);
    StudyContext ctx;
    ctx.dir = staging;
    ctx.quick = a.quick;
    ctx.seed = a.seed;
    ctx.threads = a.threads;
    ctx.certify = a.certify;
    const std::string name = s->name;
    if (!global.quiet) ctx.progress = [name](const std::string& line) { std::cerr << "sptune: " << name << ": " << line << "\n"; };
    if (plots)
      ctx.plot = [staging, quiet = global.quiet](const std::string& script, const std::string& file) {
        std::string error;
        if (render_svg(script, staging / file, error)) return true;
        if (!quiet) std::cerr << "sptune: warning: plot " << file << " failed: " << error << "\n";
        return false;
      };
    const auto t0 = std::chrono::steady_clock::now();
    const StudyResult r = s->run(ctx);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_file_atomically(staging / "study.json", study_record(*s, r, ctx).dump(2) + "\n");
    write_file_atomically(staging / "timing.json",
                          nlohmann::json{{"wall_seconds", seconds}, {"threads", a.threads}, {"quick", a.quick}}.dump(2) +
                              "\n");
    move_staged_outputs(staging, dir);
    weight_done += weight[done++];
    // Milliseconds of expected time as the steps, so the time left weighs the studies to come.
    progress.update(std::lround(weight_done * 1e3), std::lround(weight_total * 1e3),
                    "study " + std::to_string(done) + "/" + std::to_string(chosen.size()) + " done: " + name + " in " +
                        duration_text(seconds));
    progress.finish();
  }
  write_report(root, global.quiet);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
  std::cout << root.string() << "\n";
  if (!global.quiet) std::cerr << "sptune: " << chosen.size() << " studies in " << std::lround(total) << " s\n";
}

}  // namespace

void add_reproduce_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("reproduce", "regenerate the thesis studies and results/REPRODUCTION.md");
  auto a = std::make_shared<ReproduceArgs>();
  cmd->add_option("study", a->studies, "studies to run (default: all; see --list)");
  cmd->add_flag("--list", a->list, "list the studies with the thesis section each reproduces");
  cmd->add_flag("--quick", a->quick, "short horizons and small populations (CI); output in a temporary folder "
                                     "unless --out is given");
  cmd->add_option("-o,--out", a->out, "output root: <out>/<study>/ and <out>/REPRODUCTION.md (default: results)");
  cmd->add_option("-t,--threads", a->threads, "worker threads (0 = all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--seed", a->seed, "seed of every study's disturbances and GA runs");
  cmd->add_flag("--certify", a->certify,
                "re-simulate each study's GA designs (chosen, knee, extremes) with tight CVODE; "
                "fixed_step_certificate in its study.json");
  cmd->add_flag("--no-plots", a->no_plots, "write no SVG plots (the records and traces are the same)");
  cmd->add_flag("--report", a->report_only, "only regenerate REPRODUCTION.md from the study.json files in --out");
  cmd->callback([a, &global] { run_reproduce(*a, global); });
}

}  // namespace sptune::cli
