#include "ga/problems/zdt.hpp"

#include <cmath>
#include <numbers>

#include "ga/config_error.hpp"
#include "ga/non_dominated_sort.hpp"

namespace sptune::ga {
namespace {

constexpr double pi = std::numbers::pi;

double zdt6_f1(double x1) { return 1.0 - std::exp(-4.0 * x1) * std::pow(std::sin(6.0 * pi * x1), 6); }

// Keeps the first front of a sample of a 2-objective curve.
std::vector<double> first_front(const std::vector<double>& points) {
  const std::vector<double> feasible(points.size() / 2, 0.0);
  std::vector<double> out;
  const Fronts fronts = non_dominated_sort(points, 2, feasible);
  for (std::size_t i : fronts.front()) {
    out.push_back(points[2 * i]);
    out.push_back(points[2 * i + 1]);
  }
  return out;
}

// Smallest f1 of ZDT6: 1 - max of exp(-4 x) sin^6(6 pi x), attained on
// [0, 1/6] where that product is unimodal (golden-section search).
double zdt6_f1_min() {
  double a = 0.0, b = 1.0 / 6.0;
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200; ++i) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (zdt6_f1(c) < zdt6_f1(d)) b = d;
    else a = c;
  }
  return zdt6_f1(0.5 * (a + b));
}

}  // namespace

Zdt::Zdt(int id, std::size_t dimension) : id_(id), dimension_(dimension) {
  if (id != 1 && id != 2 && id != 3 && id != 4 && id != 6)
    throw ConfigError("ZDT id = " + std::to_string(id) + ": allowed values are 1, 2, 3, 4, 6");
  if (dimension_ == 0) dimension_ = id == 4 || id == 6 ? 10 : 30;
  if (dimension_ < 2) throw ConfigError("ZDT dimension = " + std::to_string(dimension) + ": need >= 2");
}

std::vector<Gene> Zdt::genes() const {
  std::vector<Gene> g(dimension_, Gene{0.0, 1.0});
  if (id_ == 4)
    for (std::size_t i = 1; i < dimension_; ++i) g[i] = Gene{-5.0, 5.0};
  return g;
}

void Zdt::do_evaluate(std::span<const double> x, const EvaluationContext&, std::span<double> f,
                      std::span<double>) const {
  const auto rest = static_cast<double>(x.size() - 1);
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i)
    sum += id_ == 4 ? x[i] * x[i] - 10.0 * std::cos(4.0 * pi * x[i]) : x[i];
  double g;
  if (id_ == 4) g = 1.0 + 10.0 * rest + sum;
  else if (id_ == 6) g = 1.0 + 9.0 * std::pow(sum / rest, 0.25);
  else g = 1.0 + 9.0 * sum / rest;
  const double f1 = id_ == 6 ? zdt6_f1(x[0]) : x[0];
  const double r = f1 / g;
  double h;
  switch (id_) {
    case 2:
    case 6: h = 1.0 - r * r; break;
    case 3: h = 1.0 - std::sqrt(r) - r * std::sin(10.0 * pi * f1); break;
    default: h = 1.0 - std::sqrt(r); break;
  }
  f[0] = f1;
  f[1] = g * h;
}

std::vector<double> Zdt::pareto_front(std::size_t n) const {
  std::vector<double> pts;
  if (n == 0) return pts;
  const double step = n > 1 ? 1.0 / static_cast<double>(n - 1) : 0.0;
  const double f1_min = id_ == 6 ? zdt6_f1_min() : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * step;
    const double f1 = id_ == 6 ? f1_min + t * (1.0 - f1_min) : t;
    double f2;
    switch (id_) {
      case 2:
      case 6: f2 = 1.0 - f1 * f1; break;
      case 3: f2 = 1.0 - std::sqrt(f1) - f1 * std::sin(10.0 * pi * f1); break;
      default: f2 = 1.0 - std::sqrt(f1); break;
    }
    pts.push_back(f1);
    pts.push_back(f2);
  }
  return id_ == 3 ? first_front(pts) : pts;
}

}  // namespace sptune::ga
