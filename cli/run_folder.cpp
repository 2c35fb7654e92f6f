#include "cli/run_folder.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>

#include "lib/config/atomic_file.hpp"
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

}  // namespace sptune::cli
