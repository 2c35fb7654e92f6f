#include "lib/sim/sim_options.hpp"

#include "lib/config/name_choice.hpp"
#include "lib/config/json_saver.hpp"

namespace sptune {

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
