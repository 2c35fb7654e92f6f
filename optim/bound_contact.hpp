#pragma once
// Genes of a design that end up against a search bound: the optimum may lie
// outside the range searched, so the design says which gene and which bound.
// "Against" means within `tolerance` of the gene's range from the bound,
// measured in log space for log genes (docs/design.md).
#include <span>
#include <string>
#include <vector>

#include "optim/gain_layout.hpp"

namespace sptune {

struct BoundContact {
  std::string gene;   // e.g. "k", "g1[3]"
  std::string bound;  // "lower" | "upper"
  double value = 0.0;
  double limit = 0.0;  // the bound itself
};

std::vector<BoundContact> bound_contacts(const GainLayout& layout, std::span<const double> x, double tolerance = 0.01);

}  // namespace sptune
