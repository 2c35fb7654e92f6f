// `sptune reproduce` end to end: the list, every study's quick run, results
// that do not depend on the run or the thread count, and bad input that is
// refused before anything runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

const char* kStudies[] = {"ch3-fk", "ch4-fuzzy-pid", "ch5-step", "ch5-controllers", "ch5-hybrid", "ch5-fsmc",
                          "ch6-tables",    "ch6-siso", "ch6-moga",        "ch6-joint-vs-task", "ch7-nfsmc"};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReproduceCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("reproduce"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ReproduceCli, ListsEveryStudyWithItsThesisSection) {
  const auto r = run_sptune("reproduce --list");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* s : kStudies) EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_NE(r.out.find("Table 5.1"), std::string::npos);
  EXPECT_NE(r.out.find("6.6"), std::string::npos);
}

TEST_F(ReproduceCli, QuickRunOfEveryStudyWritesItsRecordAndTheReport) {
#ifdef SPTUNE_SANITIZED
  // ch4-fuzzy-pid samples at 10 µs: its quick run takes a minute under
  // ASan (1.4 s in Release) and would push the sanitizer suite past its 10
  // minutes. It is left out here under the sanitizers only; the fuzzy PID
  // runs under them in ExampleDesigns (the ch4 design) and the fuzzy
  // controller tests, and the Release suite runs this study here.
  const std::string skipped = "ch4-fuzzy-pid";
#else
  const std::string skipped;
#endif
  std::string studies;
  for (const char* s : kStudies)
    if (s != skipped) studies += std::string(" ") + s;
  const auto r = run_sptune("-q reproduce" + studies + " --quick --threads 2 --out " + dir_.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* s : kStudies) {
    if (s == skipped) continue;
    const auto record = dir_ / s / "study.json";
    ASSERT_TRUE(std::filesystem::exists(record)) << s;
    const auto doc = nlohmann::json::parse(slurp(record));
    EXPECT_TRUE(doc["quick"].get<bool>()) << s;
    for (const auto& f : doc["files"]) EXPECT_TRUE(std::filesystem::exists(dir_ / s / f.get<std::string>())) << f;
  }
  const std::string report = slurp(dir_ / "REPRODUCTION.md");
  if (skipped.empty()) EXPECT_EQ(report.find("Not run yet"), std::string::npos);
  EXPECT_NE(report.find("--quick"), std::string::npos);  // a quick run says so
}

// The committed records cannot drift from the code: the studies that take a
// few seconds in full are rerun and their study.json must equal the bytes in
// results/ (regenerate with `sptune reproduce <study>` and commit when a
// change is meant).
TEST_F(ReproduceCli, TheCheapFullStudiesReproduceTheirCommittedRecordsByteForByte) {
#ifdef SPTUNE_SANITIZED
  GTEST_SKIP() << "a Release check of the committed records; the sanitizers run every study in the quick run";
#endif
  // The records list the plots written, so they are the committed ones only with gnuplot.
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const char* cheap[] = {"ch5-step", "ch5-controllers", "ch5-hybrid", "ch6-tables", "ch6-joint-vs-task", "ch7-nfsmc"};
  std::string names;
  for (const char* s : cheap) names += std::string(" ") + s;
  const auto r = run_sptune("-q reproduce" + names + " --threads 2 --out " + dir_.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* s : cheap) {
    const std::string fresh = slurp(dir_ / s / "study.json");
    const std::string committed = slurp(std::filesystem::path(SPTUNE_SOURCE_DIR) / "results" / s / "study.json");
    ASSERT_FALSE(fresh.empty()) << s;
    EXPECT_TRUE(fresh == committed) << s << ": results/" << s << "/study.json differs from a fresh run; "
                                     << "regenerate it with `sptune reproduce " << s << "`";
  }
}

