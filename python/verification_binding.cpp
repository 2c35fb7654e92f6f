// sptune.verify: `sptune verify`'s Monte-Carlo run of a controller over a
// scenario's uncertainty section, returning the failure probability with its
// Clopper-Pearson interval, per-metric statistics, and every sample's
// parameters and metrics as NumPy arrays; no file is written.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "lib/scenario/case_selection.hpp"
#include "optim/integrator_choice.hpp"
#include "optim/verify/verification_run.hpp"
#include "optim/verify/verification_settings.hpp"
#include "python/bindings.hpp"
#include "python/controller_argument.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

struct Verification {
  std::vector<std::string> parameter_names, metric_labels;
  VerificationResult result;
};

// One row per sample; metrics of a sample that did not finish are NaN.
py::array_t<double> sample_matrix(const Verification& v, bool metrics) {
  const std::size_t width = metrics ? v.metric_labels.size() : v.parameter_names.size();
  py::array_t<double> out({static_cast<py::ssize_t>(v.result.samples.size()), static_cast<py::ssize_t>(width)});
  double* p = out.mutable_data();
  for (const SampleRecord& s : v.result.samples) {
    const std::vector<double>& row = metrics ? s.metrics : s.values;
    for (std::size_t j = 0; j < width; ++j)
      *p++ = (metrics && !s.finished()) || j >= row.size() ? std::numeric_limits<double>::quiet_NaN() : row[j];
  }
  return out;
}

Verification verify(const ScenarioHandle& s, const py::object& controller, std::optional<long> samples,
                    std::uint64_t seed, int threads, std::optional<int> delay, bool sensitivity) {
  JsonPath controller_at;
  const ControllerSpec spec = controller_of(s, controller, controller_at);
  ScenarioSpec scenario = s.spec;
  (void)resolve_auto_integrator(scenario, s.source, spec, seed, threads);
  JsonPath at;
  const UncertaintySpec u = verification_uncertainty(scenario, s.source, {samples, delay, std::nullopt, ""}, at);
  const auto cases = case_indices(scenario, u.cases, at.key("cases"), "the scenario has no cases to verify");
  const VerificationProblem problem(scenario, s.source, u, cases, spec);
  Verification out{problem.parameter_names(), problem.metric_labels(), {}};
  py::gil_scoped_release free;
  out.result = run_verification(problem, {.samples = u.samples, .seed = seed, .threads = threads,
                                          .sensitivity = sensitivity});
  return out;
}

}  // namespace

void bind_verification(py::module_& m) {
  py::class_<Verification>(m, "Verification", "The results of sptune.verify.")
      .def_property_readonly("samples", [](const Verification& v) { return v.result.samples.size(); })
      .def_property_readonly("failures", [](const Verification& v) { return v.result.failures; })
      .def_property_readonly("completed", [](const Verification& v) { return v.result.completed; },
                             "Samples whose every case finished.")
      .def_property_readonly(
          "failure_probability",
          [](const Verification& v) {
            return static_cast<double>(v.result.failures) / static_cast<double>(v.result.samples.size());
          })
      .def_property_readonly("failure_interval",
                             [](const Verification& v) { return std::make_pair(v.result.failure_interval[0],
                                                                               v.result.failure_interval[1]); },
                             "The 95 % Clopper-Pearson interval of the failure probability.")
      .def_property_readonly("parameter_names", [](const Verification& v) { return v.parameter_names; })
      .def_property_readonly("metric_names", [](const Verification& v) { return v.metric_labels; })
      .def_property_readonly("parameters", [](const Verification& v) { return sample_matrix(v, false); },
                             "(samples, parameters): each sample's drawn values.")
      .def_property_readonly("metrics", [](const Verification& v) { return sample_matrix(v, true); },
                             "(samples, metrics): each sample's metrics, NaN where it did not finish.")
      .def_property_readonly(
          "failed",
          [](const Verification& v) {
            std::vector<bool> out;
            for (const SampleRecord& s : v.result.samples) out.push_back(s.failed);
            return out;
          })
      .def_property_readonly(
          "failure_reasons",
          [](const Verification& v) {
            std::vector<std::string> out;
            for (const SampleRecord& s : v.result.samples) out.push_back(s.failure);
            return out;
          })
      .def_property_readonly(
          "statistics",
          [](const Verification& v) {
            py::dict out;
            for (std::size_t i = 0; i < v.metric_labels.size() && i < v.result.statistics.size(); ++i) {
              const SampleStatistics& st = v.result.statistics[i];
              py::dict d;
              d["count"] = st.count;
              d["mean"] = st.mean;
              d["p50"] = st.p50;
              d["p95"] = st.p95;
              d["p99"] = st.p99;
              d["max"] = st.max;
              out[py::str(v.metric_labels[i])] = d;
            }
            return out;
          },
          "Per metric, over the samples that finished: count, mean, p50, p95, p99, max.")
      .def_property_readonly(
          "sensitivity",
          [](const Verification& v) {
            py::list out;
            for (const GainSensitivity& g : v.result.sensitivity) {
              py::dict d;
              d["gain"] = g.gain;
              d["elasticity"] = g.elasticity;
              out.append(d);
            }
            return out;
          },
          "One-at-a-time gain elasticities, most sensitive first (empty unless sensitivity=True).");
  m.def("verify", &verify, py::arg("scenario"), py::arg("controller") = py::none(), py::arg("samples") = py::none(),
        py::arg("seed") = 1, py::arg("threads") = 0, py::arg("delay") = py::none(), py::arg("sensitivity") = false,
        R"(Verify a controller over the scenario's uncertainty section, as `sptune verify` does.

controller: None (the scenario's), a dict or gains.json document, or a path.
samples, seed, threads, delay: as --samples, --seed, --threads, --delay.
sensitivity: also the one-at-a-time gain elasticities (off by default here).
No file is written.)");
}

}  // namespace sptune::python
