// Verdicts from declared comparisons: a claim whose numbers contradict it
// does not hold, a failed main comparison is "not reproduced", a failed side
// comparison "partly" with its name, a value never measured fails.
#include <gtest/gtest.h>

#include "optim/studies/claim_rule.hpp"

namespace sptune {
namespace {

// "The networks remove the chattering without losing the tracking": the
// numbers of a run where the chattering falls 5.4x but 1.1e7 N/s remains and
// the error grows 1.8x.
const std::map<std::string, double> kRun = {
    {"chattering_nfsmc", 1.1e7}, {"chattering_fsmc", 5.9e7}, {"error_nfsmc", 1.8}, {"error_fsmc", 1.0}};

ClaimComparison removed() {
  return {.what = "chattering removed: below 1 % of the FSMC's", .lhs = "chattering_nfsmc", .relation = Relation::less,
          .rhs = "chattering_fsmc", .factor = 0.01, .main = true};
}
ClaimComparison reduced() {
  return {.what = "chattering reduced", .lhs = "chattering_nfsmc", .relation = Relation::less, .rhs = "chattering_fsmc"};
}
ClaimComparison tracking_kept() {
  return {.what = "tracking not lost: error within 10 % of the FSMC's", .lhs = "error_nfsmc",
          .relation = Relation::less_equal, .rhs = "error_fsmc", .factor = 1.1};
}

TEST(ClaimRule, NumbersThatContradictTheClaimDoNotHold) {
  const RuledVerdict v = decide_claim({reduced(), tracking_kept()}, kRun);
  EXPECT_EQ(v.verdict, "partly");
  ASSERT_EQ(v.failed.size(), 1u);
  EXPECT_EQ(v.failed[0], "tracking not lost: error within 10 % of the FSMC's");
  EXPECT_EQ(v.outcomes[0], "holds: chattering reduced (chattering_nfsmc < chattering_fsmc: 1.1e+07 < 5.9e+07)");
  EXPECT_EQ(v.outcomes[1], "fails: tracking not lost: error within 10 % of the FSMC's (error_nfsmc ≤ 1.1 × error_fsmc: "
                           "1.8 ≤ 1.1 × 1 = 1.1)");
}

TEST(ClaimRule, AFailedMainComparisonIsNotReproduced) {
  EXPECT_EQ(decide_claim({removed(), reduced()}, kRun).verdict, "not reproduced");
  // Nothing holding is not "partly" either, main or not.
  EXPECT_EQ(decide_claim({tracking_kept(), {.what = "w", .lhs = "error_nfsmc", .relation = Relation::less, .factor = 1.0}},
                         kRun)
                .verdict,
            "not reproduced");
}

TEST(ClaimRule, EveryComparisonHoldingHolds) {
  std::map<std::string, double> good = kRun;
  good["chattering_nfsmc"] = 1e5;
  good["error_nfsmc"] = 1.05;
  const RuledVerdict v = decide_claim({removed(), reduced(), tracking_kept()}, good);
  EXPECT_EQ(v.verdict, "holds");
  EXPECT_TRUE(v.failed.empty());
  EXPECT_EQ(v.outcomes[0].rfind("holds (main): chattering removed", 0), 0u) << v.outcomes[0];
}

TEST(ClaimRule, AValueNeverMeasuredFails) {
  std::map<std::string, double> partial = kRun;
  partial.erase("error_fsmc");
  const RuledVerdict v = decide_claim({reduced(), tracking_kept()}, partial);
  EXPECT_EQ(v.verdict, "partly");
  EXPECT_NE(v.outcomes[1].find("not measured"), std::string::npos) << v.outcomes[1];
  partial["error_fsmc"] = std::nan("");
  EXPECT_NE(decide_claim({tracking_kept()}, partial).outcomes[0].find("not measured"), std::string::npos);
  EXPECT_THROW((void)decide_claim({}, kRun), std::invalid_argument);
}

}  // namespace
}  // namespace sptune
