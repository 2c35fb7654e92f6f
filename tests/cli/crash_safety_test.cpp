// A real `sptune design` killed with SIGKILL in the middle of a generation,
// and one whose checkpoint write the disk refuses (a file-size limit): no
// output file is ever partial, the checkpoint on disk is always a whole
// generation, and --resume from it finishes with the uninterrupted run's front.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "tests/cli/run_command.hpp"
#include "tests/cli/small_design.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Population 8, 12 generations of two short cases: long enough to be killed
// in the middle of one. Under the sanitizers the cases are 0.3 s instead of
// 0.8 s: the same code and the same kill points, at a third of the cost
// (0.8 s took three minutes a test there).
#ifdef SPTUNE_SANITIZED
constexpr double kCaseHorizon = 0.3;
#else
constexpr double kCaseHorizon = 0.8;
#endif
json design_scenario(int generations) {
  json s = small_design(kCaseHorizon, generations);
  s["name"] = "crash";
  s["design"].erase("refine");
  return s;
}

// The generation a checkpoint file holds; -1 when there is no file. A file
// that exists but does not parse fails the test: it would be a partial write.
long checkpoint_generation(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return -1;
  const std::string text = read_file(file);
  const json doc = json::parse(text, nullptr, false);
  EXPECT_FALSE(doc.is_discarded()) << file << " is not whole (" << text.size() << " bytes)";
  if (doc.is_discarded() || doc.value("format", "") != "sptune-ga-checkpoint") return -2;
  return doc["state"]["generation"].get<long>();
}

class CrashSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("crash");
    write_file(dir_ / "design.json", design_scenario(12).dump(2));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string design_args(const std::string& out, const std::string& extra = "") const {
    return "design " + (dir_ / "design.json").string() + " -q --no-refine --threads 2 --out " + (dir_ / out).string() +
           " " + extra;
  }
  // `sptune design ... --out DIR` in the background; its output goes to DIR.log.
  pid_t start_design(const std::string& out) const {
    return start_sptune({"design", (dir_ / "design.json").string(), "-q", "--no-refine", "--threads", "2", "--out",
                         (dir_ / out).string()},
                        dir_ / (out + ".log"));
  }
  std::filesystem::path dir_;
};

TEST_F(CrashSafety, SigkillMidGenerationLeavesWholeFilesAndResumeFinishesTheFront) {
  const CommandResult reference = run_sptune(design_args("reference"));
  ASSERT_EQ(reference.exit_status, 0) << reference.err;

  const pid_t pid = start_design("killed");
  ASSERT_GT(pid, 0);
  const auto checkpoint = dir_ / "killed" / "checkpoint.json";
  // Watch the checkpoint (every read must find a whole file) until generation
  // 3 is on disk, then kill half a generation later: inside generation 4.
  long last = -1;
  Clock::time_point first_seen{}, last_seen{};
  const auto deadline = Clock::now() + std::chrono::minutes(5);
  while (last < 3 && Clock::now() < deadline) {
    const long g = checkpoint_generation(checkpoint);
    ASSERT_NE(g, -2);
    if (g > last) {
      if (last < 0) first_seen = Clock::now();
      last = g;
      last_seen = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_GE(last, 3) << "the run did not reach generation 3 in time";
  const auto per_generation = (last_seen - first_seen) / last;
  std::this_thread::sleep_for(per_generation / 2);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run ended before it was killed";

  // What the run left: the checkpoint of a whole generation, possibly a
  // temporary of the next (never under an output's name), and none of the
  // final outputs, which are written only when the run ends.
  const long on_disk = checkpoint_generation(checkpoint);
  EXPECT_GE(on_disk, 3);
  EXPECT_LT(on_disk, 12);
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "killed")) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "checkpoint.json" || name.find(".tmp") != std::string::npos) << "left behind: " << name;
  }

  const CommandResult resumed = run_sptune(design_args("resumed", "--resume " + checkpoint.string()));
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  for (const char* f : {"pareto.json", "pareto.csv"})
    EXPECT_EQ(read_file(dir_ / "reference" / f), read_file(dir_ / "resumed" / f)) << f;
  EXPECT_EQ(json::parse(read_file(dir_ / "resumed/run.json"))["resumed_from_generation"].get<long>(), on_disk);
}

