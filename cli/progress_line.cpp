#include "cli/progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace sptune::cli {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[48];
  if (s < 60) std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return buf;
}

ProgressLine::ProgressLine(bool enabled, double plain_interval)
    : enabled_(enabled), terminal_(::isatty(2) != 0), interval_(plain_interval), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::update(long done, long total, const std::string& text) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double t = std::chrono::duration<double>(now - start_).count();
  const bool last = done >= total;
  if (!terminal_ && printed_ && !last && std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  printed_ = true;
  const std::string left = done > 0 && !last ? ", " + duration_text(t / static_cast<double>(done) * static_cast<double>(total - done)) + " left"
                                             : "";
  const std::string line = text + "  (" + duration_text(t) + left + ")";
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    open_line_ = true;
  } else {
    std::fprintf(stderr, "sptune: %s\n", line.c_str());
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (open_line_) std::fprintf(stderr, "\n");
  open_line_ = false;
}

}  // namespace sptune::cli
