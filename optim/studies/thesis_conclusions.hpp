#pragma once
// The thesis' closing conclusions (chapter 8) and the claims of the studies
// that test each one, typed once as data; and the places where the thesis
// contradicts its own tables, each stated with the table values that show
// it. REPRODUCTION.md derives a conclusion's verdict from its claims'.
#include <string>
#include <vector>

namespace sptune {

struct ClaimReference {
  std::string study;  // "ch5-hybrid"
  std::string claim;  // a claim id of that study
};

struct ThesisConclusion {
  int number = 0;
  std::string text;
  std::vector<ClaimReference> tested_by;  // empty: no study tests it
  std::string note;                       // what the claims do and do not cover
};

const std::vector<ThesisConclusion>& thesis_conclusions();

// "holds" when every claim holds, "not reproduced" when none holds (or
// none was measured), else "partly"; "not tested" without claims.
std::string conclusion_verdict(const std::vector<std::string>& claim_verdicts);

// A ratio of two of a study's thesis figures (ThesisFigure::id).
struct ThesisRatio {
  std::string what;  // "new SMC, Ex"
  std::string study;
  std::string numerator, denominator;
};

struct ThesisContradiction {
  std::string where;   // "5.3.3 text and Tables 5.2-5.3"
  std::string text;    // what the thesis' text says
  std::vector<ThesisRatio> ratios;  // what its own tables give
};

const std::vector<ThesisContradiction>& thesis_contradictions();

}  // namespace sptune
