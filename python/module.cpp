// The extension module behind the Python package `sptune` (python/sptune):
// scenarios, simulations and design problems of the C++ core.
#include <pybind11/pybind11.h>

#include "lib/version.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "sptune's scenarios, closed-loop simulations and design problems";
  m.attr("__version__") = sptune::kVersion;
  sptune::python::bind_errors(m);
  sptune::python::bind_scenario(m);
  sptune::python::bind_simulation(m);
  sptune::python::bind_design_problem(m);
  sptune::python::bind_design_run(m);
  sptune::python::bind_verification(m);
  sptune::python::bind_study(m);
}
