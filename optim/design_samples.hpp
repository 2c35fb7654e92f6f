#pragma once
// The sampled conditions of a design (design.uncertainty, docs/design.md):
// N draws of the scenario's `uncertainty` section -- the distributions,
// parameters and failure limits `sptune verify` uses -- each applied to every
// design case and prepared once, before the run. The values come from their
// own seed stream, so every candidate meets the same N conditions on any
// number of threads or ranks (common random numbers), and none of them is
// among the fresh samples the chosen design is verified on afterwards.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib/scenario/prepared_scenario.hpp"
#include "optim/design_spec.hpp"
#include "optim/verify/uncertainty_spec.hpp"

namespace sptune {

struct DesignSamples {
  UncertaintySpec uncertainty;              // the scenario's section, resolved
  std::vector<std::string> names;           // the uncertain parameters, application order
  std::vector<std::vector<double>> values;  // one row per sample
  std::vector<PreparedCase> cases;          // sample-major: cases[j * C + k] is design case k under sample j
  std::size_t count() const { return values.size(); }
};

// Null when the design has no `uncertainty` section. Throws InputError
// naming the key when the scenario has no `uncertainty` section, or a case
// cannot be prepared at the ends of the distributions.
std::optional<DesignSamples> draw_design_samples(const ScenarioSpec& scenario, const std::string& source,
                                                 const DesignSpec& design, const std::vector<std::size_t>& cases,
                                                 std::uint64_t seed);

// The seed of design sample `index` in a run with seed `seed`, and the seed
// of the out-of-sample verification after it: two streams that share no draw.
std::uint64_t design_sample_seed(std::uint64_t seed, std::size_t index);
std::uint64_t proof_seed(std::uint64_t seed);

}  // namespace sptune
