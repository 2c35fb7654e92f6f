#include "lib/fuzzy/fuzzy_tuning.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "lib/config/input_error.hpp"

namespace sptune {
namespace {

fl::Variable* find_variable(fl::Engine& e, const std::string& name) {
  if (e.hasInputVariable(name)) return e.getInputVariable(name);
  if (e.hasOutputVariable(name)) return e.getOutputVariable(name);
  return nullptr;
}

// The vertices of the terms whose breakpoints can move.
std::vector<double*> vertices_of(fl::Term* t, std::vector<double>& storage) {
  storage.clear();
  if (auto* tri = dynamic_cast<fl::Triangle*>(t)) {
    storage = {tri->getVertexA(), tri->getVertexB(), tri->getVertexC()};
  } else if (auto* tr = dynamic_cast<fl::Trapezoid*>(t)) {
    storage = {tr->getVertexA(), tr->getVertexB(), tr->getVertexC(), tr->getVertexD()};
  }
  std::vector<double*> out;
  for (double& v : storage) out.push_back(&v);
  return out;
}

void set_vertices(fl::Term* t, const std::vector<double>& v) {
  if (auto* tri = dynamic_cast<fl::Triangle*>(t)) {
    tri->setVertexA(v[0]);
    tri->setVertexB(v[1]);
    tri->setVertexC(v[2]);
  } else if (auto* tr = dynamic_cast<fl::Trapezoid*>(t)) {
    tr->setVertexA(v[0]);
    tr->setVertexB(v[1]);
    tr->setVertexC(v[2]);
    tr->setVertexD(v[3]);
  }
}

// Mirror image of x about the middle of [lo, hi].
double mirror(double x, double lo, double hi) { return lo + hi - x; }

}  // namespace

FuzzyBreakpoints::FuzzyBreakpoints(const FuzzySystem& system, const std::string& variable, bool symmetric,
                                   const std::string& where)
    : variable_(variable), symmetric_(symmetric) {
  auto engine = system.clone_engine();
  fl::Variable* v = find_variable(*engine, variable);
  if (!v) {
    std::string names;
    for (std::size_t i = 0; i < system.input_count(); ++i) names += (names.empty() ? "" : ", ") + system.input_name(i);
    for (std::size_t i = 0; i < system.output_count(); ++i) names += ", " + system.output_name(i);
    throw InputError(where, "the fuzzy system has no variable \"" + variable + "\" (variables: " + names + ")");
  }
  // The universe as written (a .fis centroid output's held range is wider
  // by half a sampling step): vertices at its ends stay.
  output_ = !engine->hasInputVariable(variable);
  auto variable_at = [&](std::size_t i) -> const fl::Variable* {
    if (output_) return engine->getOutputVariable(i);
    return engine->getInputVariable(i);
  };
  while (variable_at(index_) != v) ++index_;
  const FuzzyRange u = universe(*v);
  lo_ = u.min;
  hi_ = u.max;
  std::vector<double> storage, all;
  for (fl::Term* t : v->terms())
    for (double* x : vertices_of(t, storage)) {
      all.push_back(*x);
      if (*x > lo_ && *x < hi_) moving_.push_back(*x);
    }
  std::sort(moving_.begin(), moving_.end());
  moving_.erase(std::unique(moving_.begin(), moving_.end()), moving_.end());
  if (moving_.empty())
    throw InputError(where, "variable \"" + variable + "\" has no Triangle/Trapezoid vertex inside its range to move");
  if (symmetric_) {
    // Every vertex, the fixed ones too, must have its mirror image: then the
    // mirrored search keeps the whole variable symmetric.
    const double mid = 0.5 * (lo_ + hi_), tol = 1e-12 * (hi_ - lo_);
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size(); ++i)
      if (!(std::abs(mirror(all[i], lo_, hi_) - all[all.size() - 1 - i]) <= tol))
        throw InputError(where, "variable \"" + variable + "\" is not symmetric about " + std::to_string(mid) +
                                    " (vertex " + std::to_string(all[i]) + " has no mirror image)");
    // The upper half, from the middle (exclusive) to the end: gaps between
    // mid, the upper vertices, and hi.
    const std::size_t upper = static_cast<std::size_t>(
        std::count_if(moving_.begin(), moving_.end(), [&](double x) { return x > mid + tol; }));
    weight_count_ = upper + 1;
  } else {
    weight_count_ = moving_.size() + 1;
  }
}

std::vector<double> FuzzyBreakpoints::weights() const {
  std::vector<double> points;
  double start = lo_;
  if (symmetric_) {
    start = 0.5 * (lo_ + hi_);
    for (double x : moving_)
      if (x > start + 1e-12 * (hi_ - lo_)) points.push_back(x);
  } else {
    points = moving_;
  }
  points.push_back(hi_);
  std::vector<double> w;
  double previous = start;
  for (double x : points) {
    w.push_back((x - previous) / (hi_ - start));
    previous = x;
  }
  return w;
}

