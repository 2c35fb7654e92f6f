#include "optim/bound_contact.hpp"

#include <cmath>

namespace sptune {

std::vector<BoundContact> bound_contacts(const GainLayout& layout, std::span<const double> x, double tolerance) {
  std::vector<BoundContact> out;
  const auto genes = layout.genes();
  const auto& names = layout.gene_names();
  for (std::size_t i = 0; i < genes.size() && i < x.size(); ++i) {
    const ga::Gene& g = genes[i];
    const bool log = g.kind == ga::GeneKind::log;
    const auto u = [log](double v) { return log ? std::log(v) : v; };
    const double width = u(g.upper) - u(g.lower);
    if (!(width > 0.0)) continue;
    const double t = (u(x[i]) - u(g.lower)) / width;  // 0 at the lower bound, 1 at the upper
    if (t <= tolerance) out.push_back({names[i], "lower", x[i], g.lower});
    if (t >= 1.0 - tolerance) out.push_back({names[i], "upper", x[i], g.upper});
  }
  return out;
}

}  // namespace sptune
