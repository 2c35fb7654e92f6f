#include "tests/cli/run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sptune::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::filesystem::path make_temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto dir = std::filesystem::temp_directory_path() /
             ("sptune-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

pid_t start_sptune(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) ::_exit(127);
    std::vector<char*> argv = {const_cast<char*>(SPTUNE_EXE)};
    for (const auto& w : args) argv.push_back(const_cast<char*>(w.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

CommandResult run_sptune(const std::string& args, const std::string& input) { return run_sptune_under("", args, input); }

CommandResult run_sptune_under(const std::string& launcher, const std::string& args, const std::string& input) {
  const auto dir = make_temp_dir("run");
  write_file(dir / "stdin", input);
  const std::string cmd = launcher + (launcher.empty() ? "" : " ") + std::string(SPTUNE_EXE) + " " + args + " < " + (dir / "stdin").string() + " > " +
                          (dir / "stdout").string() + " 2> " + (dir / "stderr").string();
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.exit_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  std::filesystem::remove_all(dir);
  return r;
}

std::string mpirun(int ranks, const std::string& env) {
  std::string words = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 ";
#ifdef SPTUNE_SANITIZED
  // Open MPI is built without frame pointers: only the slow unwinder reaches
  // its frames, and only components kept mapped keep their names.
  words += "OMPI_MCA_mca_base_component_disable_dlclose=1 LSAN_OPTIONS=suppressions=" + std::string(SPTUNE_SOURCE_DIR) +
           "/tests/sanitizers/lsan-openmpi.supp:fast_unwind_on_malloc=0 ";
#endif
  return words + env + (env.empty() ? "" : " ") + "mpirun --oversubscribe -n " + std::to_string(ranks);
}

}  // namespace sptune::test
