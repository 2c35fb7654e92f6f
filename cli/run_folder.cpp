#include "cli/run_folder.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <iostream>

#include "lib/config/atomic_file.hpp"
#include "optim/report/run_report.hpp"
#include "lib/config/input_error.hpp"

namespace sptune::cli {

std::filesystem::path prepare_run_folder(const std::string& out, const std::string& command, const std::string& name) {
  std::filesystem::path dir = out;
  if (dir.empty()) {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    dir = std::filesystem::path("runs") / (std::string(stamp) + "-" + command + "-" + name);
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir.string(), "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(dir.string(), "the output folder is not writable");
  return dir;
}

void write_run_report(const std::filesystem::path& dir, bool quiet) {
  std::string html;
  try {
    html = report::report_html({dir}, dir);
  } catch (const std::exception& e) {  // the run's files are fine; only the page is missing
    if (!quiet) std::cerr << "sptune: warning: report.html not written: " << e.what() << "\n";
    return;
  }
  write_file_atomically(dir / "report.html", html);  // a full disk fails like any other output
}

}  // namespace sptune::cli
