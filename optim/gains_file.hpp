#pragma once
// Reading a gains.json of `sptune design` (scenarios/schema/gains.schema.json)
// back: `export` and `simulate -c` take the chosen controller from it. Only
// what they use is read; the rest of the file (objectives, parameter table)
// is a record for people and is not checked here.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "lib/control/controller_registry.hpp"

namespace sptune {

struct GainsFile {
  ControllerSpec controller;  // loaded and resolved like a controller file
  std::string scenario;       // "" when absent
  std::string scenario_hash;  // "" when absent
  std::uint64_t seed = 0;
};

// A document that is a gains file rather than a controller file: an object
// with "schema_version" and "controller".
bool is_gains_document(const nlohmann::json& doc);

// Throws InputError naming `source` and the JSON path: not an object, another
// schema_version, a controller that does not load, a wrongly typed record.
GainsFile load_gains(const nlohmann::json& doc, const std::string& source);

}  // namespace sptune
