// sptune.DesignProblem: the design section of a scenario as the problem
// `sptune design` hands its GA -- the same genes, design samples (drawn for
// the seed), objectives and constraints -- for other optimisers to drive.
// evaluate() runs a batch on sptune's OpenMP evaluator with the GIL
// released; the values do not depend on the thread count.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "ga/openmp_evaluator.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/case_selection.hpp"
#include "optim/design_problem.hpp"
#include "optim/integrator_choice.hpp"
#include "python/bindings.hpp"
#include "python/json_objects.hpp"
#include "python/scenario_handle.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

// The problem refers to its prepared scenario, so both live here, on the heap.
class DesignProblemHandle {
 public:
  DesignProblemHandle(const ScenarioHandle& s, std::uint64_t seed, int threads) : seed_(seed), threads_(threads) {
    if (!s.spec.design) throw InputError(JsonPath{s.source, ""}.where(), "the scenario has no \"design\" section");
    const DesignSpec design = load_from_json<DesignSpec>(*s.spec.design, JsonPath{s.source, "/design"});
    const auto cases =
        case_indices(s.spec, design.cases, JsonPath{s.source, "/design/cases"}, "the design needs at least one case");
    prepared_ = std::make_unique<PreparedScenario>(prepare_scenario(s.spec, s.source));
    (void)resolve_auto_integrator(*prepared_, cases, ControllerSpec{design.controller, design.params}, seed, threads);
    problem_ = std::make_unique<DesignProblem>(design, *prepared_, cases, seed, s.spec.name,
                                               draw_design_samples(s.spec, s.source, design, cases, seed), s.source);
  }

  const DesignProblem& problem() const { return *problem_; }
  std::uint64_t seed() const { return seed_; }
  int threads() const { return threads_; }

  // Rows of X -> (F, G), every row one candidate in the genes' own units.
  py::tuple evaluate(const py::array_t<double, py::array::c_style | py::array::forcecast>& x) const {
    const std::size_t d = problem_->genes().size();
    const bool single = x.ndim() == 1;
    if (x.ndim() > 2 || x.shape(x.ndim() - 1) != static_cast<py::ssize_t>(d))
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

 private:
  std::uint64_t seed_;
  int threads_;
  std::unique_ptr<PreparedScenario> prepared_;
  std::unique_ptr<DesignProblem> problem_;
};

py::array_t<double> bounds(const DesignProblemHandle& h, bool upper) {
  const auto& genes = h.problem().genes();
  py::array_t<double> out(static_cast<py::ssize_t>(genes.size()));
  for (std::size_t i = 0; i < genes.size(); ++i) out.mutable_data()[i] = upper ? genes[i].upper : genes[i].lower;
  return out;
}

}  // namespace

void bind_design_problem(py::module_& m) {
  py::class_<DesignProblemHandle>(m, "DesignProblem", R"(A scenario's design problem, as sptune's GA sees it.

DesignProblem(scenario, seed=1, threads=0): the genes, objectives (minimised) and constraints
(g <= 0 satisfied; g[0] is "every simulation finished") of the scenario's design section, with
its design samples drawn for `seed` as `sptune design --seed` draws them. threads=0 uses every
core. Raises InputError when the scenario has no design section or it is invalid.)")
      .def(py::init<const ScenarioHandle&, std::uint64_t, int>(), py::arg("scenario"), py::arg("seed") = 1,
           py::arg("threads") = 0)
      .def_property_readonly("seed", &DesignProblemHandle::seed)
      .def_property_readonly("threads", &DesignProblemHandle::threads)
      .def_property_readonly("dimension", [](const DesignProblemHandle& h) { return h.problem().genes().size(); })
      .def_property_readonly("gene_names",
                             [](const DesignProblemHandle& h) { return h.problem().layout().gene_names(); })
      .def_property_readonly(
          "gene_kinds",
          [](const DesignProblemHandle& h) {
            std::vector<std::string> out;
            for (const auto& g : h.problem().genes()) out.emplace_back(ga::to_string(g.kind));
            return out;
          },
          "'real', 'log' (searched in ln) or 'integer', per gene.")
      .def_property_readonly("lower", [](const DesignProblemHandle& h) { return bounds(h, false); })
      .def_property_readonly("upper", [](const DesignProblemHandle& h) { return bounds(h, true); })
      .def_property_readonly("objective_names",
                             [](const DesignProblemHandle& h) { return h.problem().objective_labels(); })
      .def_property_readonly("constraint_names",
                             [](const DesignProblemHandle& h) { return h.problem().constraint_labels(); })
      .def_property_readonly("num_objectives", [](const DesignProblemHandle& h) { return h.problem().num_objectives(); })
      .def_property_readonly("num_constraints",
                             [](const DesignProblemHandle& h) { return h.problem().num_constraints(); })
      .def_property_readonly(
          "design_samples",
          [](const DesignProblemHandle& h) { return h.problem().samples() ? h.problem().samples()->count() : 0; },
          "How many sampled conditions every candidate is simulated under (0: the cases only).")
      .def("evaluate", &DesignProblemHandle::evaluate, py::arg("X"),
           R"(Objectives and constraints of candidates: X of shape (n, dimension) gives (F, G) of shapes
(n, num_objectives) and (n, num_constraints); a single row (dimension,) gives 1-D arrays.
Genes are in their own units (not ln). Runs on sptune's evaluator with the GIL released.)")
      .def(
          "decode",
          [](const DesignProblemHandle& h, const std::vector<double>& x) {
            if (x.size() != h.problem().genes().size())
              throw InputError("x", "give " + std::to_string(h.problem().genes().size()) + " genes");
            return to_python(h.problem().layout().parameters(x));
          },
          py::arg("x"), "The controller parameters of candidate x, as a gains.json's controller params.")
      .def_property_readonly(
          "controller_type", [](const DesignProblemHandle& h) { return h.problem().spec().controller; })
      .def("__repr__", [](const DesignProblemHandle& h) {
        return "<sptune.DesignProblem " + h.problem().name() + ": " + std::to_string(h.problem().genes().size()) +
               " genes, " + std::to_string(h.problem().num_objectives()) + " objectives, " +
               std::to_string(h.problem().num_constraints()) + " constraints>";
      });
}

}  // namespace sptune::python
