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
#include "python/design_problem_handle.hpp"
#include "python/scenario_handle.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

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
