// REPRODUCTION.md is generated: the committed file is exactly what the
// committed study records generate, every committed study is a full run, and
// every large difference from the thesis carries its explanation. The
// generator itself is checked on a synthetic study.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <set>
#include <unistd.h>

#include "lib/config/atomic_file.hpp"
#include "optim/studies/reproduction_report.hpp"
#include "optim/studies/study_record.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_conclusions.hpp"

namespace sptune {
namespace {

const std::filesystem::path kResults = std::filesystem::path(SPTUNE_SOURCE_DIR) / "results";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CommittedReproduction, ReportIsWhatTheCommittedResultsGenerate) {
  const std::string committed = slurp(kResults / "REPRODUCTION.md");
  ASSERT_FALSE(committed.empty());
  EXPECT_TRUE(committed == reproduction_report(thesis_studies(), kResults))
      << "results/REPRODUCTION.md is stale: run `sptune reproduce --report` (or the studies) and commit it";
}

TEST(CommittedReproduction, EveryStudyIsCommittedAsAFullRun) {
  for (const auto& s : thesis_studies()) {
    const auto path = kResults / s.name / "study.json";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const auto doc = nlohmann::json::parse(slurp(path));
    EXPECT_FALSE(doc["quick"].get<bool>()) << s.name;
    for (const auto& f : doc["files"]) EXPECT_TRUE(std::filesystem::exists(kResults / s.name / f.get<std::string>())) << f;
  }
}

TEST(CommittedReproduction, EveryLargeDifferenceIsExplained) {
  const auto problems = unexplained_differences(thesis_studies(), kResults);
  for (const auto& p : problems) ADD_FAILURE() << p;
}

TEST(ReproductionReport, RatiosAndExplanationsFollowTheNumbers) {
  const auto dir = std::filesystem::temp_directory_path() / ("sptune-report-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "demo");
  StudyDefinition s{.name = "demo",
                    .section = "9.9",
                    .title = "a demo",
                    .conditions = "none",
                    .figures = {{"close", "close value", "Table 9.1", 2.0, "mm", "CLOSE-WHY"},
                                {"far", "far value", "Table 9.2", 2.0, "mm", "FAR-WHY"},
                                {"missing", "missing value", "Table 9.3", 1.0, "", "MISSING-WHY"}},
                    .claims = {{"c1", "9.9 text", "it holds", "C1-WHY"}, {"c2", "9.9 text", "it fails", "C2-WHY"}},
                    .run = {}};
  StudyResult r;
  r.measured = {{"close", 3.0}, {"far", 5.0}};
  r.verdicts["c1"] = {"holds", "ok"};
  r.verdicts["c2"] = {"not reproduced", "bad"};
  StudyContext ctx;
  write_file_atomically(dir / "demo" / "study.json", study_record(s, r, ctx).dump(2));
  const std::string md = reproduction_report({s}, dir);
  EXPECT_NE(md.find("| close value | Table 9.1 | 2 mm | 3 mm | 1.5 |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("| far value | Table 9.2 | 2 mm | 5 mm | 2.5 | FAR-WHY |"), std::string::npos) << md;
  EXPECT_NE(md.find("not measured"), std::string::npos);
  EXPECT_NE(md.find("MISSING-WHY"), std::string::npos);
  EXPECT_EQ(md.find("CLOSE-WHY"), std::string::npos);
  EXPECT_EQ(md.find("C1-WHY"), std::string::npos);
  EXPECT_NE(md.find("C2-WHY"), std::string::npos);
  EXPECT_TRUE(unexplained_differences({s}, dir).empty());
  s.figures[1].explanation.clear();
  s.claims[1].explanation.clear();
  EXPECT_EQ(unexplained_differences({s}, dir).size(), 2u);
  // A file that is not this study's record is bad input, named.
  write_file_atomically(dir / "demo" / "study.json", "{\"study\": \"other\"}");
  try {
    reproduction_report({s}, dir);
    ADD_FAILURE() << "a foreign record was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("study.json"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(StudyRecord, FigureDiffersOutsideAFactorOfTwo) {
  const double a = 1.9, b = 2.1, c = 0.49, z = 0.0;
  EXPECT_FALSE(figure_differs(1.0, &a));
  EXPECT_TRUE(figure_differs(1.0, &b));
  EXPECT_TRUE(figure_differs(1.0, &c));
  EXPECT_TRUE(figure_differs(1.0, nullptr));
  EXPECT_FALSE(figure_differs(0.0, &z));
}

TEST(StudyRegistry, NamesAreUniqueAndUnknownNamesGetASuggestion) {
  std::set<std::string> names;
  for (const auto& s : thesis_studies()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_FALSE(s.section.empty());
    EXPECT_TRUE(static_cast<bool>(s.run)) << s.name;
  }
  try {
    find_study("ch5-stp");
    ADD_FAILURE();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("ch5-step"), std::string::npos);
  }
}

}  // namespace
}  // namespace sptune

namespace sptune {
namespace {

TEST(ThesisConclusions, EveryReferenceNamesAClaimOrFigureThatExists) {
  const auto studies = thesis_studies();
  const auto find = [&](const std::string& name) -> const StudyDefinition* {
    for (const auto& s : studies)
      if (s.name == name) return &s;
    return nullptr;
  };
  for (const auto& c : thesis_conclusions())
    for (const auto& ref : c.tested_by) {
      const StudyDefinition* s = find(ref.study);
      ASSERT_NE(s, nullptr) << ref.study;
      EXPECT_TRUE(std::any_of(s->claims.begin(), s->claims.end(), [&](const ThesisClaim& k) { return k.id == ref.claim; }))
          << "conclusion " << c.number << ": " << ref.study << "/" << ref.claim;
    }
  for (const auto& k : thesis_contradictions())
    for (const auto& q : k.ratios) {
      const StudyDefinition* s = find(q.study);
      ASSERT_NE(s, nullptr) << q.study;
      for (const std::string& id : {q.numerator, q.denominator})
        EXPECT_TRUE(std::any_of(s->figures.begin(), s->figures.end(), [&](const ThesisFigure& f) { return f.id == id; }))
            << q.study << "/" << id;
    }
}

TEST(ThesisConclusions, AConclusionIsNeverKinderThanItsClaims) {
  EXPECT_EQ(conclusion_verdict({}), "not tested");
  EXPECT_EQ(conclusion_verdict({"holds", "holds"}), "holds");
  EXPECT_EQ(conclusion_verdict({"holds", "partly"}), "partly");
  EXPECT_EQ(conclusion_verdict({"holds", "not reproduced"}), "partly");
  EXPECT_EQ(conclusion_verdict({"not reproduced", "not measured"}), "not reproduced");
  EXPECT_EQ(conclusion_verdict({"partly", "not reproduced"}), "partly");
}

TEST(ThesisConclusions, TheReportStatesTheContradictionsWithTheTablesOwnNumbers) {
  const std::string report = reproduction_report(thesis_studies(), kResults);
  ASSERT_NE(report.find("## The thesis' conclusions (chapter 8)"), std::string::npos);
  // Table 5.3 / 5.2: the new SMC's x error 3.5 % loaded against 0.25 % without load.
  EXPECT_NE(report.find("new SMC, Ex, 200 kg / no load: 3.5 / 0.25 = 14"), std::string::npos);
}

}  // namespace
}  // namespace sptune
