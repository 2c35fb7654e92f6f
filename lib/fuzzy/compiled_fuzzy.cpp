#include "lib/fuzzy/compiled_fuzzy.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "lib/config/input_error.hpp"

namespace sptune {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// fuzzylite's comparisons (fl/Operation.h), with its tolerance.
struct Compare {
  double eps;
  bool eq(double a, double b) const { return a == b || std::abs(a - b) < eps || (a != a && b != b); }
  bool lt(double a, double b) const { return !eq(a, b) && a < b; }
  bool gt(double a, double b) const { return !eq(a, b) && a > b; }
  bool le(double a, double b) const { return eq(a, b) || a < b; }
};

}  // namespace

CompiledFuzzy::CompiledFuzzy(const FuzzySystem& system) : macheps_(fl::fuzzylite::macheps()) {
  const fl::Engine& e = system.engine();
  std::map<const fl::Term*, std::int32_t> input_term_index, output_term_index;

  auto compile_term = [&](const fl::Term* t, Term& out) {
    out.height = t->getHeight();
    if (const auto* tri = dynamic_cast<const fl::Triangle*>(t)) {
      out.kind = TermKind::triangle;
      out.a = tri->getVertexA();
      out.b = tri->getVertexB();
      out.c = tri->getVertexC();
    } else if (const auto* tr = dynamic_cast<const fl::Trapezoid*>(t)) {
      out.kind = TermKind::trapezoid;
      out.a = tr->getVertexA();
      out.b = tr->getVertexB();
      out.c = tr->getVertexC();
      out.d = tr->getVertexD();
    } else if (const auto* g = dynamic_cast<const fl::Gaussian*>(t)) {
      out.kind = TermKind::gaussian;
      out.a = g->getMean();
      out.b = g->getStandardDeviation();
    } else if (const auto* k = dynamic_cast<const fl::Constant*>(t)) {
      out.kind = TermKind::constant;
      out.a = k->getValue();
    } else if (const auto* lin = dynamic_cast<const fl::Linear*>(t)) {
      out.kind = TermKind::linear;
      out.first_coefficient = static_cast<std::int32_t>(coefficients_.size());
      out.coefficient_count = static_cast<std::int32_t>(lin->coefficients().size());
      for (double c : lin->coefficients()) coefficients_.push_back(c);
    } else {
      throw InputError(system.origin(), "term \"" + t->getName() + "\": type " + t->className() + " cannot be compiled");
    }
    set_support(out);
  };

  for (std::size_t i = 0; i < e.numberOfInputVariables(); ++i) {
    const fl::InputVariable* v = e.getInputVariable(i);
    Input in{v->getMinimum(), v->getMaximum(), v->isLockValueInRange(),
             static_cast<std::int32_t>(input_terms_.size()), static_cast<std::int32_t>(v->numberOfTerms())};
    for (const fl::Term* t : v->terms()) {
      input_term_index[t] = static_cast<std::int32_t>(input_terms_.size());
      input_terms_.emplace_back();
      compile_term(t, input_terms_.back());
    }
    inputs_.push_back(in);
  }
  for (std::size_t i = 0; i < e.numberOfOutputVariables(); ++i) {
    const fl::OutputVariable* v = e.getOutputVariable(i);
    Output out{};
    out.min = v->getMinimum();
    out.max = v->getMaximum();
    out.default_value = v->getDefaultValue();
    out.lock = v->isLockValueInRange();
    const std::string d = v->getDefuzzifier()->className();
    out.defuzz = d == "Centroid" ? Defuzz::centroid : d == "WeightedAverage" ? Defuzz::weighted_average : Defuzz::weighted_sum;
    out.resolution = out.defuzz == Defuzz::centroid ? static_cast<const fl::Centroid*>(v->getDefuzzifier())->getResolution() : 0;
    const fl::SNorm* agg = v->getAggregation();
    out.aggregation = agg == nullptr ? Norm::none : agg->className() == "Maximum" ? Norm::maximum : Norm::algebraic_sum;
    out.first_term = static_cast<std::int32_t>(output_terms_.size());
    out.term_count = static_cast<std::int32_t>(v->numberOfTerms());
    for (const fl::Term* t : v->terms()) {
      output_term_index[t] = static_cast<std::int32_t>(output_terms_.size());
      output_terms_.emplace_back();
      compile_term(t, output_terms_.back());
    }
    // Centroid cells x_i = min + (i + 1/2) dx, computed as fuzzylite does.
    out.first_cell = static_cast<std::int32_t>(cells_.size());
    if (out.defuzz == Defuzz::centroid) {
      const double dx = (out.max - out.min) / out.resolution;
      for (int c = 0; c < out.resolution; ++c) cells_.push_back(out.min + (c + 0.5) * dx);
    }
    outputs_.push_back(out);
  }

  auto norm_of = [](const fl::Norm* n) {
    if (n == nullptr) return Norm::none;
    const std::string c = n->className();
    if (c == "Minimum") return Norm::minimum;
    if (c == "AlgebraicProduct") return Norm::product;
    if (c == "Maximum") return Norm::maximum;
    return Norm::algebraic_sum;
  };
  std::vector<std::size_t> conclusions_per_output(outputs_.size(), 0);
  for (const fl::RuleBlock* b : e.ruleBlocks()) {
    for (const fl::Rule* r : b->rules()) {
      Rule rule{};
      rule.weight = r->getWeight();
      rule.conjunction = norm_of(b->getConjunction());
      rule.disjunction = norm_of(b->getDisjunction());
      rule.implication = norm_of(b->getImplication());
      rule.first_op = static_cast<std::int32_t>(program_.size());
      std::size_t depth = 0, max_depth = 0;
      // Postfix of the expression tree, left before right as fuzzylite
      // evaluates it.
      auto emit = [&](auto&& self, const fl::Expression* x) -> void {
        if (x->type() == fl::Expression::Proposition) {
          const auto* p = static_cast<const fl::Proposition*>(x);
          program_.push_back(input_term_index.at(p->term));
          max_depth = std::max(max_depth, ++depth);
          return;
        }
        const auto* op = static_cast<const fl::Operator*>(x);
        self(self, op->left);
        self(self, op->right);
        program_.push_back(op->name == fl::Rule::andKeyword() ? kAnd : kOr);
        --depth;
      };
      emit(emit, r->getAntecedent()->getExpression());
      rule.op_count = static_cast<std::int32_t>(program_.size()) - rule.first_op;
      max_stack_ = std::max(max_stack_, max_depth);
      rule.first_conclusion = static_cast<std::int32_t>(conclusions_.size());
      for (const fl::Proposition* p : r->getConsequent()->conclusions()) {
        const auto* ov = static_cast<const fl::OutputVariable*>(p->variable);
        std::int32_t oi = 0;
        while (e.getOutputVariable(static_cast<std::size_t>(oi)) != ov) ++oi;
        conclusions_.push_back({oi, output_term_index.at(p->term)});
        ++conclusions_per_output[static_cast<std::size_t>(oi)];
      }
      rule.conclusion_count = static_cast<std::int32_t>(conclusions_.size()) - rule.first_conclusion;
      rules_.push_back(rule);
    }
  }
  for (std::size_t n : conclusions_per_output) max_fired_ = std::max(max_fired_, n);

  // A conjunction under Minimum with weight w >= 0 has degree
  // w min(m_1, ..., m_n) <= 0, so it does not fire, as soon as one m_i <= 0
  // (fuzzylite's min skips a NaN and takes the other side, <= 0 too).
  rule_words_ = (rules_.size() + 63) / 64;
  all_rules_.assign(rule_words_, 0);
  ruled_out_by_term_.assign(input_terms_.size() * rule_words_, 0);
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    const Rule& rule = rules_[r];
    const std::uint64_t bit = std::uint64_t{1} << (r % 64);
    all_rules_[r / 64] |= bit;
    bool conjunction = rule.weight >= 0.0 && (rule.op_count == 1 || rule.conjunction == Norm::minimum);
    for (std::int32_t k = rule.first_op; k < rule.first_op + rule.op_count; ++k)
      conjunction = conjunction && program_[static_cast<std::size_t>(k)] != kOr;
    if (!conjunction) continue;
    for (std::int32_t k = rule.first_op; k < rule.first_op + rule.op_count; ++k) {
      const std::int32_t code = program_[static_cast<std::size_t>(k)];
      if (code >= 0) ruled_out_by_term_[static_cast<std::size_t>(code) * rule_words_ + r / 64] |= bit;
    }
  }
}

