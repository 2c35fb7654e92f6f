// A real full disk: a small tmpfs mounted for the test (root only; skipped,
// saying why, where it cannot be mounted). A design whose next checkpoint
// does not fit keeps the previous one and exits 2 naming the file; a verify
// whose outputs do not fit exits 2 naming the file and leaves no partial or
// temporary file; both go on once there is room.
#include <gtest/gtest.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"
#include "tests/cli/small_design.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef SPTUNE_SANITIZED
    // The error paths are the EFBIG test's (CrashSafety), which runs there.
    GTEST_SKIP() << "Release only: the sanitizer suite is at its ten minutes";
#endif
    dir_ = make_temp_dir("full-disk");
    disk_ = dir_ / "disk";
    std::filesystem::create_directories(disk_);
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root; the EFBIG test (CrashSafety) still runs";
    const std::string mount = "mount -t tmpfs -o size=16m sptune-test " + disk_.string() + " 2> " +
                              (dir_ / "mount.log").string();
    if (std::system(mount.c_str()) != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (" << read_file(dir_ / "mount.log")
                   << "); the EFBIG test (CrashSafety) still runs";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) (void)std::system(("umount " + disk_.string()).c_str());
    std::filesystem::remove_all(dir_);
  }
  // Fills the disk until a write of one more page fails (tmpfs allocates pages).
  void fill() {
    std::ofstream filler(disk_ / "filler", std::ios::binary);
    const std::string block(4096, '\0');
    while (filler.write(block.data(), static_cast<std::streamsize>(block.size())) && filler.flush()) {
    }
    struct statvfs s {};
    ASSERT_EQ(::statvfs(disk_.c_str(), &s), 0);
    ASSERT_LT(static_cast<std::uintmax_t>(s.f_bavail) * s.f_frsize, 4096u) << "the disk is not full";
  }
  // Fills the disk until about `room` bytes are left.
  void fill_leaving(std::uintmax_t room) {
    struct statvfs s {};
    ASSERT_EQ(::statvfs(disk_.c_str(), &s), 0);
    const std::uintmax_t free_bytes = static_cast<std::uintmax_t>(s.f_bavail) * s.f_frsize;
    ASSERT_GT(free_bytes, room);
    std::ofstream filler(disk_ / "filler", std::ios::binary);
    const std::string block(4096, '\0');
    for (std::uintmax_t left = free_bytes - room; left >= block.size(); left -= block.size()) filler << block;
  }
  void make_room() { std::filesystem::remove(disk_ / "filler"); }
  static void expect_no_temporaries(const std::filesystem::path& folder) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(folder))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
  std::filesystem::path dir_, disk_;
  bool mounted_ = false;
};

TEST_F(FullDisk, ADesignKeepsThePreviousCheckpointAndGoesOnOnceThereIsRoom) {
  json s = small_design(0.1, 2);
  s["design"].erase("refine");
  write_file(dir_ / "design.json", s.dump(2));
  const auto run = disk_ / "run";
  const std::string args = "design " + (dir_ / "design.json").string() + " -q --no-refine --threads 2 --out " + run.string();
  ASSERT_EQ(run_sptune(args).exit_status, 0);
  const auto checkpoint = run / "checkpoint.json";
  const std::string before = read_file(checkpoint);
  ASSERT_FALSE(before.empty());

  s["design"]["ga"]["generations"] = 6;
  write_file(dir_ / "design.json", s.dump(2));
  fill();
  const auto full = run_sptune(args + " --resume " + checkpoint.string());
  EXPECT_EQ(full.exit_status, 2) << full.err;
  EXPECT_NE(full.err.find(checkpoint.string()), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("disk full"), std::string::npos) << full.err;
  EXPECT_EQ(read_file(checkpoint), before);
  expect_no_temporaries(run);

  make_room();
  const auto resumed = run_sptune(args + " --resume " + checkpoint.string());
  EXPECT_EQ(resumed.exit_status, 0) << resumed.err;
}

TEST_F(FullDisk, AVerifyStopsNamingTheFileAndLeavesNoPartialOutput) {
  const std::string scenario = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/verify_task_ismc.json";
  const auto out = disk_ / "verify";
  const std::string args = "verify " + scenario + " -q --samples 4 --no-sensitivity --threads 2 --out " + out.string();
  fill();
  const auto full = run_sptune(args);
  EXPECT_EQ(full.exit_status, 2) << full.err;
  EXPECT_NE(full.err.find(out.string()), std::string::npos) << full.err;
  if (std::filesystem::exists(out)) {
    expect_no_temporaries(out);
    for (const auto& e : std::filesystem::directory_iterator(out)) {
      const std::string text = read_file(e.path());
      if (e.path().extension() == ".json")
        EXPECT_FALSE(json::parse(text, nullptr, false).is_discarded()) << e.path() << " is partial";
      if (e.path().extension() == ".svg")  // gnuplot exits 0 on a full disk: sptune checks the file
        EXPECT_NE(text.find("</svg>"), std::string::npos) << e.path() << " is partial";
    }
  }
  make_room();
  const auto again = run_sptune(args);
  EXPECT_EQ(again.exit_status, 0) << again.err;
  EXPECT_TRUE(std::filesystem::exists(out / "verify.json"));
}

TEST_F(FullDisk, APlotThatDoesNotFitIsNotLeftHalfWritten) {
  // Room for the worst sample's trace and record but not for its plots (gnuplot
  // exits 0 when its output cannot be written).
  const std::string scenario = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/verify_task_ismc.json";
  const std::string args = " -q --samples 4 --no-sensitivity --threads 2 --out ";
  const auto reference = dir_ / "reference";
  ASSERT_EQ(run_sptune("verify " + scenario + args + reference.string()).exit_status, 0);
  std::uintmax_t data = 0;
  for (const auto& e : std::filesystem::directory_iterator(reference))
    if (e.path().extension() != ".svg") data += std::filesystem::file_size(e.path()) + 4096;
  fill_leaving(data + 16 * 4096);
  const auto out = disk_ / "verify";
  const auto r = run_sptune("verify " + scenario + args + out.string());
  EXPECT_TRUE(r.exit_status == 0 || r.exit_status == 2) << r.err;
  expect_no_temporaries(out);
  for (const auto& e : std::filesystem::directory_iterator(out))
    if (e.path().extension() == ".svg")
      EXPECT_NE(read_file(e.path()).find("</svg>"), std::string::npos) << e.path() << " is partial:\n" << r.err;
}

}  // namespace
}  // namespace sptune::test
