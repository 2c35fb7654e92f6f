#pragma once
// Progress of a long run on stderr: on a terminal one line rewritten in
// place; otherwise (a log file, CI) plain lines, at most one per
// `plain_interval` seconds, plus the last, so a log neither floods nor
// stays silent for an hour.
#include <chrono>
#include <string>

namespace sptune::cli {

class ProgressLine {
 public:
  // `enabled` false: prints nothing (-q).
  ProgressLine(bool enabled, double plain_interval = 10.0);
  // `done` of `total` steps; `text` is what the line says besides the time left.
  void update(long done, long total, const std::string& text);
  // Ends the rewritten line (a terminal) so the next output starts on its own.
  void finish();

 private:
  bool enabled_, terminal_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false, open_line_ = false;
};

// "12 s", "3 min 05 s", "1 h 02 min".
std::string duration_text(double seconds);

}  // namespace sptune::cli
