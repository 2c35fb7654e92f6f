#pragma once
// Derivative-free local search with NLopt (BOBYQA or COBYLA) inside a gene
// box, from a start point: the refinement step after a GA run. Log genes
// are searched in ln x, as the GA does. `score` is minimised; it also says
// whether a point may be kept (a feasible one), and the best kept point is
// returned — never a point worse than the start.
#include <functional>
#include <string>
#include <vector>

#include "ga/gene.hpp"

namespace sptune {

struct LocalSearchResult {
  std::vector<double> x;  // best kept point (the start if nothing better)
  double best = 0.0;      // its score
  bool improved = false;
  int evaluations = 0;
  std::string status;     // NLopt's result code
};

using LocalScore = std::function<double(const std::vector<double>& x, bool& keep)>;

// algorithm: "bobyqa" or "cobyla".
LocalSearchResult local_search(const std::vector<ga::Gene>& genes, const std::vector<double>& start,
                               double start_score, const LocalScore& score, const std::string& algorithm,
                               int max_evaluations);

}  // namespace sptune
