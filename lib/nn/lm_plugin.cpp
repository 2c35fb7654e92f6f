#include "lib/nn/lm_plugin.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace sptune {
namespace {

constexpr const char* kFile = "sptune_ceres_lm.so";

struct Loaded {
  sptune_lm_minimise_fn minimise = nullptr;
  std::string error;
};

Loaded load() {
  Loaded out;
  std::string tried;
  for (const std::string& path : lm_plugin_candidates()) {
    if (!std::filesystem::exists(path)) {
      tried += "\n  " + path + ": no such file";
      continue;
    }
    // Local: the plugin's Ceres, glog and BLAS do not resolve anyone else's symbols.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + path + ": " + dlerror();
      continue;
    }
    if (void* f = dlsym(handle, SPTUNE_LM_MINIMISE_SYMBOL)) {
      out.minimise = reinterpret_cast<sptune_lm_minimise_fn>(f);
      return out;  // kept loaded for the life of the process
    }
    tried += "\n  " + path + ": no " + SPTUNE_LM_MINIMISE_SYMBOL + " (a plugin of another version)";
    dlclose(handle);
  }
  out.error = "the Levenberg-Marquardt trainer (Ceres Solver) is a plugin, " + std::string(kFile) +
              ", and none could be loaded; looked at:" + tried +
              "\nBuild it with Ceres (Debian libceres-dev), or name it with SPTUNE_LM_PLUGIN, or train with "
              "--trainer lbfgs";
  return out;
}

}  // namespace

std::vector<std::string> lm_plugin_candidates() {
  if (const char* named = std::getenv("SPTUNE_LM_PLUGIN"); named != nullptr && *named != '\0') return {named};
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((exe.parent_path().parent_path() / "lib" / "sptune" / kFile).string());
#ifdef SPTUNE_LM_PLUGIN_INSTALLED
  out.emplace_back(SPTUNE_LM_PLUGIN_INSTALLED);
#endif
#ifdef SPTUNE_LM_PLUGIN_BUILT
  out.emplace_back(SPTUNE_LM_PLUGIN_BUILT);
#endif
  return out;
}

sptune_lm_minimise_fn lm_plugin() {
  static const Loaded loaded = load();  // once, thread-safe
  if (loaded.minimise == nullptr) throw std::runtime_error(loaded.error);
  return loaded.minimise;
}

}  // namespace sptune
