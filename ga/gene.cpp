#include "ga/gene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ga/config_error.hpp"

namespace sptune::ga {

std::string_view to_string(GeneKind kind) {
  switch (kind) {
    case GeneKind::real: return "real";
    case GeneKind::integer: return "integer";
    case GeneKind::log: return "log";
  }
  return "?";
}

GeneKind gene_kind_from_string(std::string_view name) {
  for (auto k : {GeneKind::real, GeneKind::integer, GeneKind::log})
    if (name == to_string(k)) return k;
  throw ConfigError("gene kind '" + std::string(name) + "': allowed values are real, integer, log");
}

void validate_genes(const std::vector<Gene>& genes) {
  if (genes.empty()) throw ConfigError("genes: the problem has no genes (need at least 1)");
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const Gene& g = genes[i];
    const std::string where = "genes[" + std::to_string(i) + "]";
    if (!std::isfinite(g.lower) || !std::isfinite(g.upper))
      throw ConfigError(where + ": bounds must be finite (got [" + format_number(g.lower) + ", " +
                        format_number(g.upper) + "])");
    if (g.lower > g.upper)
      throw ConfigError(where + ": lower bound " + format_number(g.lower) + " > upper bound " +
                        format_number(g.upper) + " (need lower <= upper)");
    if (g.kind == GeneKind::log && g.lower <= 0.0)
      throw ConfigError(where + ": a log gene needs lower > 0 (got " + format_number(g.lower) + ")");
    if (g.kind == GeneKind::integer && std::ceil(g.lower) > std::floor(g.upper))
      throw ConfigError(where + ": integer gene range [" + format_number(g.lower) + ", " +
                        format_number(g.upper) + "] contains no integer");
  }
}

SearchSpace::SearchSpace(std::vector<Gene> genes) : genes_(std::move(genes)) {
  validate_genes(genes_);
  lower_.reserve(genes_.size());
  upper_.reserve(genes_.size());
  for (const Gene& g : genes_) {
    switch (g.kind) {
      case GeneKind::real:
        lower_.push_back(g.lower);
        upper_.push_back(g.upper);
        break;
      case GeneKind::log:
        lower_.push_back(std::log(g.lower));
        upper_.push_back(std::log(g.upper));
        break;
      case GeneKind::integer:
        lower_.push_back(std::ceil(g.lower) - 0.5);
        upper_.push_back(std::floor(g.upper) + 0.5);
        break;
    }
  }
}

double SearchSpace::encode(std::size_t i, double x) const {
  return genes_[i].kind == GeneKind::log ? std::log(x) : x;
}

double SearchSpace::decode(std::size_t i, double u) const {
  const Gene& g = genes_[i];
  switch (g.kind) {
    case GeneKind::real: return std::clamp(u, g.lower, g.upper);
    case GeneKind::log: return std::clamp(std::exp(u), g.lower, g.upper);
    case GeneKind::integer: return std::clamp(std::round(u), std::ceil(g.lower), std::floor(g.upper));
  }
  return u;
}

}  // namespace sptune::ga
