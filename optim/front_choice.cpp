#include "optim/front_choice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sptune {

double FrontScale::normalised(std::size_t i, double f) const {
  if (i < log.size() && log[i]) {
    // A point beyond the ideal (a refinement step) may reach 0 or below:
    // clamp it far under the front rather than take log of it.
    const double lo = std::log10(ideal[i]), hi = std::log10(nadir[i]);
    return (std::log10(std::max(f, ideal[i] * 1e-12)) - lo) / (hi - lo);
  }
  const double span = nadir[i] - ideal[i];
  return span > 0.0 ? (f - ideal[i]) / span : 0.0;
}

FrontScale front_scale(const std::vector<std::vector<double>>& front) {
  if (front.empty()) throw std::invalid_argument("front_scale: empty front");
  FrontScale s{front[0], front[0], {}};
  for (const auto& f : front)
    for (std::size_t i = 0; i < f.size(); ++i) {
      s.ideal[i] = std::min(s.ideal[i], f[i]);
      s.nadir[i] = std::max(s.nadir[i], f[i]);
    }
  s.log.resize(s.ideal.size());
  for (std::size_t i = 0; i < s.ideal.size(); ++i)
    s.log[i] = s.ideal[i] > 0.0 && std::isfinite(s.nadir[i]) && s.nadir[i] > kLogScaleSpan * s.ideal[i];
  return s;
}

std::size_t choose_point(const std::vector<std::vector<double>>& front, const std::optional<std::vector<double>>& w) {
  const FrontScale s = front_scale(front);
  std::size_t best = 0;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < front.size(); ++k) {
    double score = 0.0;
    for (std::size_t i = 0; i < front[k].size(); ++i) {
      const double u = s.normalised(i, front[k][i]);
      score += w ? (*w)[i] * u : u * u;
    }
    if (score < best_score) {
      best_score = score;
      best = k;
    }
  }
  return best;
}

}  // namespace sptune
