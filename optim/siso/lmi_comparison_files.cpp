#include "optim/siso/lmi_comparison_files.hpp"

#include <algorithm>
#include <sstream>

#include "lib/config/csv_field.hpp"
#include "lib/sim/trace_recorder.hpp"

namespace sptune {

std::string lmi_trace_file(const ComparedDesign& d) { return "trace_" + d.name + ".csv"; }

std::string lmi_trace_csv(const ComparedDesign& d) {
  const std::size_t n = d.trace.t.size();
  const auto step = static_cast<std::size_t>(odd_decimation(static_cast<long>(n), 2000));  // plots stay light
  std::ostringstream o;
  o.precision(8);
  o << csv_line({"t", "x1", "x2", "x3", "s", "u"});  // numbers only below: never quoted
  for (std::size_t k = 0; k < n; k += step)
    o << d.trace.t[k] << ',' << d.trace.x[k](0) << ',' << d.trace.x[k](1) << ',' << d.trace.x[k](2) << ','
      << d.trace.s[k] << ',' << d.trace.u[k] << '\n';
  return o.str();
}

std::string lmi_front_csv(const LmiComparison& c) {
  std::ostringstream o;
  o.precision(10);
  std::vector<std::string> header{"g1", "g2", "K1"};
  if (c.options.optimise_K) header.insert(header.end(), {"k1", "k2", "k3"});
  header.insert(header.end(), {"ise", "tv_u", "u_m"});
  o << csv_line(header);  // numbers only below: never quoted
  for (const auto& p : c.sptune_front) {
    for (std::size_t i = 0; i < p.x.size(); ++i) o << (i ? "," : "") << p.x[i];
    for (double f : p.objectives) o << ',' << f;
    o << '\n';
  }
  return o.str();
}

std::vector<std::pair<std::string, std::string>> lmi_plot_scripts(const LmiComparison& c,
                                                                  const std::filesystem::path& dir) {
  const std::string head = "set terminal svg size 900,520 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
                           "set datafile separator ','\nset key outside right\nset grid\nset xlabel 't (s)'\n";
  struct Signal {
    const char* name;
    int column;
    const char* title;
  };
  const Signal signals[] = {{"x1", 2, "state x1 (thesis Fig. 6.3)"},
                            {"x2", 3, "state x2 (thesis Fig. 6.4)"},
                            {"x3", 4, "state x3 (thesis Fig. 6.5)"},
                            {"s", 5, "sliding variable s (thesis Fig. 6.6)"},
                            {"u", 6, "control u (thesis Fig. 6.7)"}};
  std::vector<std::pair<std::string, std::string>> out;
  for (const Signal& s : signals) {
    std::string plot = head + "set title '" + s.title + "'\nplot ";
    bool first = true;
    // Drawn in reverse, so the smooth LQR and LMI lines end on top of the chattering bands.
    for (auto it = c.designs.rbegin(); it != c.designs.rend(); ++it) {
      const ComparedDesign& d = *it;
      if (s.column == 5 && !d.has_surface) continue;
      plot += std::string(first ? "" : ", ") + "'" + (dir / lmi_trace_file(d)).string() +
              "' using 1:" + std::to_string(s.column) + " with lines lw 1.1 title '" + d.name + "'";
      first = false;
    }
    out.emplace_back(std::string(s.name) + ".svg", plot + "\n");
  }
  return out;
}

}  // namespace sptune