void CompiledFuzzy::set_support(Term& t) const {
  switch (t.kind) {
    case TermKind::triangle:
      t.support_lo = t.a;
      t.support_hi = t.c;
      break;
    case TermKind::trapezoid:
      t.support_lo = t.a;
      t.support_hi = t.d;
      break;
    case TermKind::gaussian:
      t.support_lo = -kInf;
      t.support_hi = kInf;
      break;
    default:
      t.support_lo = t.support_hi = 0.0;
  }
  t.finite = std::isfinite(t.a) && std::isfinite(t.b) && std::isfinite(t.c) && std::isfinite(t.d);
  // The tolerance of fuzzylite's comparisons lets a point just outside a
  // support give a (tiny) value: sample a little wider than the support.
  const double margin = 4.0 * macheps_;
  t.support_lo -= margin;
  t.support_hi += margin;
}

std::size_t CompiledFuzzy::conclusion_term_count(std::size_t k) const {
  return static_cast<std::size_t>(outputs_.at(static_cast<std::size_t>(conclusions_.at(k).output)).term_count);
}

void CompiledFuzzy::set_conclusion_term(std::size_t k, std::size_t term) {
  Conclusion& c = conclusions_.at(k);
  const Output& o = outputs_[static_cast<std::size_t>(c.output)];
  if (term >= static_cast<std::size_t>(o.term_count)) throw std::out_of_range("CompiledFuzzy::set_conclusion_term");
  c.term = o.first_term + static_cast<std::int32_t>(term);
}

