#include "cli/gnuplot_svg.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace sptune::cli {

TraceOptions plot_trace_options(double horizon, double sample_period) {
  TraceOptions t;
  t.decimation = odd_decimation(std::lround(horizon / sample_period), 5000);
  return t;
}

bool gnuplot_available() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

namespace {

// gnuplot exits 0 even when the disk filled up under its output: a whole SVG
// ends with its closing tag.
bool svg_is_whole(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 64);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(end.data(), tail);
  return in && end.find("</svg>") != std::string::npos;
}

}  // namespace

bool render_svg(const std::string& script, const std::filesystem::path& svg, std::string& error) {
  std::filesystem::path tmp = svg;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::string text = script;
  for (auto pos = text.find("@OUT@"); pos != std::string::npos; pos = text.find("@OUT@"))
    text.replace(pos, 5, tmp.string());
  const std::filesystem::path gp = std::filesystem::path(tmp).replace_extension(".gp");
  {
    std::ofstream out(gp);
    out << text;
  }
  const std::string cmd = "gnuplot '" + gp.string() + "' 2> '" + gp.string() + ".err'";
  const int rc = std::system(cmd.c_str());
  std::filesystem::remove(gp);
  if (rc != 0 || !svg_is_whole(tmp)) {
    std::ifstream err(gp.string() + ".err");
    std::getline(err, error);
    std::filesystem::remove(gp.string() + ".err");
    if (error.empty()) error = std::filesystem::exists(tmp) ? "gnuplot wrote an incomplete SVG (disk full?)" : "gnuplot failed";
    std::filesystem::remove(tmp);
    return false;
  }
  std::filesystem::remove(gp.string() + ".err");
  std::error_code ec;
  std::filesystem::rename(tmp, svg, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    error = "cannot replace " + svg.string() + ": " + ec.message();
    return false;
  }
  return true;
}

int plot_trace(const std::filesystem::path& csv, const std::filesystem::path& dir, const std::string& tag, bool quiet) {
  if (!gnuplot_available()) {
    if (!quiet) std::cerr << "sptune: note: gnuplot not found, no SVG plots (apt-get install gnuplot-nox)\n";
    return 0;
  }
  // Columns: 1 t, 2-7 ref, 8-13 pose, 14-19 e, 20-25 f.
  const std::string head = "set terminal svg size 900,640 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
                           "set datafile separator ','\nset key autotitle columnhead outside right\nset grid\n";
  const std::string errors = head +
                             "set multiplot layout 2,1 title 'tracking error e = reference - actual (" + tag +
                             ")'\nset ylabel 'mm'\nplot for [i=14:16] '" + csv.string() +
                             "' using 1:(column(i)*1e3) with lines lw 1.2 title columnhead(i)\n"
                             "set ylabel 'mrad'\nset xlabel 't (s)'\nplot for [i=17:19] '" + csv.string() +
                             "' using 1:(column(i)*1e3) with lines lw 1.2 title columnhead(i)\nunset multiplot\n";
  const std::string forces = head + "set title 'leg forces (" + tag + ")'\nset xlabel 't (s)'\nset ylabel 'kN'\n" +
                             "plot for [i=20:25] '" + csv.string() +
                             "' using 1:(column(i)*1e-3) with lines lw 1.0 title columnhead(i)\n";
  int written = 0;
  std::string error;
  for (const auto& [name, script] : {std::pair{"tracking-" + tag + ".svg", errors}, std::pair{"forces-" + tag + ".svg", forces}}) {
    if (render_svg(script, dir / name, error)) {
      ++written;
    } else if (!quiet) {
      std::cerr << "sptune: warning: plot " << name << " failed: " << error << "\n";
    }
  }
  return written;
}

}  // namespace sptune::cli
