#pragma once
// gnuplot scripts for the studies' figures: lines from CSV columns, drawn
// over each other like the thesis' comparison figures. Rendering is the
// caller's (StudyContext::plot); these only write the script text.
#include <filesystem>
#include <string>
#include <vector>

namespace sptune {

struct PlotSeries {
  std::filesystem::path csv;
  std::string x = "1";  // gnuplot using-expressions, e.g. "1", "($14*1e3)"
  std::string y;
  std::string title;
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  bool log_y = false;
  bool points = false;  // points instead of lines
};

std::string plot_script(const PlotSpec& spec);

// The six leg forces of a TraceRecorder CSV, in kN.
std::vector<PlotSeries> leg_force_series(const std::filesystem::path& trace_csv);

// The column of a TraceRecorder CSV: "e_x" -> 14 (t, 6 ref, 6 pose, 6 e, 6 f, 6 s).
int trace_column(const std::string& name);

}  // namespace sptune
