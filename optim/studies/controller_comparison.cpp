#include "optim/studies/controller_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lib/config/json_saver.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {

const ComparisonRun& ControllerComparison::run(const std::string& label, const std::string& case_name) const {
  for (const auto& r : runs)
    if (r.label == label && r.case_name == case_name) return r;
  throw std::logic_error("no comparison run " + label + " / " + case_name);
}

ControllerComparison compare_controllers(const StudyContext& context, StudyResult& result,
                                         const PreparedScenario& scenario,
                                         const std::vector<ComparedController>& controllers,
                                         const ComparisonOptions& options) {
  const double horizon = options.horizon;
  std::vector<SimulationJob> jobs;
  ControllerComparison out;
  for (const auto& c : controllers) {
    const ControllerSpec spec = c.spec ? *c.spec : thesis_controller(c.preset);
    for (std::size_t k = 0; k < scenario.cases.size(); ++k) {
      const PreparedCase& pc = scenario.cases[k];
      if (!c.cases.empty() && std::find(c.cases.begin(), c.cases.end(), pc.name) == c.cases.end()) continue;
      SimulationJob j{.scenario = &scenario, .case_index = k, .controller = spec, .seed = case_seed(context.seed, k)};
      j.horizon = horizon;
      // A quick run checks the study's code, not the motion between samples:
      // without intersamples it costs what it did before (a sanitizer build
      // runs every study quickly).
      j.intersample_points = context.quick ? 0 : options.intersample_points;
      j.force_spectrum = options.force_spectrum;
      if (options.traces) {
        const double h = horizon > 0 ? std::min(horizon, pc.options.horizon) : pc.options.horizon;
        TraceOptions t;
        t.decimation = odd_decimation(std::lround(h / pc.options.sample_period), 1000);
        j.trace = t;
      }
      jobs.push_back(std::move(j));
      out.runs.push_back({c.label, c.spec ? c.preset : "scenarios/thesis/controllers/" + c.preset + ".json", pc.name, {}, {}, {}});
    }
  }
  context.say("simulating " + std::to_string(jobs.size()) + " runs");
  auto outcomes = run_simulations(jobs, context.threads);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    out.runs[i].summary = outcomes[i].summary;
    if (outcomes[i].trace) {
      out.runs[i].trace_file = "trace-" + out.runs[i].label + "-" + out.runs[i].case_name + ".csv";
      context.write(result, out.runs[i].trace_file, outcomes[i].trace->csv());
      out.runs[i].trace = std::move(outcomes[i].trace);
    }
  }
  return out;
}

nlohmann::json comparison_details(const ControllerComparison& c) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : c.runs)
    runs.push_back({{"controller", r.label},
                    {"preset", r.preset},
                    {"case", r.case_name},
                    {"status", std::string(to_string(r.summary.status))},
                    {"reason", r.summary.reason},
                    {"stop_time", r.summary.stop_time},
                    {"metrics", save_value(r.summary.metrics)}});
  return runs;
}

namespace {

double largest_translation_mm(const PerDof<double>& e) { return 1e3 * std::max({e[0], e[1], e[2]}); }

}  // namespace

double max_translation_error_mm(const SimSummary& s) { return largest_translation_mm(s.metrics.max_abs_error); }

double max_translation_error_fine_mm(const SimSummary& s) { return largest_translation_mm(s.metrics.max_abs_error_fine); }

double chattering_per_peak(const EffortMetrics& e) { return e.chattering / std::max(e.peak_force, 1e-9); }

ClaimComparison smooth_forces_rule(std::string what, std::string lhs) {
  return {.what = std::move(what), .lhs = std::move(lhs), .relation = Relation::less,
          .factor = kSmoothChatteringPerPeak};
}

std::string between_samples_cell(const SimSummary& s) {
  const double at_samples = max_translation_error_mm(s), fine = max_translation_error_fine_mm(s);
  std::string cell = sig(fine);
  // Worth saying: the motion between the samples is clearly larger than what
  // the samples show (a ripple at Ts/2 or a limit cycle the samples alias).
  if (fine > kIntersampleRatioWorthSaying * at_samples) cell += " (" + sig(fine / at_samples, 2) + "× the samples')";
  return cell;
}

StudyTable max_error_table(const ControllerComparison& c, const std::string& title) {
  StudyTable t{title,
               {"controller", "case", "status", "x (mm)", "y (mm)", "z (mm)", "α (mrad)", "β (mrad)", "γ (mrad)",
                "x, y, z between samples (mm)", "peak |f| (N)", "chattering (N/s)", "force frequency (Hz)"},
               {}};
  for (const auto& r : c.runs) {
    const auto& m = r.summary.metrics;
    std::vector<std::string> row = {r.label, r.case_name, std::string(to_string(r.summary.status))};
    for (int i = 0; i < 6; ++i) row.push_back(sig(m.max_abs_error[i] * 1e3));
    row.push_back(between_samples_cell(r.summary));
    row.push_back(sig(m.effort.peak_force));
    row.push_back(sig(m.effort.chattering, 2));
    row.push_back(m.effort.dominant_frequency ? sig(*m.effort.dominant_frequency, 3) : "—");
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace sptune
