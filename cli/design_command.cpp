// `sptune design [SCENARIO]`: robust multi-objective gain design (the main
// job). Writes pareto.csv/json, gains.json, history.csv, run.json, a
// checkpoint per generation, traces and SVG plots of the chosen design.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <cstdio>
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "cli/gnuplot_svg.hpp"
#include "cli/progress_line.hpp"
#include "cli/mpi_run.hpp"
#include "ga/mpi_evaluator.hpp"
#include "cli/run_folder.hpp"
#include "cli/simulation_runner.hpp"
#include "ga/stop_signal.hpp"
#include "lib/config/atomic_file.hpp"
#include "lib/config/name_choice.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/version.hpp"
#include "lib/config/number_text.hpp"
#include "optim/bound_contact.hpp"
#include "optim/chattering_check.hpp"
#include "optim/design_certificate.hpp"
#include "optim/design_proof.hpp"
#include "optim/objective_catalogue.hpp"
#include "optim/design_report.hpp"
#include "optim/integrator_choice.hpp"

namespace sptune::cli {
namespace {

struct DesignArgs {
  std::string scenario, out, resume;
  std::uint64_t seed = 1;
  int threads = 0;
  bool no_refine = false;
  bool progress = false;
  bool mpi = false;
  bool no_certificate = false;
  std::vector<double> prefer;
};

// "worst rms_error[x,y,z] = 0.000473 m, worst chattering = 7.6e+07 N/s"
std::string objectives_text(const DesignProblem& problem, const std::vector<double>& f) {
  const auto labels = problem.objective_labels();
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%s = %.4g", i ? ", " : "", labels[i].c_str(), f[i]);
    s += buf;
    const std::string unit = metric_unit(problem.spec().objectives[i]);
    if (!unit.empty() && unit != "-") s += " " + unit;
  }
  return s;
}

// The front (the design gains.json holds marked, and the GA's choice when a
// refinement replaced it) and, when there is a reference point, the
// hypervolume history.
void plot_design(const std::filesystem::path& dir, const DesignProblem& problem, bool refined, bool with_hypervolume,
                 bool quiet) {
  if (!gnuplot_available()) return;  // plot_trace already said so
  auto labels = problem.objective_labels();
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] += " (" + metric_unit(problem.spec().objectives[i]) + ")";
  const std::string head = "set terminal svg size 800,560 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
                           "set datafile separator ','\nset grid\n";
  const std::size_t n = problem.layout().gene_names().size();
  std::string error;
  if (labels.size() >= 2) {
    const std::string csv = "'" + (dir / "pareto.csv").string() + "' every ::1 using ";
    const std::string c1 = std::to_string(n + 1), c2 = std::to_string(n + 2),
                      chosen = std::to_string(n + labels.size() + 2), role = std::to_string(n + labels.size() + 3);
    std::string script = head + "set title 'Pareto front (final population, first front)'\nset xlabel '" + labels[0] +
                         "'\nset ylabel '" + labels[1] + "'\nset logscale xy\nplot " + csv + "(strcol(" + role +
                         ") eq 'refined'?1/0:$" + c1 + "):" + c2 + " with points pt 7 title 'front', " + csv + "($" +
                         chosen + "==1?$" + c1 + ":1/0):" + c2 + " with points pt 9 ps 2.5 lc rgb 'red' title 'chosen (gains.json)'";
    if (refined)
      script += ", " + csv + "(strcol(" + role + ") eq 'ga_choice'?$" + c1 + ":1/0):" + c2 +
                " with points pt 6 ps 2.5 lc rgb 'black' title 'GA choice before refinement'";
    if (!render_svg(script + "\n", dir / "pareto.svg", error) && !quiet)
      std::cerr << "sptune: warning: pareto plot: " << error << "\n";
  }
  if (!with_hypervolume) return;  // said above, with the reason
  std::string hv_unit;  // the product of the objectives' units
  for (const auto& o : problem.spec().objectives) {
    const std::string u = metric_unit(o);
    hv_unit += (hv_unit.empty() ? "" : " x ") + (u.empty() ? std::string("1") : u);
  }
  const std::string hv = head + "set title 'hypervolume per generation'\nset xlabel 'generation'\nset ylabel 'HV (" + hv_unit + ")'\n"
                                "plot '" + (dir / "history.csv").string() + "' every ::1 using 1:3 with linespoints pt 7 notitle\n";
  if (!render_svg(hv, dir / "hypervolume.svg", error) && !quiet) std::cerr << "sptune: warning: HV plot: " << error << "\n";
}

