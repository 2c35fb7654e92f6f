#include "ga/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <numeric>
#include <stdexcept>

namespace sptune::ga {
namespace {

// Row indices ordered by a comparator over rows of width m.
template <class Less>
std::vector<std::size_t> row_order(const std::vector<double>& points, std::size_t m, Less less) {
  std::vector<std::size_t> order(points.size() / m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return less(&points[a * m], &points[b * m]) || (!less(&points[b * m], &points[a * m]) && a < b);
  });
  return order;
}

// Keeps the rows no other row weakly dominates (one copy of duplicates).
std::vector<double> non_dominated_rows(const std::vector<double>& points, std::size_t m) {
  const std::size_t n = points.size() / m;
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) {
      if (i == j) continue;
      bool all_le = true, equal = true;
      for (std::size_t k = 0; k < m; ++k) {
        all_le = all_le && points[j * m + k] <= points[i * m + k];
        equal = equal && points[j * m + k] == points[i * m + k];
      }
      dominated = all_le && (!equal || j < i);
    }
    if (!dominated) out.insert(out.end(), points.begin() + i * m, points.begin() + (i + 1) * m);
  }
  return out;
}

}  // namespace

std::vector<double> points_inside(std::span<const double> points, std::span<const double> reference) {
  const std::size_t m = reference.size();
  std::vector<double> out;
  for (std::size_t i = 0; i + m <= points.size(); i += m) {
    bool inside = true;
    for (std::size_t k = 0; k < m; ++k) inside = inside && std::isfinite(points[i + k]) && points[i + k] < reference[k];
    if (inside) out.insert(out.end(), points.begin() + i, points.begin() + i + m);
  }
  return out;
}

double hypervolume_2d(std::vector<double> points, std::span<const double> reference) {
  // Sweep in ascending f1: each point that lowers the running f2 minimum adds
  // the strip between the old and new minimum, as wide as reference - f1.
  const auto order = row_order(points, 2, [](const double* a, const double* b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  double area = 0.0, lowest = reference[1];
  for (std::size_t i : order) {
    const double x = points[2 * i], y = points[2 * i + 1];
    if (y < lowest) {
      area += (reference[0] - x) * (lowest - y);
      lowest = y;
    }
  }
  return area;
}

double hypervolume_3d(std::vector<double> points, std::span<const double> reference) {
  // Sweep in ascending f3, keeping the 2-D staircase of the points seen so far
  // (f1 ascending, f2 strictly descending) and its dominated area; volume grows
  // by area x the f3 gap to the next point.
  const auto order = row_order(points, 3, [](const double* a, const double* b) {
    return std::lexicographical_compare(a + 2, a + 3, b + 2, b + 3) ||
           (a[2] == b[2] && std::lexicographical_compare(a, a + 2, b, b + 2));
  });
  std::map<double, double> stair;  // f1 -> f2
  const double rx = reference[0], ry = reference[1];
  double area = 0.0, volume = 0.0, z_prev = 0.0;
  bool first = true;
  for (std::size_t i : order) {
    const double px = points[3 * i], py = points[3 * i + 1], pz = points[3 * i + 2];
    if (!first) volume += area * (pz - z_prev);
    first = false;
    z_prev = pz;
    auto it = stair.upper_bound(px);
    double height = ry;  // staircase level just left of px
    if (it != stair.begin()) {
      const auto left = std::prev(it);
      if (left->second <= py) continue;  // weakly dominated in (f1, f2)
      height = left->second;
    }
    // Walk right over the points p dominates, adding the strips p newly covers.
    double x = px;
    it = stair.lower_bound(px);
    while (it != stair.end() && it->second >= py) {
      area += (it->first - x) * (height - py);
      x = it->first;
      height = it->second;
      it = stair.erase(it);
    }
    area += ((it != stair.end() ? it->first : rx) - x) * (height - py);
    stair.emplace(px, py);
  }
  if (!first) volume += area * (reference[2] - z_prev);
  return volume;
}

double hypervolume_wfg(std::vector<double> points, std::span<const double> reference) {
  const std::size_t m = reference.size();
  if (points.empty()) return 0.0;
  if (m == 1) return reference[0] - *std::min_element(points.begin(), points.end());
  if (m == 2) return hypervolume_2d(std::move(points), reference);
  if (m == 3) return hypervolume_3d(std::move(points), reference);
  const std::size_t n = points.size() / m, last = m - 1;
  // Worst last objective first: then every later point's limit against p has
  // p's last objective, and the limit set's volume is a slab times an
  // (m-1)-D hypervolume.
  const auto order = row_order(points, m, [last](const double* a, const double* b) { return a[last] > b[last]; });
  const auto sub_reference = reference.first(last);
  double volume = 0.0;
  std::vector<double> limits;
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = &points[order[k] * m];
    double box = 1.0;
    for (std::size_t j = 0; j < last; ++j) box *= reference[j] - p[j];
    limits.clear();
    for (std::size_t l = k + 1; l < n; ++l) {
      const double* q = &points[order[l] * m];
      for (std::size_t j = 0; j < last; ++j) limits.push_back(std::max(p[j], q[j]));
    }
    const double covered = hypervolume_wfg(non_dominated_rows(limits, last), sub_reference);
    volume += (reference[last] - p[last]) * (box - covered);
  }
  return volume;
}

double hypervolume(std::span<const double> points, std::span<const double> reference) {
  const std::size_t m = reference.size();
  if (m == 0) throw std::invalid_argument("hypervolume: empty reference point");
  for (double r : reference)
    if (!std::isfinite(r)) throw std::invalid_argument("hypervolume: reference point must be finite");
  if (points.size() % m != 0)
    throw std::invalid_argument("hypervolume: " + std::to_string(points.size()) +
                                " values are not rows of " + std::to_string(m) + " objectives");
  return hypervolume_wfg(points_inside(points, reference), reference);
}

}  // namespace sptune::ga
