// DesignProblemHandle: the design problem built as `sptune design` builds
// it, and its batch evaluation on the OpenMP evaluator without the GIL.
#include "python/design_problem_handle.hpp"

#include "ga/openmp_evaluator.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/case_selection.hpp"
#include "optim/integrator_choice.hpp"

namespace py = pybind11;

namespace sptune::python {

DesignProblemHandle::DesignProblemHandle(const ScenarioHandle& s, std::uint64_t seed, int threads,
                                         const std::function<void(DesignSpec&)>& adjust)
    : seed_(seed), threads_(threads) {
  if (!s.spec.design) throw InputError(JsonPath{s.source, ""}.where(), "the scenario has no \"design\" section");
  DesignSpec design = load_from_json<DesignSpec>(*s.spec.design, JsonPath{s.source, "/design"});
  if (adjust) adjust(design);
  const auto cases =
      case_indices(s.spec, design.cases, JsonPath{s.source, "/design/cases"}, "the design needs at least one case");
  prepared_ = std::make_unique<PreparedScenario>(prepare_scenario(s.spec, s.source));
  (void)resolve_auto_integrator(*prepared_, cases, ControllerSpec{design.controller, design.params}, seed, threads);
  problem_ = std::make_unique<DesignProblem>(design, *prepared_, cases, seed, s.spec.name,
                                             draw_design_samples(s.spec, s.source, design, cases, seed), s.source);
}

py::tuple DesignProblemHandle::evaluate(const py::array_t<double, py::array::c_style | py::array::forcecast>& x) const {
  const std::size_t d = problem_->genes().size();
  const bool single = x.ndim() == 1;
  if (x.ndim() < 1 || x.ndim() > 2 || x.shape(x.ndim() - 1) != static_cast<py::ssize_t>(d))
    throw InputError("X", "give an array of shape (n, " + std::to_string(d) + ") or (" + std::to_string(d) +
                              "): one row of " + std::to_string(d) + " genes per candidate");
  ga::EvaluationBatch batch;
  batch.dimension = d;
  batch.decisions.assign(x.data(), x.data() + x.size());
  const std::size_t n = d ? batch.decisions.size() / d : 0;
  batch.seeds.assign(n, seed_);
  ga::EvaluationResults results;
  const std::size_t m = problem_->num_objectives(), k = problem_->num_constraints();
  results.resize(n, m, k);
  {
    py::gil_scoped_release free;
    ga::OpenMpEvaluator(threads_).evaluate(*problem_, batch, results);
  }
  auto shaped = [&](std::vector<double>& values, std::size_t width) {
    py::array_t<double> a = single ? py::array_t<double>(static_cast<py::ssize_t>(width))
                                   : py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(width)});
    std::copy(values.begin(), values.end(), a.mutable_data());
    return a;
  };
  return py::make_tuple(shaped(results.objectives, m), shaped(results.constraints, k));
}

}  // namespace sptune::python