nlohmann::json chattering_json(const ChatteringCheck& c) {
  nlohmann::json j = {{"force_reversal_rate", c.reversal_rate},
                      {"force_reversal_rate_on", c.reversal_where},
                      {"force_reversal_rate_limit", kChatterReversalRate},
                      {"force_swing", c.swing},
                      {"force_swing_limit", kChatterSwing},
                      {"warnings", c.warnings}};
  if (c.margin)
    j["switching_margin"] = {{"on", c.margin_where},
                             {"space", c.margin->leg_space ? "leg" : "task"},
                             {"axis", switching_axis_name(*c.margin)},
                             {"loop_gain", c.margin->loop_gain},
                             {"limit", c.margin->limit},
                             {"stable", c.margin->stable()}};
  return j;
}

// How the design was picked off the front: the rule and each objective's
// normalisation (log10 where the front spans more than two decades).
nlohmann::json choice_json(const DesignProblem& problem, const DesignResult& r) {
  const auto labels = problem.objective_labels();
  nlohmann::json scales = nlohmann::json::array();
  for (std::size_t i = 0; i < labels.size(); ++i)
    scales.push_back({{"objective", labels[i]},
                      {"scale", r.scale.log[i] ? "log10" : "linear"},
                      {"ideal", r.scale.ideal[i]},
                      {"nadir", r.scale.nadir[i]}});
  const bool preference = problem.spec().prefer.has_value();
  return {{"rule", preference ? "preference: smallest weighted sum of normalised objectives"
                              : "knee: closest to the ideal point in normalised objectives"},
          {"weights", r.weights},
          {"log_scale_above_span", kLogScaleSpan},
          {"normalisation", scales},
          {"refinement_rule", kRefinementRule}};
}

// "knee of 12 front points; rms_error in log10"
std::string choice_text(const DesignProblem& problem, const DesignResult& r) {
  std::string s = std::string(problem.spec().prefer ? "preference" : "knee") + " of " + std::to_string(r.front.size()) +
                  " front points";
  const auto labels = problem.objective_labels();
  std::string logs;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (r.scale.log[i]) logs += (logs.empty() ? "" : ", ") + labels[i];
  return logs.empty() ? s : s + "; normalised in log10: " + logs;
}

