#pragma once
// Decision variables. Every gene has bounds and a kind; the variation operators
// act on a per-gene *search coordinate* so one SBX/mutation code serves all:
//   real     u = x                on [lower, upper]
//   log      u = ln x             on [ln lower, ln upper]   (gains spanning decades)
//   integer  u = x (rounded back) on [lo - 1/2, hi + 1/2], lo = ceil(lower), hi = floor(upper),
//            so each integer owns an equal share of the search interval.
#include <cstddef>
#include <string_view>
#include <vector>

namespace sptune::ga {

enum class GeneKind { real, integer, log };

std::string_view to_string(GeneKind kind);
GeneKind gene_kind_from_string(std::string_view name);  // throws ConfigError

struct Gene {
  double lower = 0.0;
  double upper = 1.0;
  GeneKind kind = GeneKind::real;

  bool operator==(const Gene&) const = default;
};

// Throws ConfigError naming genes[i] when bounds are not finite, lower > upper,
// a log gene has lower <= 0, or an integer gene's range holds no integer.
void validate_genes(const std::vector<Gene>& genes);

// The search coordinates of a validated gene list.
class SearchSpace {
 public:
  explicit SearchSpace(std::vector<Gene> genes);

  std::size_t size() const { return genes_.size(); }
  const Gene& gene(std::size_t i) const { return genes_[i]; }
  double lower(std::size_t i) const { return lower_[i]; }  // in search coordinates
  double upper(std::size_t i) const { return upper_[i]; }

  double encode(std::size_t i, double x) const;
  // Back to the problem's coordinates: exp / round, then clamped to the bounds.
  double decode(std::size_t i, double u) const;

 private:
  std::vector<Gene> genes_;
  std::vector<double> lower_, upper_;
};

}  // namespace sptune::ga
