#include "optim/studies/study_plot.hpp"

#include <array>
#include <stdexcept>

namespace sptune {

namespace {

// A gnuplot single-quoted string: a quote inside is written twice.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string plot_script(const PlotSpec& spec) {
  std::string s =
      "set terminal svg size 900,520 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
      "set datafile separator ','\nset key outside right\nset grid\n";
  s += "set title " + quoted(spec.title) + "\nset xlabel " + quoted(spec.xlabel) + "\nset ylabel " +
       quoted(spec.ylabel) + "\n";
  if (spec.log_y) s += "set logscale y\n";
  s += "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& p = spec.series[i];
    s += (i ? ", " : "") + quoted(p.csv.string()) + " every ::1 using " + p.x + ":" + p.y +
         (spec.points ? " with points pt 7" : " with lines lw 1.2") + " title " + quoted(p.title);
  }
  return s + "\n";
}

std::vector<PlotSeries> leg_force_series(const std::filesystem::path& trace_csv) {
  std::vector<PlotSeries> out;
  for (int leg = 1; leg <= 6; ++leg)
    out.push_back({trace_csv, "1", "($" + std::to_string(trace_column("f" + std::to_string(leg))) + "*1e-3)",
                   "f" + std::to_string(leg)});
  return out;
}

int trace_column(const std::string& name) {
  static const std::array<std::string, 6> dofs = {"x", "y", "z", "alpha", "beta", "gamma"};
  const auto block = [&](const std::string& prefix, const std::string& suffix, int first) {
    for (int i = 0; i < 6; ++i)
      if (name == prefix + dofs[static_cast<std::size_t>(i)] + suffix) return first + i;
    return -1;
  };
  if (name == "t") return 1;
  for (int c : {block("", "_ref", 2), block("", "", 8), block("e_", "", 14), block("s_", "", 26)})
    if (c > 0) return c;
  for (int i = 0; i < 6; ++i)
    if (name == "f" + std::to_string(i + 1)) return 20 + i;
  throw std::invalid_argument("no trace column named " + name);
}

}  // namespace sptune
