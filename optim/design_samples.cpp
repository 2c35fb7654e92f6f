#include "optim/design_samples.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/did_you_mean.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/number_text.hpp"
#include "lib/config/json_loader.hpp"
#include "optim/verify/uncertain_parameter.hpp"

namespace sptune {

std::uint64_t design_sample_seed(std::uint64_t seed, std::size_t index) {
  return case_seed(seed ^ 0x9e3779b97f4a7c15ULL, index);
}

// verify's sample_seed(proof_seed(seed), i) mixes with another constant, so
// the proof's draws and the design's never coincide.
std::uint64_t proof_seed(std::uint64_t seed) { return case_seed(seed ^ 0xb7e151628aed2a6bULL, 0); }

namespace {

// Sets the parameters an extra sample pins; each must be one of the section's
// and a value its distribution can draw.
void pin_values(const UncertaintySpec& u, const std::vector<std::string>& names,
                const std::map<std::string, double>& pins, std::vector<double>& values, const JsonPath& at) {
  for (const auto& [name, value] : pins) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw InputError(at.key(name).where(),
                       unknown_name_message("parameter of the scenario's uncertainty section", name, names));
    const DistributionSpec& d = u.parameters.at(name);
    const bool drawable = d.values ? std::find(d.values->begin(), d.values->end(), value) != d.values->end()
                                   : value >= d.lowest() && value <= d.highest();
    if (!std::isfinite(value) || !drawable)
      throw InputError(at.key(name).where(),
                       "pinned at " + sig(value) + ", which its distribution cannot draw (" +
                           (d.values ? std::string("one of its values") :
                                       "[" + sig(d.lowest()) + ", " + sig(d.highest()) + "]") +
                           ")");
    values[static_cast<std::size_t>(it - names.begin())] = value;
  }
}

}  // namespace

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
  const auto& extras = design.uncertainty->extra_samples;
  for (std::size_t e = 0; e < extras.size(); ++e) {
    std::vector<double> v = out.uncertainty.draw(design_sample_seed(seed, n + e));
    pin_values(out.uncertainty, out.names, extras[e], v, at.key("extra_samples").index(e));
    out.values.push_back(std::move(v));
  }
  for (std::size_t j = 0; j < out.values.size(); ++j) {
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
