// `sptune reproduce` killed in the middle of a study leaves the study's
// previous record whole: the study runs in a staging folder and its files
// move into place only when it has finished; the next run clears what the
// killed one staged.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

TEST(ReproduceInterrupted, AKilledRunKeepsThePreviousRecordAndItsFiles) {
#ifdef SPTUNE_SANITIZED
  // File moves only; the sanitizer suite runs reproduce's code in its quick-run test.
  GTEST_SKIP() << "Release only: the sanitizer suite is at its ten minutes";
#endif
  const auto dir = make_temp_dir("reproduce-killed");
  const auto study = dir / "ch6-moga", staging = dir / ".ch6-moga.staging";
  // The record a rerun must not destroy: the quick study.
  const auto quick = run_sptune("-q reproduce ch6-moga --quick --no-plots --out " + dir.string());
  ASSERT_EQ(quick.exit_status, 0) << quick.err;
  const std::string record = read_file(study / "study.json");
  ASSERT_FALSE(record.empty());
  std::vector<std::string> files;
  const json doc = json::parse(record);
  for (const auto& f : doc["files"]) files.push_back(f.get<std::string>());
  ASSERT_FALSE(files.empty());
  EXPECT_FALSE(std::filesystem::exists(staging)) << "a finished run leaves no staging folder";

  // The full study (over a minute), killed once it has started.
  const pid_t pid = start_sptune({"-q", "reproduce", "ch6-moga", "--no-plots", "--out", dir.string()},
                                 dir / "killed.log");
  ASSERT_GT(pid, 0);
  const auto deadline = Clock::now() + std::chrono::minutes(5);
  while (!std::filesystem::exists(staging) && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(std::filesystem::exists(staging)) << "the run did not start in time";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the study finished before it was killed";

  EXPECT_EQ(read_file(study / "study.json"), record) << "the previous record was changed";
  for (const auto& f : files) EXPECT_TRUE(std::filesystem::exists(study / f)) << f << " of the record is gone";
  EXPECT_TRUE(std::filesystem::exists(staging)) << "what the killed run staged stays out of the study's folder";

  // The next run replaces the record and clears the staging folder.
  const auto again = run_sptune("-q reproduce ch6-moga --quick --no-plots --out " + dir.string());
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_EQ(read_file(study / "study.json"), record) << "the same quick study, the same record";
  EXPECT_FALSE(std::filesystem::exists(staging));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