std::vector<double> FuzzyBreakpoints::positions(std::span<const double> weights) const {
  if (weights.size() != weight_count_) throw std::invalid_argument("FuzzyBreakpoints::apply: wrong number of weights");
  // New positions of the moving vertices, in moving_ order.
  std::vector<double> moved(moving_.size());
  double total = 0.0;
  for (double w : weights) total += w;
  if (symmetric_) {
    const double mid = 0.5 * (lo_ + hi_), tol = 1e-12 * (hi_ - lo_);
    std::vector<double> upper;
    double acc = 0.0;
    for (std::size_t j = 0; j + 1 < weights.size(); ++j) {
      acc += weights[j];
      upper.push_back(mid + (hi_ - mid) * acc / total);
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < moving_.size(); ++i) {
      if (moving_[i] > mid + tol) moved[i] = upper[k++];
      else if (moving_[i] >= mid - tol) moved[i] = mid;
    }
    for (std::size_t i = 0; i < moving_.size(); ++i)
      if (moving_[i] < mid - tol) moved[i] = mirror(moved[moving_.size() - 1 - i], lo_, hi_);
  } else {
    double acc = 0.0;
    for (std::size_t j = 0; j < moving_.size(); ++j) {
      acc += weights[j];
      moved[j] = lo_ + (hi_ - lo_) * acc / total;
    }
  }
  return moved;
}

void FuzzyBreakpoints::apply(CompiledFuzzy& compiled, std::span<const double> weights) const {
  compiled.move_vertices(output_, index_, moving_, positions(weights));
}

FuzzySystem FuzzyBreakpoints::apply(const FuzzySystem& system, std::span<const double> weights) const {
  const std::vector<double> moved = positions(weights);
  auto engine = system.clone_engine();
  fl::Variable* v = find_variable(*engine, variable_);
  std::vector<double> storage;
  for (fl::Term* t : v->terms()) {
    vertices_of(t, storage);
    if (storage.empty()) continue;
    for (double& x : storage) {
      const auto it = std::lower_bound(moving_.begin(), moving_.end(), x);
      if (it != moving_.end() && *it == x) x = moved[static_cast<std::size_t>(it - moving_.begin())];
    }
    set_vertices(t, storage);
  }
  return FuzzySystem::from_engine(std::move(engine), system.origin());
}

FuzzyRuleConclusions::FuzzyRuleConclusions(const FuzzySystem& system, const std::string& where) {
  const fl::Engine& e = system.engine();
  for (const fl::RuleBlock* b : e.ruleBlocks())
    for (const fl::Rule* r : b->rules())
      for (const fl::Proposition* p : r->getConsequent()->conclusions()) {
        const auto* v = static_cast<const fl::OutputVariable*>(p->variable);
        term_counts_.push_back(v->numberOfTerms());
        std::size_t index = 0;
        while (v->getTerm(index) != p->term) ++index;
        indices_.push_back(static_cast<double>(index));
      }
  if (term_counts_.empty()) throw InputError(where, "the fuzzy system has no rule conclusions to search");
}

void FuzzyRuleConclusions::apply(CompiledFuzzy& compiled, std::span<const double> indices) const {
  if (indices.size() != term_counts_.size() || compiled.conclusion_count() != term_counts_.size())
    throw std::invalid_argument("FuzzyRuleConclusions::apply: wrong number of indices");
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const auto n = static_cast<long>(term_counts_[k]);
    compiled.set_conclusion_term(k, static_cast<std::size_t>(std::clamp(std::lround(indices[k]), 0L, n - 1)));
  }
}

FuzzySystem FuzzyRuleConclusions::apply(const FuzzySystem& system, std::span<const double> indices) const {
  if (indices.size() != term_counts_.size()) throw std::invalid_argument("FuzzyRuleConclusions::apply: wrong number of indices");
  auto engine = system.clone_engine();
  std::size_t k = 0;
  for (fl::RuleBlock* b : engine->ruleBlocks()) {
    for (std::size_t r = 0; r < b->numberOfRules(); ++r) {
      fl::Rule* rule = b->getRule(r);
      std::string antecedent = rule->getAntecedent()->getText();
      while (!antecedent.empty() && antecedent.back() == ' ') antecedent.pop_back();
      std::ostringstream text;
      text << fl::Rule::ifKeyword() << " " << antecedent << " " << fl::Rule::thenKeyword();
      bool first = true;
      for (const fl::Proposition* p : rule->getConsequent()->conclusions()) {
        const auto* v = static_cast<const fl::OutputVariable*>(p->variable);
        const auto n = static_cast<long>(v->numberOfTerms());
        const long index = std::clamp(std::lround(indices[k++]), 0L, n - 1);
        text << (first ? " " : " and ") << v->getName() << " " << fl::Rule::isKeyword() << " "
             << v->getTerm(static_cast<std::size_t>(index))->getName();
        first = false;
      }
      if (rule->getWeight() != 1.0)
        text << " " << fl::Rule::withKeyword() << " " << std::setprecision(17) << rule->getWeight();
      rule->setText(text.str());
      try {
        rule->load(engine.get());
      } catch (const fl::Exception& e) {
        throw InputError(system.origin(), "rule \"" + text.str() + "\" does not load: " + e.what());
      }
    }
  }
  return FuzzySystem::from_engine(std::move(engine), system.origin());
}

}  // namespace sptune
