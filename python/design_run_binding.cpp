// sptune.design: a whole design run as `sptune design` makes it -- NSGA-II,
// the chosen point and its refinement, the fixed-step certificate and the
// out-of-sample proof -- returning what its files would hold (pareto.json,
// gains.json, run.json's certificate and proof) as Python objects, without
// writing any file.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "ga/openmp_evaluator.hpp"
#include "lib/config/field_checker.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/version.hpp"
#include "optim/design_certificate.hpp"
#include "optim/design_proof.hpp"
#include "optim/design_report.hpp"
#include "optim/design_run.hpp"
#include "lib/scenario/gains_file.hpp"
#include "python/bindings.hpp"
#include "python/design_problem_handle.hpp"
#include "python/json_objects.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

// Keeps every candidate the GA evaluates, in order: an archive, for
// comparisons that judge an optimiser on everything it evaluated.
class RecordingEvaluator final : public ga::Evaluator {
 public:
  explicit RecordingEvaluator(int threads) : inner_(threads) {}
  std::string name() const override { return inner_.name(); }
  void evaluate(const ga::Problem& problem, const ga::EvaluationBatch& batch, ga::EvaluationResults& results) override {
    inner_.evaluate(problem, batch, results);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const auto x = batch.x(i);
      const auto f = results.f(i), g = results.g(i);
      genes.emplace_back(x.begin(), x.end());
      objectives.emplace_back(f.begin(), f.end());
      constraints.emplace_back(g.begin(), g.end());
    }
  }
  std::vector<std::vector<double>> genes, objectives, constraints;

 private:
  ga::OpenMpEvaluator inner_;
};

struct DesignOutcome {
  nlohmann::json pareto, gains, certificate, proofs = nlohmann::json::array();
  std::vector<double> final_x, final_objectives;
  std::vector<std::vector<double>> front_x, front_f;
  std::vector<std::vector<double>> evaluated_x, evaluated_f, evaluated_g;
  bool refined = false;
  long evaluations = 0;
  double wall_seconds = 0.0;
};

py::array_t<double> matrix(const std::vector<std::vector<double>>& rows, std::size_t width) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(width)});
  double* p = out.mutable_data();
  for (const auto& r : rows) p = std::copy(r.begin(), r.end(), p);
  return out;
}

std::size_t width(const std::vector<std::vector<double>>& rows) { return rows.empty() ? 0 : rows.front().size(); }

DesignOutcome design(const ScenarioHandle& s, std::uint64_t seed, int threads, std::optional<bool> refine,
                     std::optional<std::vector<double>> prefer, bool certify, bool prove,
                     std::optional<std::uint64_t> ga_seed) {
  const DesignProblemHandle handle(s, seed, threads, [&](DesignSpec& d) {
    if (refine) d.refine.enabled = *refine;
    if (prefer) {
      d.prefer = *prefer;
      d.check(FieldChecker(JsonPath{"prefer", ""}));
    }
  });
  const DesignProblem& problem = handle.problem();
  DesignOutcome out;
  DesignResult r;
  RecordingEvaluator evaluator(threads);
  {
    py::gil_scoped_release free;
    r = run_design(problem, {.seed = ga_seed.value_or(seed), .threads = threads, .evaluator = &evaluator});
  }
  out.evaluated_x = std::move(evaluator.genes);
  out.evaluated_f = std::move(evaluator.objectives);
  out.evaluated_g = std::move(evaluator.constraints);
  out.pareto = pareto_json(problem, r);
  out.evaluations = static_cast<long>(r.ga.summary.evaluations);
  out.wall_seconds = r.ga.summary.wall_seconds;
  for (std::size_t i : r.front) {
    const auto x = r.ga.population.x(i), f = r.ga.population.f(i);
    out.front_x.emplace_back(x.begin(), x.end());
    out.front_f.emplace_back(f.begin(), f.end());
  }
  if (r.front.empty()) return out;  // no feasible design: the pareto document says why
  out.final_x = r.final_x;
  out.final_objectives = r.final_result.objectives;
  out.refined = r.refinement_kept();
  out.gains = gains_json(problem, r, handle.prepared(),
                         {s.spec.name, scenario_hash(s.spec), platform_hash(s.spec), kVersion, seed, false});
  py::gil_scoped_release free;
  if (certify)
    if (const auto c = certify_design(problem, r, threads)) out.certificate = certificate_json(*c);
  if (prove && problem.samples())
    for (const DesignProof& p : prove_design(problem, s.spec, s.source, r, {.seed = seed, .threads = threads}))
      out.proofs.push_back(proof_json(p));
  return out;
}

}  // namespace

