#pragma once
// How a design's genes map onto controller parameters. Each search key is
//   "<param>"                       a gain: one gene (shared) or six (per axis/leg)
//   "<param>.<field>"               the same for a field of an object parameter
//                                   ("network.hidden")
//   "<param>.<variable>.breakpoints"  the moving vertices of one variable of the
//                                   fuzzy system in <param>, as positive gap
//                                   weights (lib/fuzzy/fuzzy_tuning.hpp)
//   "<param>.rules"                 the output term each rule conclusion of that
//                                   system names: integer genes
// in the order of the search map's keys; everything else comes from the base
// parameters.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "ga/gene.hpp"
#include "lib/control/controller_parameters.hpp"
#include "lib/fuzzy/fuzzy_tuning.hpp"
#include "optim/design_spec.hpp"

namespace sptune {

class GainLayout {
 public:
  // Throws InputError naming /design/search/<key> for a key that does not fit
  // the base parameters (no such fuzzy system, variable, ...).
  // Throws InputError naming `source` (the scenario file) and the key.
  explicit GainLayout(const DesignSpec& spec, const std::string& source = "");

  const std::vector<ga::Gene>& genes() const { return genes_; }
  // The corners of the search box: every gene at its lower, or upper, bound.
  std::vector<double> lower_corner() const;
  std::vector<double> upper_corner() const;
  const std::vector<std::string>& gene_names() const { return names_; }  // "k", "g1[3]", "switching.rules[2]", ...

  // Controller parameters for a gene vector (base parameters + genes), as
  // JSON for outputs; a searched fuzzy system is written inline as FLL.
  nlohmann::json parameters(std::span<const double> x) const;

  // The same typed, for simulating: a copy of the typed parameters every
  // candidate starts from, and the candidate's searched values written into
  // such a copy. Numbers go through the parameters' field setters; each fuzzy
  // system searched by breakpoints or rules gets one edited copy of its
  // compiled evaluator, shared by every controller built from `params`. No
  // JSON, no text and no fuzzylite per candidate.
  std::unique_ptr<ControllerParameters> typed_parameters() const { return typed_->clone(); }
  void apply(std::span<const double> x, ControllerParameters& params) const;
  // The gene vector of the base parameters, when every searched value is
  // given there and inside its range; empty otherwise, and `why` (if given)
  // names the value and the reason.
  std::vector<double> from_base(std::string* why = nullptr) const;
  // The searched value of gain `param` in x (one or six numbers); empty if not searched.
  std::vector<double> values(std::span<const double> x, const std::string& param) const;

 private:
  enum class Kind { gain, breakpoints, rules };
  struct Entry {
    Kind kind;
    std::string param;
    std::size_t first, count;
    nlohmann::json::json_pointer pointer;  // gains: where in the parameters
    std::string where;                     // its search key, for messages
    bool per_axis = false;
    bool integer = false;
    std::shared_ptr<const FuzzyBreakpoints> breakpoints;
    std::shared_ptr<const FuzzyRuleConclusions> rules;
  };
  nlohmann::json base_;
  std::map<std::string, std::shared_ptr<const FuzzySystem>> fuzzy_base_;  // by param
  std::map<std::string, std::shared_ptr<const CompiledFuzzy>> fuzzy_compiled_;  // the same, compiled
  std::unique_ptr<const ControllerParameters> typed_;
  std::vector<Entry> entries_;
  std::vector<ga::Gene> genes_;
  std::vector<std::string> names_;
};

}  // namespace sptune
