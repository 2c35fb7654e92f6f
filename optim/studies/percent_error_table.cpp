#include "optim/studies/percent_error_table.hpp"

#include <cmath>

namespace sptune {
namespace {

struct Column {
  const char* key;
  const char* shown;
  int dof;
};
constexpr Column kColumns[] = {{"x", "Ex", 0},
                               {"y", "Ey", 1},
                               {"z", "Ez", 2},
                               {"alpha", "roll (α)", 3},
                               {"beta", "pitch (β), % of the roll range", 4},
                               {"gamma", "yaw (γ), absolute", 5}};
constexpr int kColumnCount = 6;
constexpr int kYaw = 5;
constexpr int kPitch = 4;

double value(const PercentErrorRow& r, int column) {
  const double v[] = {r.x, r.y, r.z, r.roll, r.pitch, r.yaw};
  return v[column];
}

// β ≡ 0 leaves pitch without a range of its own, and thesis_error gives its
// error in rad; the tables' pitch percentages match their roll ones in most
// rows, so the roll range is the scale.
double measured(const SimMetrics& m, int column) {
  if (column != kPitch) return m.thesis_error[kColumns[column].dof];
  const double range = m.reference_range[3];
  return range > 0 ? 100.0 * m.max_abs_error[4] / range : NAN;
}

std::string figure_id(const PercentErrorRow& r, const Column& c) { return r.label + "." + r.case_name + "." + c.key; }

}  // namespace

std::vector<ThesisFigure> percent_error_figures(const std::vector<PercentErrorRow>& rows) {
  std::vector<ThesisFigure> out;
  for (const auto& r : rows)
    for (int i = 0; i < kColumnCount; ++i) {
      if (value(r, i) < 0) continue;
      out.push_back({figure_id(r, kColumns[i]), r.who + ", " + r.case_name + ", " + kColumns[i].shown, r.table,
                     value(r, i), i == kYaw ? "rad" : "%", i < 2 ? r.why_xy : r.why_rest});
    }
  return out;
}

void measure_percent_errors(const std::vector<PercentErrorRow>& rows, const ControllerComparison& c,
                            StudyResult& result) {
  for (const auto& r : rows) {
    const auto& m = c.run(r.label, r.case_name).summary.metrics;
    for (int i = 0; i < kColumnCount; ++i)
      if (value(r, i) >= 0) result.measured[figure_id(r, kColumns[i])] = measured(m, i);
  }
}

}  // namespace sptune