void CompiledFuzzy::move_vertices(bool output, std::size_t index, std::span<const double> from,
                                  std::span<const double> to) {
  const std::int32_t first = output ? outputs_.at(index).first_term : inputs_.at(index).first_term;
  const std::int32_t count = output ? outputs_[index].term_count : inputs_[index].term_count;
  std::vector<Term>& terms = output ? output_terms_ : input_terms_;
  auto move = [&](double& x) {
    const auto it = std::lower_bound(from.begin(), from.end(), x);
    if (it != from.end() && *it == x) x = to[static_cast<std::size_t>(it - from.begin())];
  };
  for (std::int32_t i = first; i < first + count; ++i) {
    Term& t = terms[static_cast<std::size_t>(i)];
    if (t.kind != TermKind::triangle && t.kind != TermKind::trapezoid) continue;
    move(t.a);
    move(t.b);
    move(t.c);
    if (t.kind == TermKind::trapezoid) move(t.d);
    set_support(t);
  }
}

CompiledFuzzy::Workspace CompiledFuzzy::workspace() const {
  Workspace ws;
  ws.inputs.assign(inputs_.size(), 0.0);
  ws.membership.assign(input_terms_.size(), 0.0);
  ws.stack.assign(max_stack_, 0.0);
  ws.candidates.assign(rule_words_, 0);
  ws.fired_term.assign(outputs_.size() * max_fired_, 0);
  ws.fired_degree.assign(outputs_.size() * max_fired_, 0.0);
  ws.fired_implication.assign(outputs_.size() * max_fired_, 0);
  ws.fired_count.assign(outputs_.size(), 0);
  std::int32_t cells = 1;
  for (const Output& o : outputs_) cells = std::max(cells, o.resolution);
  ws.mu.assign(static_cast<std::size_t>(cells), 0.0);
  return ws;
}