void bind_design_run(py::module_& m) {
  py::class_<DesignOutcome>(m, "DesignRun", "The results of sptune.design, as its output files would hold them.")
      .def_property_readonly("feasible", [](const DesignOutcome& o) { return !o.front_x.empty(); })
      .def_property_readonly("front_genes", [](const DesignOutcome& o) { return matrix(o.front_x, width(o.front_x)); },
                             "Genes of the final feasible first front, one row per point.")
      .def_property_readonly("front_objectives", [](const DesignOutcome& o) { return matrix(o.front_f, width(o.front_f)); })
      .def_property_readonly("genes", [](const DesignOutcome& o) { return o.final_x; },
                             "The chosen design's genes (refined when the refinement was kept).")
      .def_property_readonly("objectives", [](const DesignOutcome& o) { return o.final_objectives; })
      .def_property_readonly("refined", [](const DesignOutcome& o) { return o.refined; })
      .def_property_readonly("gains", [](const DesignOutcome& o) { return to_python(o.gains); },
                             "The gains.json document: write it with json.dump for sptune export/verify/simulate.")
      .def_property_readonly("pareto", [](const DesignOutcome& o) { return to_python(o.pareto); },
                             "The pareto.json document: the whole final population.")
      .def_property_readonly("fixed_step_certificate", [](const DesignOutcome& o) { return to_python(o.certificate); })
      .def_property_readonly("out_of_sample", [](const DesignOutcome& o) { return to_python(o.proofs); },
                             "The out-of-sample proofs (final design, and the knee when another), as in run.json.")
      .def_property_readonly("evaluations", [](const DesignOutcome& o) { return o.evaluations; })
      .def_property_readonly(
          "evaluated_genes", [](const DesignOutcome& o) { return matrix(o.evaluated_x, width(o.evaluated_x)); },
          "Every candidate the GA evaluated, in order (the initial population first), one row each.")
      .def_property_readonly("evaluated_objectives",
                             [](const DesignOutcome& o) { return matrix(o.evaluated_f, width(o.evaluated_f)); })
      .def_property_readonly("evaluated_constraints",
                             [](const DesignOutcome& o) { return matrix(o.evaluated_g, width(o.evaluated_g)); })
      .def_property_readonly("wall_seconds", [](const DesignOutcome& o) { return o.wall_seconds; });
  m.def("design", &design, py::arg("scenario"), py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("refine") = py::none(), py::arg("prefer") = py::none(), py::arg("certify") = true,
        py::arg("prove") = true, py::arg("ga_seed") = py::none(),
        R"(Run the scenario's design as `sptune design` does and return a DesignRun.

seed, threads: as --seed and --threads (results do not depend on threads).
ga_seed: another seed for the GA alone, the problem (design samples, case seeds) keeping `seed`'s:
  several GA runs on one problem, as a comparison of optimisers needs.
refine: None keeps the design section's setting; False is --no-refine.
prefer: objective weights for the chosen point, as --prefer.
certify, prove: the fixed-step certificate and, for a design over sampled uncertainty, the
out-of-sample proof (both on by default, as on the command line). No file is written.)");
}

}  // namespace sptune::python
