// Bad input raises sptune.InputError (a ValueError) with the message the CLI
// prints after "sptune: error:" -- the file, the JSON key and the limit.
#include <pybind11/pybind11.h>

#include "ga/config_error.hpp"
#include "lib/config/input_error.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace sptune::python {

void bind_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = "Bad input: a scenario, controller or argument sptune refuses. The message names the file, "
                      "the JSON key and the limit, as the command line's error does.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const ga::ConfigError& e) {  // GA settings and checkpoints: input errors too
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });
}

}  // namespace sptune::python