double CompiledFuzzy::membership(const Term& t, double x) const {
  const Compare op{macheps_};
  switch (t.kind) {
    case TermKind::triangle:
      if (std::isnan(x)) return x;
      if (op.lt(x, t.a) || op.gt(x, t.c)) return t.height * 0.0;
      if (op.eq(x, t.b)) return t.height * 1.0;
      if (op.lt(x, t.b)) {
        if (t.a == -kInf) return t.height * 1.0;
        return t.height * (x - t.a) / (t.b - t.a);
      }
      if (t.c == kInf) return t.height * 1.0;
      return t.height * (t.c - x) / (t.c - t.b);
    case TermKind::trapezoid:
      if (std::isnan(x)) return x;
      if (op.lt(x, t.a) || op.gt(x, t.d)) return t.height * 0.0;
      if (op.lt(x, t.b)) {
        if (t.a == -kInf) return t.height * 1.0;
        return t.height * std::min(1.0, (x - t.a) / (t.b - t.a));
      }
      if (op.le(x, t.c)) return t.height * 1.0;
      if (op.lt(x, t.d)) {
        if (t.d == kInf) return t.height * 1.0;
        return t.height * (t.d - x) / (t.d - t.c);
      }
      if (t.d == kInf) return t.height * 1.0;
      return t.height * 0.0;
    case TermKind::gaussian:
      if (std::isnan(x)) return x;
      return t.height * std::exp((-(x - t.a) * (x - t.a)) / (2.0 * t.b * t.b));
    case TermKind::constant:
      return t.height * t.a;
    case TermKind::linear:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();  // linear terms go through linear_value
}

// membership() with its plain cases first: a finite triangle seen from
// beyond its feet or clear of its vertices (by more than the tolerance),
// where every one of fuzzylite's comparisons has an obvious outcome.
inline double CompiledFuzzy::fast_membership(const Term& t, double x) const {
  if (t.kind == TermKind::triangle && t.finite) {
    const double eps = macheps_;
    if (t.a - x >= eps || x - t.c >= eps) return t.height * 0.0;
    if (x - t.a >= eps && t.b - x >= eps) return t.height * (x - t.a) / (t.b - t.a);
    if (x - t.b >= eps && t.c - x >= eps) return t.height * (t.c - x) / (t.c - t.b);
  }
  return membership(t, x);
}

double CompiledFuzzy::linear_value(const Term& t, const Workspace& ws) const {
  // fl::Linear: the inputs it has coefficients for, then the constant.
  double result = 0.0;
  const double* c = coefficients_.data() + t.first_coefficient;
  const std::size_t n = inputs_.size(), count = static_cast<std::size_t>(t.coefficient_count);
  for (std::size_t i = 0; i < std::min(n, count); ++i) result += c[i] * ws.inputs[i];
  if (count > n) result += c[count - 1];
  return t.height * result;
}

namespace {

inline double norm_compute(std::uint8_t kind, double a, double b) {
  // fuzzylite: Minimum = Op::min, AlgebraicProduct = a*b, Maximum = Op::max,
  // AlgebraicSum = a + b - a*b.
  switch (kind) {
    case 1: return std::isnan(a) ? b : std::isnan(b) ? a : (a < b ? a : b);  // Op::min
    case 2: return a * b;
    case 3: return std::isnan(a) ? b : std::isnan(b) ? a : (a > b ? a : b);  // Op::max
    case 4: return a + b - (a * b);
    default: return b;
  }
}

}  // namespace

double CompiledFuzzy::defuzzify(const Output& o, std::size_t index, Workspace& ws) const {
  const std::int32_t count = ws.fired_count[index];
  const std::int32_t* terms = ws.fired_term.data() + index * max_fired_;
  const double* degrees = ws.fired_degree.data() + index * max_fired_;
  const std::uint8_t* implications = ws.fired_implication.data() + index * max_fired_;
  if (o.defuzz != Defuzz::centroid) {
    double sum = 0.0, weights = 0.0;
    for (std::int32_t k = 0; k < count; ++k) {
      const Term& t = output_terms_[static_cast<std::size_t>(terms[k])];
      const double w = degrees[k];
      const double z = t.kind == TermKind::linear ? linear_value(t, ws) : membership(t, w);
      sum += w * z;
      weights += w;
    }
    return o.defuzz == Defuzz::weighted_sum ? sum : sum / weights;
  }
  // Centroid on fuzzylite's cell midpoints, only where a fired term lives:
  // each fired term is folded into mu over its own support (elsewhere it
  // adds an exact zero), then the sums run over the cells in order.
  if (!std::isfinite(o.min + o.max)) return std::numeric_limits<double>::quiet_NaN();
  const int resolution = o.resolution;
  const double dx = (o.max - o.min) / resolution, per_cell = 1.0 / dx;
  // Cells that may hold [lo, hi], one cell wider on each side (the rounding
  // of the index arithmetic cannot move a boundary by a whole cell).
  // The index is clamped as a double before it becomes an int: a support
  // far outside the range must not overflow the cast.
  const auto cell_of = [&](double v) {
    return static_cast<int>(std::clamp((v - o.min) * per_cell - 0.5, -2.0, static_cast<double>(resolution) + 2.0));
  };
  const auto cell_range = [&](double lo, double hi, int& first, int& last) {
    first = 0;
    last = resolution - 1;
    if (lo > o.min) first = std::max(first, cell_of(lo) - 1);
    if (hi < o.max) last = std::min(last, cell_of(hi) + 2);
  };
  double lo = kInf, hi = -kInf;
  for (std::int32_t k = 0; k < count; ++k) {
    const Term& t = output_terms_[static_cast<std::size_t>(terms[k])];
    lo = std::min(lo, t.support_lo);
    hi = std::max(hi, t.support_hi);
  }
  int first = 0, last = 0;
  cell_range(lo, hi, first, last);
  if (first > last) return std::numeric_limits<double>::quiet_NaN();  // 0/0, as fuzzylite
  double* mu = ws.mu.data();
  std::fill(mu + first, mu + last + 1, 0.0);
  const auto agg = static_cast<std::uint8_t>(o.aggregation);
  for (std::int32_t k = 0; k < count; ++k) {
    const Term& t = output_terms_[static_cast<std::size_t>(terms[k])];
    int f = 0, l = 0;
    cell_range(t.support_lo, t.support_hi, f, l);
    f = std::max(f, first);
    l = std::min(l, last);
    if (f > l) continue;  // outside the range: it adds nothing
    const double degree = degrees[k];
    const std::uint8_t impl = implications[k];
    const double* x = cells_.data() + o.first_cell;
    // The common Mamdani case (min implication, max aggregation) in a loop
    // of its own: the same operations, without a dispatch per cell.
    if (impl == 1 && agg == 3 && t.kind == TermKind::triangle && t.finite) {
      // Split the cells into the runs where membership()'s comparisons all
      // come out plainly (clear of the vertices by more than the tolerance:
      // one formula, a tight loop) and the few cells near a vertex, which go
      // through membership() itself. The predicates are monotone in i.
      const double a = t.a, b = t.b, c = t.c, h = t.height, eps = macheps_;
      const auto first_true = [&](int guess, auto pred) {
        int i = std::clamp(guess, f, l + 1);
        while (i > f && pred(i - 1)) --i;
        while (i <= l && !pred(i)) ++i;
        return i;
      };
      const auto index_of = cell_of;
      const int A = first_true(index_of(a + eps), [&](int i) { return x[i] - a >= eps; });
      const int B = first_true(index_of(b - eps), [&](int i) { return !(b - x[i] >= eps); });
      const int C = first_true(index_of(b + eps), [&](int i) { return x[i] - b >= eps; });
      const int D = first_true(index_of(c - eps), [&](int i) { return !(c - x[i] >= eps); });
      const auto slow = [&](int from, int to) {
        for (int i = from; i <= to; ++i) {
          const double m = fast_membership(t, x[i]);
          const double v = m < degree ? m : degree;
          mu[i] = mu[i] > v ? mu[i] : v;
        }
      };
      slow(f, A - 1);
      // Multiplying by the slope instead of dividing by the width, as
      // fuzzylite does, changes the last bit at most: no comparison follows
      // on an output cell but the clip at the degree, where both sides are
      // equal to within that bit.
      const double rise = h / (b - a), fall = h / (c - b);
      for (int i = A; i < B; ++i) {
        const double m = (x[i] - a) * rise;
        const double v = m < degree ? m : degree;
        mu[i] = mu[i] > v ? mu[i] : v;
      }
      slow(std::max(A, B), C - 1);
      for (int i = C; i < D; ++i) {
        const double m = (c - x[i]) * fall;
        const double v = m < degree ? m : degree;
        mu[i] = mu[i] > v ? mu[i] : v;
      }
      slow(std::max(C, D), l);
    } else if (impl == 1 && agg == 3) {
      for (int i = f; i <= l; ++i) {
        const double m = fast_membership(t, x[i]);
        const double v = m < degree ? m : degree;
        mu[i] = mu[i] > v ? mu[i] : v;
      }
    } else {
      for (int i = f; i <= l; ++i) mu[i] = norm_compute(agg, mu[i], norm_compute(impl, fast_membership(t, x[i]), degree));
    }
  }
  // fuzzylite adds the cells one by one; here the two sums run in four
  // interleaved parts, so the additions do not wait on each other. The last
  // bits may differ (by about 1e-16 of the result).
  const double* x = cells_.data() + o.first_cell;
  double area[4] = {0.0, 0.0, 0.0, 0.0}, moment[4] = {0.0, 0.0, 0.0, 0.0};
  int i = first;
  for (; i + 3 <= last; i += 4)
    for (int j = 0; j < 4; ++j) {
      moment[j] += mu[i + j] * x[i + j];
      area[j] += mu[i + j];
    }
  for (; i <= last; ++i) {
    moment[0] += mu[i] * x[i];
    area[0] += mu[i];
  }
  return ((moment[0] + moment[1]) + (moment[2] + moment[3])) / ((area[0] + area[1]) + (area[2] + area[3]));
}

void CompiledFuzzy::evaluate(std::span<const double> in, std::span<double> out, Workspace& ws) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    const Input& v = inputs_[i];
    double x = in[i];
    if (std::isnan(x)) {
      for (double& y : out) y = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    if (v.lock) x = x > v.max ? v.max : x < v.min ? v.min : x;  // Op::bound
    ws.inputs[i] = x;
    for (std::int32_t k = v.first_term; k < v.first_term + v.term_count; ++k)
      ws.membership[static_cast<std::size_t>(k)] = fast_membership(input_terms_[static_cast<std::size_t>(k)], x);
  }
  std::fill(ws.fired_count.begin(), ws.fired_count.end(), 0);
  std::copy(all_rules_.begin(), all_rules_.end(), ws.candidates.begin());
  for (std::size_t k = 0; k < input_terms_.size(); ++k) {
    // No branch: the mask is all ones when the membership is <= 0.
    const std::uint64_t out_mask = -static_cast<std::uint64_t>(ws.membership[k] <= 0.0);
    const std::uint64_t* ruled_out = ruled_out_by_term_.data() + k * rule_words_;
    for (std::size_t w = 0; w < rule_words_; ++w) ws.candidates[w] &= ~(ruled_out[w] & out_mask);
  }
  // The candidates in rule order, as fuzzylite visits them.
  for (std::size_t w = 0; w < rule_words_; ++w)
    for (std::uint64_t bits = ws.candidates[w]; bits != 0; bits &= bits - 1)
      fire(rules_[w * 64 + static_cast<std::size_t>(std::countr_zero(bits))], ws);
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const Output& v = outputs_[o];
    double y = ws.fired_count[o] == 0 ? v.default_value : defuzzify(v, o, ws);
    if (v.lock) y = y > v.max ? v.max : y < v.min ? v.min : y;
    out[o] = y;
  }
}