void run_design_command(const DesignArgs& a, GlobalOptions& global) {
  const auto [spec, source] = load_scenario_input(a.scenario, "design", global.quiet);
  if (!spec.design) throw InputError(JsonPath{source, ""}.where(), "the scenario has no \"design\" section");
  DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{source, "/design"});
  if (a.no_refine) design.refine.enabled = false;
  if (!a.prefer.empty()) {
    design.prefer = a.prefer;
    design.check(FieldChecker(JsonPath{"--prefer", ""}));  // one non-negative weight per objective
  }
  const auto cases = case_indices(spec, design.cases, JsonPath{source, "/design/cases"}, "the design needs at least one case");
  PreparedScenario prepared = prepare_scenario(spec, source);
  // "auto": certify RK4 on the base design before the run (every MPI rank
  // computes the same choice).
  const std::optional<IntegratorChoice> auto_choice =
      resolve_auto_integrator(prepared, cases, ControllerSpec{design.controller, design.params}, a.seed, a.threads);
  const DesignProblem problem(design, prepared, cases, a.seed, spec.name,
                              draw_design_samples(spec, source, design, cases, a.seed), source);
  const MpiRun mpi(a.mpi, a.threads, global.quiet);
  if (mpi.worker()) return mpi.serve(problem);  // rank 0 writes everything
  const auto evaluator = mpi.evaluator();        // releases the workers however this ends
  mpi.describe(static_cast<std::size_t>(design.ga.population), problem.num_parts());
  if (!a.resume.empty() && !std::filesystem::exists(a.resume))
    throw InputError(a.resume, "checkpoint file not found");
  const bool folder_existed = !a.out.empty() && std::filesystem::exists(a.out);
  const auto dir = prepare_run_folder(a.out, "design", spec.name);
  if (auto_choice) std::cout << integrator_choice_summary(*auto_choice) << "\n";

  // --progress is kept for scripts that pass it: progress shows unless -q.
  ProgressLine progress(!global.quiet);
  const auto labels = problem.objective_labels();
  DesignRunOptions opt;
  opt.seed = a.seed;
  opt.threads = a.threads;
  opt.evaluator = evaluator.get();
  opt.checkpoint_path = (dir / "checkpoint.json").string();
  opt.resume_from = a.resume;
  std::atomic<bool> stop{false};
  ga::SigintStop sigint(stop);
  opt.stop_flag = &stop;
  opt.on_generation = [&](const ga::GenerationRecord& g) {
    std::string best;
    for (std::size_t k = 0; k < g.best_objectives.size() && k < labels.size(); ++k)
      best += "  " + labels[k] + " " + sig(g.best_objectives[k], 4);
    progress.update(static_cast<long>(g.generation), design.ga.generations,
                    "generation " + std::to_string(g.generation) + "/" + std::to_string(design.ga.generations) +
                        "  evaluations " + std::to_string(g.evaluations) + "  front " + std::to_string(g.front_size) +
                        "  HV " + sig(g.hypervolume, 4) + (best.empty() ? "" : "  best:" + best));
  };
  DesignResult r;
  try {
    r = run_design(problem, opt);
  } catch (const InputError&) {
    // A refused --resume file (or settings): take back the folder this run made, if still empty.
    std::error_code ec;
    if (!folder_existed && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
    throw;
  } catch (const ga::MpiTaskError& e) {
    progress.finish();
    std::cerr << "sptune: error: the evaluation failed on " << e.what() << "\n"
              << "sptune: the last complete generation is in " << opt.checkpoint_path
              << "; resume with --resume (on any number of ranks)\n";
    global.exit_status = 1;
    return;
  }
  progress.finish();
  if (r.reference_point.empty() && !global.quiet) std::cerr << "sptune: note: hypervolume: " << r.reference_source << "\n";
  // A resume runs on to this design's generation count; a checkpoint already past it runs nothing.
  if (!a.resume.empty() && !global.quiet) {
    const auto from = static_cast<long>(r.ga.summary.resumed_from_generation);
    if (from >= design.ga.generations)
      std::cerr << "sptune: note: the checkpoint is at generation " << from << ", at or past the "
                << design.ga.generations << " generations this design asks for: no generation was run, the outputs "
                << "are the checkpoint's population (raise design.ga.generations to go on)\n";
    else
      std::cerr << "sptune: resumed at generation " << from << ", ran to " << r.ga.summary.generations << "\n";
  }

  write_pareto_csv(dir / "pareto.csv", problem, r);
  write_file_atomically(dir / "pareto.json", pareto_json(problem, r).dump(2) + "\n");
  write_history_csv(dir / "history.csv", r);
  // The base design (the scenario's parameters, e.g. the thesis gains) on the same objectives.
  ClosedLoopSimulator sim;
  const CandidateResult b = problem.evaluate_params(design.params, sim);
  const nlohmann::json base = {{"params", b.params}, {"objectives", b.objectives}, {"violation", b.violation()}};
  std::cout << "base design (design.params): " << objectives_text(problem, b.objectives)
            << (b.violation() > 0 ? "  [infeasible: a case did not finish or a constraint is violated]" : "") << "\n";
  std::string why_not_seeded;
  if (design.ga.seed_with_base && problem.layout().from_base(&why_not_seeded).empty() && !global.quiet)
    std::cerr << "sptune: note: the base design did not seed the GA: " << why_not_seeded << "\n";
  nlohmann::json run = {{"sptune_version", kVersion},
                        {"scenario", spec.name},
                        {"scenario_source", source},
                        {"seed", a.seed},
                        {"threads", a.threads},
                        {"design", save_value(design)},
                        {"objective_names", labels},
                        {"termination", std::string(ga::to_string(r.ga.summary.reason))},
                        {"generations", r.ga.summary.generations},
                        {"evaluations", r.ga.summary.evaluations},
                        {"non_finite_evaluations", r.ga.summary.non_finite_evaluations},
                        {"wall_seconds", r.ga.summary.wall_seconds},
                        {"evaluation_seconds", r.ga.summary.evaluation_seconds},
                        {"engine_seconds", r.ga.summary.engine_seconds},
                        {"resumed_from_generation", r.ga.summary.resumed_from_generation},
                        {"reference_point", r.reference_point},
                        {"reference_point_source", r.reference_source},
                        {"front_size", r.front.size()},
                        {"base_design", base}};
  if (auto_choice)
    run["integrator_choice"] = integrator_choice_json(*auto_choice);
  if (r.front.empty()) {
    write_file_atomically(dir / "run.json", run.dump(2) + "\n");
    write_run_report(dir, global.quiet);
    std::cout << "no feasible design found; see " << (dir / "pareto.json").string() << "\n";
    global.exit_status = 1;
    return;
  }
  // Stopped by the user (Ctrl-C): the outputs of the last whole generation,
  // marked so, without refinement, certificate or proof (a resume finishes them).
  const bool interrupted = r.ga.summary.reason == ga::TerminationReason::stopped_by_user;
  run["choice"] = choice_json(problem, r);
  run["interrupted"] = interrupted;
  const GainsContext ctx{spec.name, scenario_hash(spec), platform_hash(spec), kVersion, a.seed, interrupted};
  write_file_atomically(dir / "gains.json", gains_json(problem, r, prepared, ctx).dump(2) + "\n");
  // Traces of the final design, one per case as the scenario gives it, for the plots.
  std::vector<TraceRecorder> traces;
  for (std::size_t k : cases) {
    const auto& c = prepared.cases[k];
    traces.emplace_back(plot_trace_options(c.options.horizon, c.options.sample_period));
  }
  // Without design samples the re-simulation is of the cases themselves and records them.
  const CandidateResult final_again = problem.evaluate_candidate(r.final_x, sim, problem.samples() ? nullptr : &traces);
  if (problem.samples()) (void)problem.evaluate_cases(r.final_x, sim, traces);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string name = prepared.cases[cases[k]].name;
    traces[k].write_csv(dir / ("trace-" + name + ".csv"));
    plot_trace(dir / ("trace-" + name + ".csv"), dir, name, global.quiet);
  }
  run["final_objectives_resimulated"] = final_again.objectives;
  const ChatteringCheck chatter = check_chattering(problem, r.final_x, final_again);
  run["chattering_check"] = chattering_json(chatter);
  // The evidence that the fixed step was accurate enough for these designs.
  if (interrupted) {
    run["fixed_step_certificate"] = {{"skipped", "interrupted: resume the run to certify its result"}};
  } else if (a.no_certificate) {
    run["fixed_step_certificate"] = {{"skipped", "--no-certificate"}};
  } else if (const auto certificate = certify_design(problem, r, a.threads)) {
    run["fixed_step_certificate"] = certificate_json(*certificate);
    std::cout << certificate_summary(*certificate) << "\n";
    if (!certificate->passed && !global.quiet)
      std::cerr << "sptune: warning: the fixed-step results deviate from tight CVODE by more than "
                << 100 * certificate->threshold << " %; see fixed_step_certificate in run.json\n";
  } else {
    run["fixed_step_certificate"] = skipped_certificate_json(prepared.cases[cases.front()].options.integrator.method);
  }
  // Genes against a search bound: the optimum may lie outside the range.
  nlohmann::json contacts = nlohmann::json::array();
  for (const BoundContact& c : bound_contacts(problem.layout(), r.final_x)) {
    contacts.push_back({{"gene", c.gene}, {"bound", c.bound}, {"value", c.value}, {"limit", c.limit}});
    if (!global.quiet)
      std::cerr << "sptune: note: gene " << c.gene << " = " << sig(c.value, 6) << " lies at its " << c.bound
                << " search bound " << sig(c.limit, 6) << ": the optimum may lie outside the range\n";
  }
  run["bound_contacts"] = contacts;
  // The proof on samples the design never saw.
  std::vector<DesignProof> proofs;
  if (problem.samples()) {
    const DesignSamples& s = *problem.samples();
    run["design_samples"] = {{"parameters", s.names}, {"values", s.values}};
    if (interrupted) {
      run["out_of_sample"] = {{"skipped", "interrupted: resume the run to prove its result"}};
    } else {
      proofs = prove_design(problem, spec, source, r, {.seed = a.seed, .threads = a.threads});
      run["out_of_sample"] = nlohmann::json::array();
      for (const DesignProof& p : proofs) run["out_of_sample"].push_back(proof_json(p));
    }
  }
  write_file_atomically(dir / "run.json", run.dump(2) + "\n");
  plot_design(dir, problem, r.refinement_kept(), !r.reference_point.empty(), global.quiet);
  write_run_report(dir, global.quiet);
  std::cout << "chosen design (" << choice_text(problem, r) << "): " << objectives_text(problem, r.chosen_result.objectives) << "\n";
  if (r.refined)
    std::cout << "after " << design.refine.algorithm << " refinement (" << r.refined->evaluations
              << " evaluations): " << objectives_text(problem, r.final_result.objectives)
              << (r.refined->improved ? "" : "  [not kept: " + std::string(kRefinementRule) + "]") << "\n";
  // A fuzzy system is pages of FLL: the console names it, gains.json holds it.
  nlohmann::json shown = r.final_result.params;
  for (auto it = shown.begin(); it != shown.end(); ++it)
    if (it->is_object() && (it->contains("fll") || it->contains("fis")))
      *it = "<fuzzy system: gains.json; sptune export --fuzzy-dir DIR>";
  std::cout << "gains: " << shown.dump() << "\n";
  print_warnings(chatter.warnings, global.quiet);
  for (const DesignProof& p : proofs) {
    std::cout << proof_summary(p) << "\n";
    print_warnings(p.warnings, global.quiet);
  }
  if (!global.quiet)
    std::cerr << "sptune: wrote " << dir.string() << " (gains.json, pareto.csv, history.csv, run.json, report.html)\n";
  if (interrupted) {
    std::cerr << "sptune: stopped by the user: these outputs are of generation " << r.ga.summary.generations
              << ", not refined, certified or proved; resume with --resume " << opt.checkpoint_path << "\n";
    global.exit_status = 130;
  }
}

}  // namespace

