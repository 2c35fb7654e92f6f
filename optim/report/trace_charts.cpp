#include "optim/report/trace_charts.hpp"

#include "optim/report/html_text.hpp"
#include "optim/report/svg_chart.hpp"

namespace sptune::report {

namespace {

std::vector<double> scaled(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

}  // namespace

std::string trace_figures(const CsvTable& trace, const std::string& case_name, const std::string& id_prefix) {
  const std::vector<double> t = trace.numbers("t");
  struct Panel {
    const char* title;
    const char* unit;
    double scale;
    std::vector<std::string> columns;
  };
  const Panel panels[] = {{"position error e = reference - actual", "mm", 1e3, {"e_x", "e_y", "e_z"}},
                          {"orientation error", "mrad", 1e3, {"e_alpha", "e_beta", "e_gamma"}},
                          {"leg forces", "kN", 1e-3, {"f1", "f2", "f3", "f4", "f5", "f6"}}};
  std::string s;
  int k = 0;
  for (const Panel& p : panels) {
    SvgChart chart(760, 300, std::string(p.title) + " (" + case_name + ")");
    chart.x_axis("t (s)");
    chart.y_axis(p.unit);
    int colour = 0;
    for (const std::string& c : p.columns) chart.line(t, scaled(trace.numbers(c), p.scale), c, colour++);
    s += "<figure>" + chart.render(id_prefix + "-" + std::to_string(k++)) + "</figure>\n";
  }
  return s + "<p>" + std::to_string(trace.rows()) + " trace rows; each line drawn from the lowest and highest sample of "
             "every pixel column, so chattering keeps its envelope.</p>\n";
}

}  // namespace sptune::report
