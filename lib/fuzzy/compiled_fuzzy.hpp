#pragma once
// A fuzzy system compiled for the control loop: the same inference as
// fuzzylite's Engine::process() (same formulas, same tolerance; results agree
// to the last bits, docs/fuzzy.md), on flat arrays, with no
// allocation and no virtual call per evaluation. Built once from a
// FuzzySystem; immutable and shared, like the platform model, while each
// user keeps its own Workspace (the Model/Data split of Pinocchio).
//
// Supported: Mamdani (Centroid; Minimum/AlgebraicProduct implication;
// Maximum/AlgebraicSum aggregation) and Takagi-Sugeno (WeightedAverage or
// WeightedSum of Constant/Linear terms); Triangle, Trapezoid and Gaussian
// input terms; and/or antecedents with Minimum/AlgebraicProduct and
// Maximum/AlgebraicSum; rule weights; lock-range on inputs and outputs.
// FuzzySystem refuses anything else when it loads.
//
// Skipping work is exact: the centroid only samples the points where some
// fired term can be non-zero, since fuzzylite adds exact zeros elsewhere,
// and under Maximum aggregation a term fired by several rules is sampled
// once with the largest degree (see evaluate()); and a rule that is a
// conjunction under Minimum (or one proposition) with a weight >= 0 cannot
// fire while one of its terms has a membership <= 0, so it is not evaluated.
#include <cstdint>
#include <span>
#include <vector>

#include "lib/fuzzy/fuzzy_system.hpp"

namespace sptune {

class CompiledFuzzy {
 public:
  // Scratch space of one user; sized by workspace(), reused every call.
  struct Workspace {
    std::vector<double> inputs;      // values after lock-range
    std::vector<double> membership;  // of every input term
    std::vector<double> stack;       // antecedent evaluation
    std::vector<std::int32_t> fired_term;  // per output: fired (term, degree)
    std::vector<double> fired_degree;
    std::vector<std::uint8_t> fired_implication;
    std::vector<std::int32_t> fired_count;
    std::vector<double> mu;  // aggregated membership per centroid cell
    std::vector<std::uint64_t> candidates;  // rules that may fire, a bit each
  };

  explicit CompiledFuzzy(const FuzzySystem& system);

  std::size_t input_count() const { return inputs_.size(); }
  std::size_t output_count() const { return outputs_.size(); }
  Workspace workspace() const;

  // in: input_count() values; out: output_count() values. A NaN input gives
  // NaN outputs (fuzzylite would let min/max skip it): a NaN reaching a
  // controller is a failure to report, not a value to fuzzify.
  void evaluate(std::span<const double> in, std::span<double> out, Workspace& ws) const;
  // One input, first output.
  double evaluate(double x, Workspace& ws) const;

  FuzzyRange input_range(std::size_t i) const { return {inputs_[i].min, inputs_[i].max}; }

  // The edits a design's fuzzy genes make (lib/fuzzy/fuzzy_tuning.hpp), made
  // on the compiled arrays: the numbers are the ones fuzzylite would hold
  // after the same edit, so a candidate needs neither fuzzylite nor text.
  // Conclusion k, in rule order (blocks, rules, conclusions), names term
  // `term` (0-based, below conclusion_term_count(k)) of its output.
  std::size_t conclusion_count() const { return conclusions_.size(); }
  std::size_t conclusion_term_count(std::size_t k) const;
  void set_conclusion_term(std::size_t k, std::size_t term);
  // Every Triangle/Trapezoid vertex of a variable (input `index`, or output
  // `index` when `output`) equal to from[j] becomes to[j]; `from` is sorted.
  void move_vertices(bool output, std::size_t index, std::span<const double> from, std::span<const double> to);

 private:
  enum class TermKind : std::uint8_t { triangle, trapezoid, gaussian, constant, linear };
  enum class Norm : std::uint8_t { none = 0, minimum = 1, product = 2, maximum = 3, algebraic_sum = 4 };
  enum class Defuzz : std::uint8_t { centroid, weighted_average, weighted_sum };

  struct Term {
    TermKind kind;
    double a = 0, b = 0, c = 0, d = 0;  // vertices; gaussian: mean a, sd b; constant: a
    double height = 1;
    bool finite = false;  // all vertices finite: the fast paths apply
    std::int32_t first_coefficient = 0;  // linear: into coefficients_ (inputs + constant)
    std::int32_t coefficient_count = 0;
    double support_lo = 0, support_hi = 0;  // where membership can be non-zero
  };
  struct Input {
    double min, max;
    bool lock;
    std::int32_t first_term, term_count;  // into input_terms_
  };
  struct Output {
    double min, max, default_value;
    bool lock;
    Defuzz defuzz;
    Norm aggregation;
    std::int32_t resolution;
    std::int32_t first_term, term_count;  // into output_terms_
    std::int32_t first_cell;              // centroid: into cells_
  };
  struct Conclusion {
    std::int32_t output, term;  // term: index into output_terms_
  };
  struct Rule {
    double weight;
    Norm conjunction, disjunction, implication;
    std::int32_t first_op, op_count;            // into program_
    std::int32_t first_conclusion, conclusion_count;
  };
  static constexpr std::int32_t kAnd = -1, kOr = -2;

  void set_support(Term& t) const;
  double membership(const Term& t, double x) const;
  double fast_membership(const Term& t, double x) const;
  double linear_value(const Term& t, const Workspace& ws) const;
  double defuzzify(const Output& o, std::size_t index, Workspace& ws) const;
  void fire(const Rule& r, Workspace& ws) const;

  double macheps_;
  std::vector<Input> inputs_;
  std::vector<Output> outputs_;
  std::vector<Term> input_terms_, output_terms_;
  std::vector<double> coefficients_;
  std::vector<double> cells_;  // centroid sample points of every output
  std::vector<std::int32_t> program_;  // postfix: >= 0 input term, kAnd, kOr
  std::vector<Rule> rules_;
  std::vector<Conclusion> conclusions_;
  // Bit r of word r / 64 stands for rule r. Per input term, the rules its
  // membership <= 0 rules out; and every rule.
  std::size_t rule_words_ = 0;
  std::vector<std::uint64_t> ruled_out_by_term_, all_rules_;
  std::size_t max_stack_ = 1;
  std::size_t max_fired_ = 1;  // per output
};

}  // namespace sptune