TEST_F(CrashSafety, AFullDiskKeepsThePreviousCheckpointAndSaysSo) {
  // Three generations written normally, then the run continued in the same
  // folder with files limited to half the checkpoint's size: its first
  // checkpoint write fails.
  write_file(dir_ / "design.json", design_scenario(3).dump(2));
  ASSERT_EQ(run_sptune(design_args("run")).exit_status, 0);
  const auto checkpoint = dir_ / "run" / "checkpoint.json";
  const std::string before = read_file(checkpoint);
  ASSERT_EQ(checkpoint_generation(checkpoint), 3);
  write_file(dir_ / "design.json", design_scenario(12).dump(2));
  ASSERT_GE(before.size(), 2048u);  // so that half of it is a whole KiB: bash's ulimit -f counts KiB
  const auto limit_blocks = std::to_string(before.size() / 2 / 1024);
  // SIGXFSZ ignored, as a disk that is full gives an error rather than a signal.
  const std::string launcher = "bash -c 'trap \"\" XFSZ; ulimit -f " + limit_blocks + "; exec \"$0\" \"$@\"'";
  const CommandResult full = run_sptune_under(launcher, design_args("run", "--resume " + checkpoint.string()));
  EXPECT_EQ(full.exit_status, 2) << full.err;
  EXPECT_NE(full.err.find(checkpoint.string() + ": writing the checkpoint failed (disk full?); the previous checkpoint "
                                                "is intact"),
            std::string::npos)
      << full.err;
  EXPECT_EQ(read_file(checkpoint), before);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run" / "checkpoint.json.tmp"));

  // And the run goes on from it once there is room.
  const CommandResult resumed = run_sptune(design_args("resumed", "--resume " + checkpoint.string()));
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  const CommandResult reference = run_sptune(design_args("reference"));
  ASSERT_EQ(reference.exit_status, 0) << reference.err;
  EXPECT_EQ(read_file(dir_ / "reference/pareto.json"), read_file(dir_ / "resumed/pareto.json"));
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST_F(CrashSafety, CtrlCEndsWithTheLastGenerationMarkedAndNeitherRefinedNorCertified) {
  // The design with refinement on, stopped by SIGINT once generation 2 is on disk.
  json s = design_scenario(40);
  s["design"]["refine"] = {{"enabled", true}, {"max_evaluations", 5}};
  write_file(dir_ / "design.json", s.dump(2));
  const std::string log = (dir_ / "int.log").string();
  const pid_t pid =
      start_sptune({"design", (dir_ / "design.json").string(), "--threads", "2", "--out", (dir_ / "int").string()}, log);
  ASSERT_GT(pid, 0);
  const auto deadline = Clock::now() + std::chrono::minutes(5);
  while (checkpoint_generation(dir_ / "int" / "checkpoint.json") < 2 && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << read_file(log);
  const json run = json::parse(read_file(dir_ / "int/run.json"));
  EXPECT_TRUE(run["interrupted"].get<bool>());
  EXPECT_EQ(run["termination"], "stopped_by_user");
  EXPECT_LT(run["generations"].get<long>(), 40);
  EXPECT_NE(run["fixed_step_certificate"]["skipped"].get<std::string>().find("interrupted"), std::string::npos);
  const json gains = json::parse(read_file(dir_ / "int/gains.json"));
  EXPECT_TRUE(gains["interrupted"].get<bool>());
  EXPECT_FALSE(gains["refined"].get<bool>());
  EXPECT_FALSE(gains.contains("refinement")) << "a stopped run was refined";
  const std::string text = read_file(log);
  EXPECT_NE(text.find("not refined, certified or proved; resume with --resume"), std::string::npos) << text;
}

}  // namespace
}  // namespace sptune::test
