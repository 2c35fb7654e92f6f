#pragma once
// One controller's parameters, typed: the Params struct of its type (read
// from JSON once, at the edge) behind a small interface, so that code that
// does not know the type can build controllers from them and a design can
// write its searched fields. Immutable while shared: a design keeps one
// copy per worker and writes that copy's searched fields per candidate.
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "lib/config/json_path.hpp"
#include "lib/control/controller.hpp"

namespace sptune {

class Platform;
struct FuzzySystemSpec;

class ControllerParameters {
 public:
  virtual ~ControllerParameters() = default;
  virtual std::string_view type() const = 0;
  virtual std::unique_ptr<ControllerParameters> clone() const = 0;

  // A controller with these parameters; `nominal` must outlive it. Cheap:
  // fuzzy systems are shared, not compiled again.
  virtual std::unique_ptr<Controller> make_controller(const Platform& nominal) const = 0;

  // Writes numbers into the number parameter `key` names ("kp",
  // "network.hidden"): one value, or six for a per-axis gain. Throws
  // InputError naming `at` when there is no such parameter or a value lies
  // outside its bounds (the parameter is then unchanged).
  virtual void set_numbers(std::string_view key, std::span<const double> values, const JsonPath& at) = 0;
  // The number parameter `key` names (one value, or six), if there is one.
  virtual std::optional<std::vector<double>> numbers(std::string_view key) const = 0;
  // The fuzzy system parameter `key` names, or null.
  virtual FuzzySystemSpec* fuzzy_system(std::string_view key) = 0;
};

}  // namespace sptune
