#pragma once
// JSON documents and Python objects, both ways: the module's edge, where
// scenario sections, controller parameters and metrics cross as dicts.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace sptune::python {

// null -> None, booleans, integers, floats (exactly), strings, arrays -> list,
// objects -> dict.
pybind11::object to_python(const nlohmann::json& value);

// The inverse for dict (string keys), list, tuple, bool, int, float, str and
// None, and for anything with __index__ or __float__ (NumPy scalars).
// Throws InputError naming `what` for anything else.
nlohmann::json to_json(const pybind11::handle& value, const std::string& what);

}  // namespace sptune::python
