#include "optim/objective_catalogue.hpp"

#include <algorithm>
#include <limits>

#include "lib/config/number_text.hpp"
#include "lib/sim/dof_name.hpp"

namespace sptune {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int dof_index(const std::string& name) { return find_dof(name).value_or(kX); }  // names checked on load

double max_over(const ObjectiveSpec& o, const PerDof<double>& v) {
  double m = 0.0;
  for (const auto& d : o.dofs) m = std::max(m, v[dof_index(d)]);
  return m;
}

double max_over(const ObjectiveSpec& o, const std::array<double, 6>& v) {
  double m = 0.0;
  for (const auto& d : o.dofs) m = std::max(m, v[static_cast<std::size_t>(dof_index(d))]);
  return m;
}

}  // namespace

const std::vector<std::string>& objective_metric_names() {
  static const std::vector<std::string> names = {
      "max_error", "rms_error",  "percent_error", "iae",       "ise",          "max_error_fine",     "chattering",
      "peak_force", "rms_force", "sum_abs_s",     "sum_abs_sdot", "step_overshoot", "step_settling_time"};
  return names;
}

double objective_value(const ObjectiveSpec& o, const SimMetrics& m) {
  const std::string& k = o.metric;
  if (k == "max_error") return max_over(o, m.max_abs_error);
  if (k == "rms_error") return max_over(o, m.rms_error);
  if (k == "percent_error") return max_over(o, m.thesis_error);
  if (k == "iae") return max_over(o, m.iae);
  if (k == "ise") return max_over(o, m.ise);
  if (k == "max_error_fine") return max_over(o, m.max_abs_error_fine);
  if (k == "chattering") return m.effort.chattering;
  if (k == "peak_force") return m.effort.peak_force;
  if (k == "rms_force") return m.effort.rms_force;
  if (k == "sum_abs_s") return m.sliding ? max_over(o, m.sliding->abs_integral) : kInf;
  if (k == "sum_abs_sdot") return m.sliding ? max_over(o, m.sliding->abs_rate_integral) : kInf;
  if (k == "step_overshoot") return m.step ? m.step->overshoot_percent : kInf;
  if (k == "step_settling_time") return m.step && m.step->settling_time ? *m.step->settling_time : kInf;
  return kInf;
}

std::string metric_unit(const ObjectiveSpec& o) {
  const std::string& k = o.metric;
  if (k == "chattering") return "N/s";
  if (k == "peak_force" || k == "rms_force") return "N";
  if (k == "percent_error" || k == "step_overshoot") return "%";
  if (k == "step_settling_time") return "s";
  if (k == "sum_abs_s" || k == "sum_abs_sdot") return "-";
  bool position = false, orientation = false;
  for (const auto& d : o.dofs) (dof_index(d) < 3 ? position : orientation) = true;
  const std::string length = position && orientation ? "m|rad" : orientation ? "rad" : "m";
  if (k == "iae") return length + "*s";
  if (k == "ise") return "(" + length + ")^2*s";
  return length;  // max_error, rms_error, max_error_fine
}

std::string objective_label(const ObjectiveSpec& o) {
  std::string dofs;
  for (const auto& d : o.dofs) dofs += (dofs.empty() ? "" : ",") + d;
  const bool per_dof = o.metric != "chattering" && o.metric != "peak_force" && o.metric != "rms_force" &&
                       o.metric.rfind("step_", 0) != 0;
  std::string aggregate = o.aggregate;
  if (o.aggregate == "quantile" && o.p) aggregate += "(" + sig(*o.p, 6) + ")";
  if (o.aggregate == "cvar" && o.alpha) aggregate += "(" + sig(*o.alpha, 6) + ")";
  return aggregate + " " + o.metric + (per_dof ? "[" + dofs + "]" : "");
}
}  // namespace sptune
