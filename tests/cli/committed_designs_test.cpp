// Every committed design (results/*-design/gains.json) against the code that
// reads it today: re-simulated on the scenario it names, each case gives the
// objectives the file records, and the sampled default design's out-of-sample
// proof is reproduced by `sptune verify` on the same fresh draws. A change
// that moves these numbers must regenerate the committed results.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "optim/design_samples.hpp"
#include "tests/cli/case_metrics.hpp"
#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

const std::filesystem::path kRoot = SPTUNE_SOURCE_DIR;

json read_json(const std::filesystem::path& p) { return json::parse(read_file(p)); }

// The scenario a committed run names (repository-relative; "<embedded X>" is X).
std::string scenario_of(const json& run) {
  std::string s = run["scenario_source"].get<std::string>();
  if (s.rfind("<embedded ", 0) == 0) s = s.substr(10, s.size() - 11);
  return (kRoot / s).string();
}

class CommittedDesigns : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef SPTUNE_SANITIZED
    // Release only: minutes of simulation under the sanitizers, for code the
    // every-controller design test and the verify tests run there already.
    GTEST_SKIP() << "the committed results are checked in the Release suite";
#endif
    dir_ = make_temp_dir("committed-designs");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CommittedDesigns, ReSimulatedOnTheirScenarioEachCaseGivesTheRecordedObjectives) {
  for (const char* design : {"two-case-design", "fuzzy-pid-design", "fsmc-pi-design", "nfsmc-design", "hybrid-design"}) {
    const auto folder = kRoot / "results" / design;
    const json gains = read_json(folder / "gains.json"), run = read_json(folder / "run.json");
    const auto out = dir_ / design;
    const auto r = run_sptune("simulate -q " + scenario_of(run) + " -c " + (folder / "gains.json").string() +
                              " --seed " + std::to_string(gains["seed"].get<std::uint64_t>()) + " --out " + out.string());
    ASSERT_EQ(r.exit_status, 0) << design << ": " << r.err;
    EXPECT_EQ(r.err.find("designed on"), std::string::npos) << design << " no longer matches its scenario: " << r.err;
    const json metrics = read_json(out / "metrics.json");
    ASSERT_EQ(metrics["cases"].size(), gains["objectives_per_case"].size()) << design;
    for (const auto& c : metrics["cases"]) {
      const std::string name = c["name"].get<std::string>();
      const json& recorded = gains["objectives_per_case"][name];
      EXPECT_EQ(worst_translation_rms(c), recorded["worst rms_error[x,y,z]"].get<double>()) << design << ", " << name;
      EXPECT_EQ(c["metrics"]["effort"]["chattering"].get<double>(), recorded["worst chattering"].get<double>())
          << design << ", " << name;
      EXPECT_EQ(c["status"], recorded["status"]) << design << ", " << name;
    }
  }
}

TEST_F(CommittedDesigns, TheDefaultDesignsOutOfSampleProofIsWhatVerifyGivesOnTheSameDraws) {
  const auto folder = kRoot / "results/default-design";
  const json gains = read_json(folder / "gains.json"), run = read_json(folder / "run.json");
  const json& proof = run["out_of_sample"][0];
  ASSERT_EQ(proof["design"], "final");
  const std::uint64_t seed = proof_seed(gains["seed"].get<std::uint64_t>());
  const auto r = run_sptune("verify -q " + (folder / "gains.json").string() + " --scenario " + scenario_of(run) +
                            " --samples " + std::to_string(proof["samples"].get<long>()) + " --seed " +
                            std::to_string(seed) + " --no-sensitivity --threads 2 --out " + (dir_ / "v").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json v = read_json(dir_ / "v/verify.json");
  EXPECT_EQ(v["failure_probability"]["failures"], proof["failures"]);
  for (const auto& o : proof["objectives"]) {
    const std::string label = o["metric"].get<std::string>();
    ASSERT_TRUE(v["statistics"].contains(label)) << label;
    EXPECT_EQ(v["statistics"][label]["p95"].get<double>(), o["out_of_sample_p95"].get<double>()) << label;
  }
}

}  // namespace
}  // namespace sptune::test
