#include "optim/design_samples.hpp"

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "optim/verify/uncertain_parameter.hpp"

namespace sptune {

std::uint64_t design_sample_seed(std::uint64_t seed, std::size_t index) {
  return case_seed(seed ^ 0x9e3779b97f4a7c15ULL, index);
}

// verify's sample_seed(proof_seed(seed), i) mixes with another constant, so
// the proof's draws and the design's never coincide.
std::uint64_t proof_seed(std::uint64_t seed) { return case_seed(seed ^ 0xb7e151628aed2a6bULL, 0); }

std::optional<DesignSamples> draw_design_samples(const ScenarioSpec& scenario, const std::string& source,
                                                 const DesignSpec& design, const std::vector<std::size_t>& cases,
                                                 std::uint64_t seed) {
  if (!design.uncertainty) return std::nullopt;
  const JsonPath at{source, "/design/uncertainty"};
  if (!scenario.uncertainty)
    throw InputError(at.where(), "the design samples the scenario's \"uncertainty\" section, and the scenario has "
                                 "none: add one (docs/verify.md)");
  DesignSamples out;
  out.uncertainty = load_from_json<UncertaintySpec>(*scenario.uncertainty, JsonPath{source, "/uncertainty"});
  out.names = out.uncertainty.parameter_names();
  const std::size_t n = static_cast<std::size_t>(design.uncertainty->samples);
  for (std::size_t j = 0; j < n; ++j) out.values.push_back(out.uncertainty.draw(design_sample_seed(seed, j)));
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k : cases) {
      CaseSpec c = scenario.cases[k];
      for (std::size_t i = 0; i < out.names.size(); ++i) apply_uncertain_value(scenario, c, out.names[i], out.values[j][i]);
      try {
        out.cases.push_back(prepare_case(scenario, c, JsonPath{source, "/cases/" + std::to_string(k)}));
      } catch (const InputError& e) {
        throw InputError(JsonPath{source, "/uncertainty/parameters"}.where(),
                         "design sample " + std::to_string(j) + ": " + e.what());
      }
    }
  }
  return out;
}

}  // namespace sptune