// Same seed => byte-identical study.json over two runs with 1 and 2 threads; a simulation study and two GA
// studies (no plots: not what is compared).
TEST_F(ReproduceCli, StudyRecordIsTheSameForAnyRunAndThreadCount) {
#ifdef SPTUNE_SANITIZED
  // Nine quick studies take over five minutes under AddressSanitizer; the
  // Release suite checks determinism, and the quick run of every study above
  // puts the same code under the sanitizers.
  GTEST_SKIP() << "determinism is checked in the Release build";
#endif
  const auto run = [&](const std::string& study, const std::string& args, const std::string& out) {
    const auto r = run_sptune("-q reproduce " + study + " --quick --no-plots " + args + " --out " + (dir_ / out).string());
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return slurp(dir_ / out / study / "study.json");
  };
  const std::string a = run("ch6-tables", "--threads 1", "a");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, run("ch6-tables", "--threads 2", "b"));
  // Another seed changes the disturbance of the loaded case: the comparison can fail.
  EXPECT_NE(a, run("ch6-tables", "--seed 7", "d"));
  const std::string g = run("ch6-moga", "--threads 1", "e");
  EXPECT_FALSE(g.empty());
  EXPECT_EQ(g, run("ch6-moga", "--threads 2", "f"));
  // GA designs of fuzzy systems (breakpoint genes) too.
  const std::string z = run("ch5-fsmc", "--threads 1", "g");
  EXPECT_FALSE(z.empty());
  EXPECT_EQ(z, run("ch5-fsmc", "--threads 2", "h"));
  // Online-trained networks whose initial weights come from the seed.
  const std::string n = run("ch7-nfsmc", "--threads 1", "i");
  EXPECT_FALSE(n.empty());
  EXPECT_EQ(n, run("ch7-nfsmc", "--threads 2", "j"));
  EXPECT_NE(n, run("ch7-nfsmc", "--seed 7", "k"));
}

TEST_F(ReproduceCli, CertifyAddsEachGaDesignsCertificateToTheRecordOnlyWhenAsked) {
#ifdef SPTUNE_SANITIZED
  // Two quick ch6-moga runs take two minutes under AddressSanitizer; the
  // certificate's code runs under the sanitizers in the design and
  // FixedStepCertificate tests.
  GTEST_SKIP() << "checked in the Release build";
#endif
  const auto record = [&](const std::string& args, const std::string& out) {
    const auto r = run_sptune("-q reproduce ch6-moga --quick --no-plots --threads 2 " + args + " --out " +
                              (dir_ / out).string());
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return nlohmann::json::parse(slurp(dir_ / out / "ch6-moga" / "study.json"));
  };
  const nlohmann::json plain = record("", "plain"), certified = record("--certify", "certified");
  for (const char* design : {"thesis_moga", "reposed_1ms"}) {
    const nlohmann::json& p = plain.at("details").at(design);
    const nlohmann::json& c = certified.at("details").at(design);
    EXPECT_FALSE(p.contains("fixed_step_certificate")) << design;
    ASSERT_TRUE(c.contains("fixed_step_certificate")) << design;
    const nlohmann::json& cert = c["fixed_step_certificate"];
    EXPECT_TRUE(cert.contains("passed")) << cert.dump();
    EXPECT_FALSE(cert.contains("wall_seconds"));  // records hold no timing
    // Certifying re-simulates; it does not change the study's own results.
    EXPECT_EQ(p.at("front"), c.at("front")) << design;
  }
}

TEST_F(ReproduceCli, UnknownStudyIsRefusedWithASuggestionBeforeAnythingRuns) {
  const auto r = run_sptune("reproduce ch5-step ch6-tabels --quick --out " + (dir_ / "x").string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("did you mean \"ch6-tables\""), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x"));
}

TEST_F(ReproduceCli, UnwritableOutputIsRefusedBeforeAnythingRuns) {
  write_file(dir_ / "file", "not a folder");
  const auto r = run_sptune("reproduce ch5-step --quick --out " + (dir_ / "file").string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find((dir_ / "file").string()), std::string::npos) << r.err;
  if (::geteuid() != 0) {  // root writes anywhere
    std::filesystem::create_directories(dir_ / "ro");
    ::chmod((dir_ / "ro").c_str(), 0555);
    const auto q = run_sptune("reproduce ch5-step --quick --out " + (dir_ / "ro").string());
    EXPECT_EQ(q.exit_status, 2);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "ro" / "ch5-step"));
  }
}

}  // namespace
}  // namespace sptune::test
