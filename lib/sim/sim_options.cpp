#include "lib/sim/sim_options.hpp"

#include "lib/config/did_you_mean.hpp"
#include "lib/config/json_saver.hpp"

namespace sptune {
namespace {

void check_choice(const FieldChecker& c, std::string_view key, const std::string& value,
                  const std::vector<std::string>& allowed) {
  for (const auto& a : allowed)
    if (a == value) return;
  std::string msg = "unknown value \"" + value + "\"";
  const std::string guess = closest_name(value, allowed);
  if (!guess.empty()) msg += " (did you mean \"" + guess + "\"?)";
  std::string all;
  for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
  c.fail(key, msg + "; allowed: " + all);
}

}  // namespace

void MeasurementSpec::check(const FieldChecker& c) const { check_choice(c, "mode", mode, {"ideal", "legs"}); }

void IntegratorSpec::check(const FieldChecker& c) const {
  check_choice(c, "method", method, {"rk4", "cvode_adams", "cvode_bdf"});
}

void SimOptions::check(const FieldChecker& c) const {
  if (sample_period > horizon) c.fail("sample_period", "must not exceed the horizon");
}

void SimOptions::validate() const {
  // Options built in code get the same checks as loaded ones.
  const JsonPath at{"", "/simulation"};
  SimOptions copy;
  load_value(save_value(*this), at, copy, FieldDoc{});
}

}  // namespace sptune
