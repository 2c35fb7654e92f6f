// sptune.simulate: one case of a scenario, closed loop, as `sptune simulate`
// runs it (same seed per case, same controller checks), so its metrics are
// the CLI's exactly. The trace's NumPy arrays are views of the recorded rows
// (no copy); each keeps the recording alive.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <variant>

#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/gains_file.hpp"
#include "optim/integrator_choice.hpp"
#include "python/bindings.hpp"
#include "python/controller_argument.hpp"
#include "python/json_objects.hpp"
#include "python/scenario_handle.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

struct Simulation {
  std::string case_name;
  std::uint64_t case_seed = 0;
  SimSummary summary;
  std::shared_ptr<const TraceRecorder> trace;
};

using Row = TraceRecorder::Row;

// A read-only view of `width` doubles per row starting at member `first` of
// the rows (width 0: one column).
py::array rows_view(const std::shared_ptr<const TraceRecorder>& trace, const double* first, std::size_t width) {
  const auto n = static_cast<py::ssize_t>(trace->size());
  std::vector<py::ssize_t> shape = {n}, strides = {static_cast<py::ssize_t>(sizeof(Row))};
  if (width) {
    shape.push_back(static_cast<py::ssize_t>(width));
    strides.push_back(sizeof(double));
  }
  if (n == 0) return py::array_t<double>(shape);
  // The capsule owns a reference to the recording: the array outlives the Simulation safely.
  py::capsule owner(new std::shared_ptr<const TraceRecorder>(trace),
                    [](void* p) { delete static_cast<std::shared_ptr<const TraceRecorder>*>(p); });
  py::array out(py::dtype::of<double>(), shape, strides, first, owner);
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}

py::object trace_arrays(const Simulation& s) {
  const auto& t = s.trace;
  py::dict out;
  const Row* r0 = t->rows().empty() ? nullptr : &t->rows().front();
  static const Row empty;
  const Row& first = r0 ? *r0 : empty;
  out["time"] = rows_view(t, &first.t, 0);
  out["reference"] = rows_view(t, first.ref.data(), 6);
  out["pose"] = rows_view(t, first.pose.data(), 6);
  out["leg_forces"] = rows_view(t, first.forces.data(), 6);
  bool sliding = false, estimate = false;
  for (const Row& r : t->rows()) {
    sliding = sliding || r.has_sliding;
    estimate = estimate || r.has_estimate;
  }
  out["sliding"] = sliding ? py::object(rows_view(t, first.sliding.data(), 6)) : py::none();
  out["pose_estimate"] = estimate ? py::object(rows_view(t, first.estimate.data(), 6)) : py::none();
  return out;
}

Simulation simulate(const ScenarioHandle& s, const std::optional<std::string>& case_name, const py::object& controller,
                    std::uint64_t seed, int decimation) {
  JsonPath at;
  const ControllerSpec spec = controller_of(s, controller, at);
  PreparedScenario prepared = prepare_scenario(s.spec, s.source);
  if (prepared.cases.empty()) throw InputError(JsonPath{s.source, ""}.where(), "the scenario has no \"cases\" to simulate");
  std::size_t index = 0;
  if (case_name) {
    index = static_cast<std::size_t>(&prepared.at(*case_name, "case") - prepared.cases.data());
  } else if (prepared.cases.size() > 1) {
    throw InputError("case", "the scenario has " + std::to_string(prepared.cases.size()) +
                                 " cases: name one (Scenario.cases lists them)");
  }
  (void)resolve_auto_integrator(prepared, {index}, spec, seed, 0);
  auto ctrl = make_controller(spec, prepared.nominal, at);
  auto trace = std::make_shared<TraceRecorder>(TraceOptions{.decimation = decimation});
  Simulation out{prepared.cases[index].name, case_seed(seed, index), {}, nullptr};
  {
    py::gil_scoped_release free;
    ClosedLoopSimulator sim;
    out.summary = sim.run(prepared.cases[index].setup(prepared.nominal), *ctrl, out.case_seed, trace.get());
  }
  out.trace = std::move(trace);
  return out;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation", "One closed-loop simulation of a case: status, metrics and trace.")
      .def_property_readonly("case", [](const Simulation& s) { return s.case_name; })
      .def_property_readonly("case_seed", [](const Simulation& s) { return s.case_seed; },
                             "The seed of the case's disturbance and noise (as sptune simulate's metrics.json).")
      .def_property_readonly("status", [](const Simulation& s) { return std::string(to_string(s.summary.status)); },
                             "'completed', or why the run stopped early (e.g. 'left_safety_box').")
      .def_property_readonly("completed", [](const Simulation& s) { return s.summary.ok(); })
      .def_property_readonly("reason", [](const Simulation& s) { return s.summary.reason; })
      .def_property_readonly("stop_time", [](const Simulation& s) { return s.summary.stop_time; })
      .def_property_readonly("samples", [](const Simulation& s) { return s.summary.samples; })
      .def_property_readonly("metrics", [](const Simulation& s) { return to_python(save_value(s.summary.metrics)); },
                             "The metrics, keyed as in sptune simulate's metrics.json.")
      .def_property_readonly("trace", &trace_arrays,
                             "NumPy arrays (read-only views, no copy): time (n,), reference, pose, leg_forces (n, 6), "
                             "sliding and pose_estimate (n, 6) or None.")
      .def("__repr__", [](const Simulation& s) {
        return "<sptune.Simulation " + s.case_name + ": " + std::string(to_string(s.summary.status)) + ", " +
               std::to_string(s.trace->size()) + " trace rows>";
      });
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("case") = py::none(), py::arg("controller") = py::none(),
        py::arg("seed") = 1, py::arg("decimation") = 1,
        R"(Simulate one case of `scenario` in closed loop, as `sptune simulate` does.

case: the case's name (needed when the scenario has more than one).
controller: None (the scenario's), a dict {'type': ..., 'params': {...}} or a gains.json
document, or the path of a file holding either.
seed: the run's seed; the case's own is derived from it and its index, as on the command line.
decimation: keep every N-th control sample in the trace (the metrics use every sample).
Raises InputError for bad input.)");
}

}  // namespace sptune::python