void add_design_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("design", "robust multi-objective gain design (the main job)");
  auto a = std::make_shared<DesignArgs>();
  cmd->add_option("scenario", a->scenario, "scenario JSON with a design section (default: the embedded robust design)");
  cmd->add_option("-o,--out", a->out, "output folder (default runs/<time>-design-<name>)");
  cmd->add_option("--seed", a->seed, "seed of the GA and of the cases' disturbances");
  cmd->add_option("-t,--threads", a->threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--resume", a->resume, "continue from a checkpoint.json of an earlier run");
  cmd->add_flag("--no-refine", a->no_refine, "skip the NLopt refinement of the chosen point");
  cmd->add_flag("--no-certificate", a->no_certificate,
                "skip re-simulating the chosen, knee and extreme designs with tight CVODE (docs/simulation.md)");
  cmd->add_option("--prefer", a->prefer, "objective weights for the chosen point, e.g. 1,0.2 (default: the knee)")
      ->delimiter(',');
  cmd->add_flag("--progress", a->progress, "accepted for older scripts: progress shows unless -q (plain lines when "
                                          "stderr is not a terminal)");
  cmd->add_flag("--mpi", a->mpi,
                "under mpirun: rank 0 runs the design, the other ranks evaluate (--threads each); docs/cluster.md");
  cmd->callback([a, &global] { run_design_command(*a, global); });
}

}  // namespace sptune::cli
