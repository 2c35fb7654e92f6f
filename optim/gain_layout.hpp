#pragma once
// How a design's genes map onto controller parameters: each searched
// parameter is one gene (a shared value) or six (per axis/leg), in the order
// of the search map's keys; everything else comes from the base parameters.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "ga/gene.hpp"
#include "optim/design_spec.hpp"

namespace sptune {

class GainLayout {
 public:
  explicit GainLayout(const DesignSpec& spec);

  const std::vector<ga::Gene>& genes() const { return genes_; }
  const std::vector<std::string>& gene_names() const { return names_; }  // "k", "g1[3]", ...

  // Controller parameters for a gene vector (base parameters + genes).
  nlohmann::json parameters(std::span<const double> x) const;
  // The gene vector of the base parameters, when every searched value is
  // given there and inside its range; empty otherwise.
  std::vector<double> from_base() const;
  // The searched value of `param` in x (one or six numbers); empty if not searched.
  std::vector<double> values(std::span<const double> x, const std::string& param) const;

 private:
  struct Entry {
    std::string param;
    std::size_t first;
    bool per_axis;
  };
  nlohmann::json base_;
  std::vector<Entry> entries_;
  std::vector<ga::Gene> genes_;
  std::vector<std::string> names_;
};

}  // namespace sptune
