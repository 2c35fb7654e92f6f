#include "optim/studies/claim_rule.hpp"

#include <cmath>
#include <stdexcept>

#include "lib/config/number_text.hpp"

namespace sptune {
namespace {

const char* symbol(Relation r) {
  switch (r) {
    case Relation::less: return "<";
    case Relation::less_equal: return "≤";
    case Relation::greater: return ">";
    case Relation::greater_equal: return "≥";
  }
  return "?";
}

bool compare(double a, Relation r, double b) {
  switch (r) {
    case Relation::less: return a < b;
    case Relation::less_equal: return a <= b;
    case Relation::greater: return a > b;
    case Relation::greater_equal: return a >= b;
  }
  return false;
}

}  // namespace

ComparisonOutcome evaluate(const ClaimComparison& c, const std::map<std::string, double>& measured) {
  ComparisonOutcome out;
  const auto l = measured.find(c.lhs);
  const auto r = c.rhs.empty() ? measured.end() : measured.find(c.rhs);
  if (l == measured.end() || (!c.rhs.empty() && r == measured.end())) return out;
  out.lhs = l->second;
  out.rhs = c.rhs.empty() ? c.factor : c.factor * r->second;
  out.measured = std::isfinite(out.lhs) && std::isfinite(out.rhs);
  out.holds = out.measured && compare(out.lhs, c.relation, out.rhs);
  return out;
}

std::string rule_text(const ClaimComparison& c) {
  std::string rhs = c.rhs.empty() ? sig(c.factor, 4) : (c.factor == 1.0 ? c.rhs : sig(c.factor, 4) + " × " + c.rhs);
  return c.lhs + " " + symbol(c.relation) + " " + rhs;
}

RuledVerdict decide_claim(const std::vector<ClaimComparison>& rules, const std::map<std::string, double>& measured) {
  if (rules.empty()) throw std::invalid_argument("decide_claim: a claim without comparisons");
  RuledVerdict v;
  bool main_failed = false;
  for (const ClaimComparison& c : rules) {
    const ComparisonOutcome o = evaluate(c, measured);
    std::string numbers = !o.measured ? "not measured"
                                      : sig(o.lhs, 3) + " " + symbol(c.relation) + " " +
                                            (c.rhs.empty() || c.factor == 1.0 ? "" : sig(c.factor, 3) + " × ") +
                                            (c.rhs.empty() || c.factor == 0.0 ? sig(o.rhs, 3) : sig(o.rhs / c.factor, 3) +
                                                                                  (c.factor == 1.0 ? "" : " = " + sig(o.rhs, 3)));
    v.outcomes.push_back(std::string(o.holds ? "holds" : "fails") + (c.main ? " (main)" : "") + ": " + c.what + " (" +
                         rule_text(c) + ": " + numbers + ")");
    if (!o.holds) {
      v.failed.push_back(c.what);
      main_failed = main_failed || c.main;
    }
  }
  // Nothing holding is no partial reproduction either.
  v.verdict = v.failed.empty() ? "holds" : main_failed || v.failed.size() == rules.size() ? "not reproduced" : "partly";
  return v;
}

}  // namespace sptune
