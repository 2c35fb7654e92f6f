#include "optim/studies/percent_error_table.hpp"

namespace sptune {
namespace {

struct Column {
  const char* key;
  const char* shown;
  int dof;
};
constexpr Column kColumns[] = {
    {"x", "Ex", 0}, {"y", "Ey", 1}, {"z", "Ez", 2}, {"alpha", "roll (α)", 3}, {"gamma", "yaw (γ), absolute", 5}};

double value(const PercentErrorRow& r, int column) {
  const double v[] = {r.x, r.y, r.z, r.roll, r.yaw};
  return v[column];
}

std::string figure_id(const PercentErrorRow& r, const Column& c) { return r.label + "." + r.case_name + "." + c.key; }

}  // namespace

std::vector<ThesisFigure> percent_error_figures(const std::vector<PercentErrorRow>& rows) {
  std::vector<ThesisFigure> out;
  for (const auto& r : rows)
    for (int i = 0; i < 5; ++i) {
      if (value(r, i) < 0) continue;
      out.push_back({figure_id(r, kColumns[i]), r.who + ", " + r.case_name + ", " + kColumns[i].shown, r.table,
                     value(r, i), i == 4 ? "rad" : "%", i < 2 ? r.why_xy : r.why_rest});
    }
  return out;
}

void measure_percent_errors(const std::vector<PercentErrorRow>& rows, const ControllerComparison& c,
                            StudyResult& result) {
  for (const auto& r : rows) {
    const auto& m = c.run(r.label, r.case_name).summary.metrics;
    for (int i = 0; i < 5; ++i)
      if (value(r, i) >= 0) result.measured[figure_id(r, kColumns[i])] = m.thesis_error[kColumns[i].dof];
  }
}

}  // namespace sptune