// One rule: its antecedent, and its conclusions when it fires.
void CompiledFuzzy::fire(const Rule& r, Workspace& ws) const {
  const Compare op{macheps_};
  std::size_t top = 0;
  for (std::int32_t k = r.first_op; k < r.first_op + r.op_count; ++k) {
    const std::int32_t code = program_[static_cast<std::size_t>(k)];
    if (code >= 0) {
      ws.stack[top++] = ws.membership[static_cast<std::size_t>(code)];
    } else {
      const double b = ws.stack[--top], a = ws.stack[top - 1];
      ws.stack[top - 1] = norm_compute(static_cast<std::uint8_t>(code == kAnd ? r.conjunction : r.disjunction), a, b);
    }
  }
  const double degree = r.weight * ws.stack[0];
  if (!op.gt(degree, 0.0)) return;  // General activation fires only degrees > 0 (within tolerance)
  for (std::int32_t k = r.first_conclusion; k < r.first_conclusion + r.conclusion_count; ++k) {
    const Conclusion& c = conclusions_[static_cast<std::size_t>(k)];
    const std::size_t o = static_cast<std::size_t>(c.output);
    const auto impl = static_cast<std::uint8_t>(r.implication);
    const std::size_t base = o * max_fired_;
    // Under Maximum aggregation a term fired twice counts once, with the
    // larger degree: max(I(mu, d1), I(mu, d2)) = I(mu, max(d1, d2)) exactly
    // for I = min or product (rounding is monotone), for every mu >= 0,
    // and a negative I(mu, d) never beats the fold's starting 0.
    bool merged = false;
    if (outputs_[o].aggregation == Norm::maximum && outputs_[o].defuzz == Defuzz::centroid) {
      for (std::int32_t j = 0; j < ws.fired_count[o]; ++j) {
        const std::size_t slot = base + static_cast<std::size_t>(j);
        if (ws.fired_term[slot] == c.term && ws.fired_implication[slot] == impl) {
          ws.fired_degree[slot] = std::max(ws.fired_degree[slot], degree);
          merged = true;
          break;
        }
      }
    }
    if (merged) continue;
    const std::size_t slot = base + static_cast<std::size_t>(ws.fired_count[o]++);
    ws.fired_term[slot] = c.term;
    ws.fired_degree[slot] = degree;
    ws.fired_implication[slot] = impl;
  }
}

double CompiledFuzzy::evaluate(double x, Workspace& ws) const {
  double y = 0.0;
  evaluate(std::span<const double>(&x, 1), std::span<double>(&y, 1), ws);
  return y;
}

}  // namespace sptune
