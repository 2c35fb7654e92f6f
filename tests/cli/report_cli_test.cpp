// `sptune report` and the report.html that design and verify write: a small
// design's folder gets its page, `report` rebuilds it, and a folder that is no
// sptune output or holds a truncated run.json exits 2 naming it, writing nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"
#include "tests/cli/small_design.hpp"

namespace sptune::test {
namespace {

namespace fs = std::filesystem;

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("report-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportCli, DesignWritesItsPageAndReportRebuildsTheSame) {
  write_file(dir_ / "s.json", small_design(0.2, 2).dump(2));
  const auto out = dir_ / "design";
  const auto d = run_sptune("-q design " + (dir_ / "s.json").string() + " --no-certificate --out " + out.string());
  ASSERT_EQ(d.exit_status, 0) << d.err;
  const std::string page = read_file(out / "report.html");
  ASSERT_FALSE(page.empty());
  EXPECT_NE(page.find("id=\"r0-front-0-1\""), std::string::npos);
  EXPECT_NE(page.find("id=\"r0-gains\""), std::string::npos);
  EXPECT_NE(page.find("Not made: --no-certificate"), std::string::npos);
  const auto population = nlohmann::json::parse(read_file(out / "pareto.json"))["population"].size();
  std::size_t points = 0;
  for (auto at = page.find("class=\"point pop "); at != std::string::npos; at = page.find("class=\"point pop ", at + 1))
    ++points;
  EXPECT_EQ(points, population);
  fs::remove(out / "report.html");
  const auto r = run_sptune("report " + out.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.out, (out / "report.html").string() + "\n");
  EXPECT_EQ(read_file(out / "report.html"), page);
}

TEST_F(ReportCli, NoSptuneOutputOrATruncatedRunJsonExitsTwoNamingIt) {
  fs::create_directories(dir_ / "plain");
  write_file(dir_ / "plain" / "notes.txt", "not an output\n");
  const auto a = run_sptune("report " + (dir_ / "plain").string());
  EXPECT_EQ(a.exit_status, 2);
  EXPECT_NE(a.err.find((dir_ / "plain").string() + ": not an sptune output folder"), std::string::npos) << a.err;
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "report.html"));

  const fs::path design = dir_ / "copy";
  fs::copy(fs::path(SPTUNE_SOURCE_DIR) / "results" / "default-design", design);
  const std::string run = read_file(design / "run.json");
  write_file(design / "run.json", run.substr(0, run.size() / 2));
  const auto b = run_sptune("report " + design.string() + " --out " + (dir_ / "page.html").string());
  EXPECT_EQ(b.exit_status, 2);
  EXPECT_NE(b.err.find((design / "run.json").string()), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));

  // Every folder is checked before any page is written.
  write_file(design / "run.json", run);
  const auto c = run_sptune("report " + design.string() + " " + (dir_ / "plain").string());
  EXPECT_EQ(c.exit_status, 2);
  EXPECT_FALSE(fs::exists(design / "report.html"));
}

}  // namespace
}  // namespace sptune::test
