#include "ga/problems/dtlz2.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include "ga/config_error.hpp"

namespace sptune::ga {

Dtlz2::Dtlz2(std::size_t objectives, std::size_t k) : m_(objectives), k_(k) {
  if (m_ < 2) throw ConfigError("DTLZ2 objectives = " + std::to_string(m_) + ": need >= 2");
  if (k_ < 1) throw ConfigError("DTLZ2 k = 0: need >= 1");
}

void Dtlz2::do_evaluate(std::span<const double> x, const EvaluationContext&, std::span<double> f,
                        std::span<double>) const {
  constexpr double half_pi = std::numbers::pi / 2.0;
  double g = 0.0;
  for (std::size_t i = m_ - 1; i < x.size(); ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  for (std::size_t j = 0; j < m_; ++j) {
    // f_j = (1+g) cos(x_1 pi/2) ... cos(x_{M-1-j} pi/2) [sin(x_{M-j} pi/2) unless j = 0]
    double v = 1.0 + g;
    const std::size_t cosines = m_ - 1 - j;
    for (std::size_t i = 0; i < cosines; ++i) v *= std::cos(x[i] * half_pi);
    if (j > 0) v *= std::sin(x[cosines] * half_pi);
    f[j] = v;
  }
}

std::vector<double> Dtlz2::pareto_front(std::size_t n) const {
  // Lattice: all weight vectors with entries h/H summing to 1.
  auto lattice_size = [&](std::size_t h) {
    double c = 1.0;  // C(h + m - 1, m - 1)
    for (std::size_t i = 1; i < m_; ++i) c = c * static_cast<double>(h + i) / static_cast<double>(i);
    return c;
  };
  std::size_t divisions = 1;
  while (lattice_size(divisions) < static_cast<double>(n)) ++divisions;
  std::vector<double> out, w(m_);
  std::function<void(std::size_t, std::size_t)> fill = [&](std::size_t j, std::size_t left) {
    if (j + 1 == m_) {
      w[j] = static_cast<double>(left);
      double norm = 0.0;
      for (double v : w) norm += v * v;
      norm = std::sqrt(norm);
      for (double v : w) out.push_back(v / norm);
      return;
    }
    for (std::size_t h = 0; h <= left; ++h) {
      w[j] = static_cast<double>(h);
      fill(j + 1, left - h);
    }
  };
  fill(0, divisions);
  return out;
}

}  // namespace sptune::ga
