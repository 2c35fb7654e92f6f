#pragma once
// The comparisons that decide a thesis claim, declared with the claim as
// data, and the verdict they give: "holds" when every comparison holds,
// "not reproduced" when a main comparison fails or none holds, else
// "partly", naming the comparisons that fail. A value the run did not measure fails its
// comparison. The report prints each comparison with its numbers beside
// the verdict, so a verdict can never be kinder than its evidence.
#include <map>
#include <string>
#include <vector>

namespace sptune {

enum class Relation { less, less_equal, greater, greater_equal };

struct ClaimComparison {
  std::string what;                     // in words: "the NFSMC's chattering below a tenth of the FSMC's"
  std::string lhs;                      // a measured value (StudyResult::measured key)
  Relation relation = Relation::less;
  std::string rhs;                      // another measured value; empty: compare with `factor` itself
  double factor = 1.0;                  // lhs <relation> factor * rhs
  bool main = false;                    // the claim's main comparison
};

struct ComparisonOutcome {
  bool measured = false;  // both sides were measured
  bool holds = false;
  double lhs = 0.0, rhs = 0.0;  // rhs already scaled by the factor
};

ComparisonOutcome evaluate(const ClaimComparison& c, const std::map<std::string, double>& measured);

// "chattering_nfsmc < 0.1 × chattering_fsmc"
std::string rule_text(const ClaimComparison& c);

struct RuledVerdict {
  std::string verdict;                // "holds" | "partly" | "not reproduced"
  std::vector<std::string> outcomes;  // one line per comparison: "holds: <what> (3.2 < 0.1 × 41 = 4.1)"
  std::vector<std::string> failed;    // the `what` of each comparison that fails
};

// `rules` must not be empty.
RuledVerdict decide_claim(const std::vector<ClaimComparison>& rules, const std::map<std::string, double>& measured);

}  // namespace sptune
