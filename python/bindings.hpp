#pragma once
// The parts of the module `sptune._core`, each defined in its own file and
// added to the module by module.cpp.
#include <pybind11/pybind11.h>

namespace sptune::python {

void bind_errors(pybind11::module_& m);          // InputError and the translation of C++ errors
void bind_scenario(pybind11::module_& m);        // Scenario
void bind_simulation(pybind11::module_& m);      // simulate, Simulation, Trace
void bind_design_problem(pybind11::module_& m);  // DesignProblem
void bind_design_run(pybind11::module_& m);      // design, DesignRun
void bind_verification(pybind11::module_& m);    // verify, Verification
void bind_study(pybind11::module_& m);           // studies, reproduce

}  // namespace sptune::python
