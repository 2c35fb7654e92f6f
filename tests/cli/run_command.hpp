#pragma once
// Runs the sptune binary as a user would and captures what it printed.
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sptune::test {

struct CommandResult {
  int exit_status = -1;
  std::string out;
  std::string err;
};

// `args` is appended to the binary's path as shell words; `input` goes to stdin.
CommandResult run_sptune(const std::string& args, const std::string& input = "");
// The same started by `launcher` (shell words before the binary, e.g. "mpirun -n 3").
CommandResult run_sptune_under(const std::string& launcher, const std::string& args, const std::string& input = "");
// The launcher for `ranks` MPI ranks on this machine (as root, oversubscribed),
// `env` (VAR=value words) before it. In the sanitizer tree the ranks' leak
// check also reads tests/sanitizers/lsan-openmpi.supp, for Open MPI's own.
std::string mpirun(int ranks, const std::string& env = "");

// `sptune args...` started in the background, stdout and stderr to `log`;
// the caller waits for (or kills) the returned process.
pid_t start_sptune(const std::vector<std::string>& args, const std::filesystem::path& log);

// A fresh folder under the system temp dir, removed by the caller's fixture.
std::filesystem::path make_temp_dir(const std::string& tag);
void write_file(const std::filesystem::path& path, const std::string& text);
// The whole file, bytes as they are ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

}  // namespace sptune::test
