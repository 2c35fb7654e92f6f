#include "lib/sim/sim_options.hpp"

#include <filesystem>

#include "lib/config/json_file.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/name_choice.hpp"
#include "lib/config/referenced_file.hpp"

namespace sptune {

void MeasurementSpec::check(const FieldChecker& c) const {
  if (uses_network() && !network)
    c.fail("network", "mode " + std::string(enum_name(mode)) + " needs a trained network file (sptune fk-train)");
  if (!uses_network() && network) c.fail("network", "only modes legs_nn and legs_hybrid use a network");
}

void MeasurementSpec::resolve(const FieldChecker& c) {
  if (!network || fk_network) return;
  const ReferencedFile file = read_referenced_file(c, "network", *network, "network file");
  fk_network = std::make_shared<const FkNetwork>(
      load_fk_network(parse_json_text(file.text, file.origin), JsonPath{file.origin, ""}));
  // Saved as the file that was read: a copy of this document elsewhere
  // (a run folder) still finds it.
  network = file.origin.front() == '<' ? file.origin : std::filesystem::absolute(file.origin).lexically_normal().string();
}

void IntegratorSpec::check(const FieldChecker& c) const {
  check_choice(c, "first_step", first_step, {"learnt", "estimate"});
  check_choice(c, "erk_table", erk_table, {"dormand_prince", "bogacki_shampine"});
}

std::vector<double> IntegratorSpec::atol_per_state() const {
  if (atol) return std::vector<double>(12, *atol);
  const double kinds[4] = {atol_position, atol_angle, atol_velocity, atol_angular_velocity};
  std::vector<double> a(12);
  for (std::size_t i = 0; i < 12; ++i) a[i] = kinds[i / 3];
  return a;
}

void SimOptions::check(const FieldChecker& c) const {
  if (sample_period > horizon) c.fail("sample_period", "must not exceed the horizon");
}

void SimOptions::validate() const {
  // Options built in code get the same checks as loaded ones.
  const JsonPath at{"", "/simulation"};
  SimOptions copy;
  nlohmann::json doc = save_value(*this);
  if (measurement.uses_network()) {
    // The network is checked where it is loaded; not read again for each simulation.
    if (!measurement.fk_network)
      throw InputError(at.key("measurement").key("network").where(), "the network was not loaded");
    doc["measurement"].erase("network");
    doc["measurement"]["mode"] = save_value(MeasurementMode::legs);
  }
  load_value(doc, at, copy, FieldDoc{});
}

}  // namespace sptune
