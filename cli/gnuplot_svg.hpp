#pragma once
// SVG plots through gnuplot, when it is installed. Without it, plotting is
// skipped with one notice on stderr; nothing else depends on it.
#include <filesystem>
#include <string>

#include "lib/sim/trace_recorder.hpp"

namespace sptune::cli {

bool gnuplot_available();

// Runs `script` (which must `set output` to the path in "@OUT@") and moves the
// finished SVG to `svg`, so no half-written plot is left. Returns false with
// `error` set when gnuplot fails.
bool render_svg(const std::string& script, const std::filesystem::path& svg, std::string& error);

// Trace settings for plotting a run of `horizon` at `sample_period`: about
// 5000 rows, with an odd step so that a period-2 chatter of the sampled loop
// shows in the trace instead of being aliased away.
TraceOptions plot_trace_options(double horizon, double sample_period);

// Tracking errors (mm, mrad) and leg forces (kN) from a trace CSV written by
// TraceRecorder. Returns the number of plots written (0 without gnuplot).
int plot_trace(const std::filesystem::path& trace_csv, const std::filesystem::path& out_dir, const std::string& tag,
               bool quiet);

}  // namespace sptune::cli
