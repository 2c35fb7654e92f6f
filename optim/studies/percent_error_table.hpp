#pragma once
// The thesis' tables of percent tracking errors (Tables 5.2, 5.3, 6.1, 6.2):
// one row per controller and case with Ex, Ey, Ez, roll, pitch and yaw (yaw
// absolute, rad), compared with sptune's thesis_error metric. The fast
// trajectory those tables use has β ≡ 0, so pitch has no range of its own:
// its error is taken in percent of the roll range (docs/decisions.md).
#include <string>
#include <vector>

#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/study.hpp"

namespace sptune {

struct PercentErrorRow {
  std::string label;      // controller label of the comparison
  std::string case_name;
  std::string who;        // "PID", "joint ISMC", ...
  std::string table;      // "Table 6.1"
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;  // < 0: not given, not compared
  std::string why_xy;     // explanation of a difference in Ex, Ey
  std::string why_rest;   // ... in Ez, roll, pitch, yaw
};

std::vector<ThesisFigure> percent_error_figures(const std::vector<PercentErrorRow>& rows);
void measure_percent_errors(const std::vector<PercentErrorRow>& rows, const ControllerComparison& c,
                            StudyResult& result);

}  // namespace sptune
