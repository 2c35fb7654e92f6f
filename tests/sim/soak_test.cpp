// A soak: 10^4 closed-loop simulations in one process, four controller types
// (the fuzzy SMC's fuzzylite system parsed for each), with the resident
// memory and the open file descriptors measured after the first 1000 and at
// the end: neither may grow. Release only: AddressSanitizer's quarantine
// holds freed memory on purpose (its leak checker covers that build).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "tests/control/sim_rig.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SPTUNE_SOAK_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SPTUNE_SOAK_SANITIZED 1
#endif
#endif

namespace sptune {
namespace {

using nlohmann::json;

long resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

long open_descriptors() {
  long n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

TEST(Soak, TenThousandSimulationsKeepMemoryAndDescriptorsBounded) {
#ifdef SPTUNE_SOAK_SANITIZED
  GTEST_SKIP() << "resident memory means nothing under a sanitizer's quarantine";
#endif
  const std::string presets = std::string(SPTUNE_SCENARIO_DIR) + "/thesis/controllers/";
  const std::vector<std::pair<std::string, json>> controllers = {
      {"task_ismc", test::thesis_task_ismc()},
      {"pid", {{"kp", 1e6}, {"kd", 1e4}, {"ki", 1e3}}},
      {"task_fsmc", {{"lambda", 6}, {"k", 6000}, {"s_scale", 0.5}, {"switching", {{"file", presets + "task_fsmc_switching.fis"}}}}},
      {"task_nfsmc",
       {{"lambda", 100}, {"k", 3000}, {"s_scale", 0.02}, {"network_scale", 300},
        {"switching", {{"file", presets + "task_fsmc_switching.fis"}}}}}};
  test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 0.05;
  constexpr int kRuns = 10000, kWarmUp = 1000;
  long rss_warm = 0, fds_warm = 0;
  int completed = 0;
  for (int i = 0; i < kRuns; ++i) {
    const auto& [type, params] = controllers[static_cast<std::size_t>(i) % controllers.size()];
    completed += rig.run(type, params, static_cast<std::uint64_t>(i)).ok();
    if (i + 1 == kWarmUp) {
      rss_warm = resident_kib();
      fds_warm = open_descriptors();
    }
  }
  const long rss_end = resident_kib(), fds_end = open_descriptors();
  std::cout << "soak: " << kRuns << " simulations (" << completed << " completed), resident " << rss_warm
            << " KiB after " << kWarmUp << ", " << rss_end << " KiB at the end; descriptors " << fds_warm << " -> "
            << fds_end << "\n";
  EXPECT_EQ(completed, kRuns);
  ASSERT_GT(rss_warm, 0);
  EXPECT_LE(rss_end - rss_warm, 4096) << "resident memory grew by " << rss_end - rss_warm << " KiB";
  EXPECT_EQ(fds_end, fds_warm);
}

}  // namespace
}  // namespace sptune
