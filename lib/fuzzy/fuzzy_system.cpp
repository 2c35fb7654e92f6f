#include "lib/fuzzy/fuzzy_system.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <sstream>

#include "lib/config/input_error.hpp"
#include "lib/fuzzy/fuzzy_text_check.hpp"

namespace sptune {
namespace {

// fuzzylite keeps its settings (decimals, number format, logging) in
// globals. Every use of its importers and exporters holds this guard: it
// prints numbers with 17 significant digits (general format, so a written
// value reads back as the same double) and restores fuzzylite's settings
// when it goes out of scope, also on an exception.
class FuzzyliteSettings {
 public:
  FuzzyliteSettings() : lock_(mutex()) {
    static std::once_flag quiet;
    std::call_once(quiet, [] { fl::fuzzylite::setLogging(false); });  // it would print rule errors to stdout
    decimals_ = fl::fuzzylite::decimals();
    format_ = fl::fuzzylite::scalarFormat();
    fl::fuzzylite::setDecimals(17);
    fl::fuzzylite::setScalarFormat(std::ios_base::fmtflags(0));
  }
  ~FuzzyliteSettings() {
    fl::fuzzylite::setDecimals(decimals_);
    fl::fuzzylite::setScalarFormat(format_);
  }
  FuzzyliteSettings(const FuzzyliteSettings&) = delete;
  FuzzyliteSettings& operator=(const FuzzyliteSettings&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::unique_lock<std::mutex> lock_;
  int decimals_ = 3;
  std::ios_base::fmtflags format_{};
};

constexpr int kMatlabCentroidPoints = 101;
constexpr int kMaxCentroidResolution = 100000;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

bool has_hedges(const fl::Proposition* p) { return !p->hedges.empty(); }

// Visits the propositions of an antecedent expression tree.
template <class F>
void for_each_proposition(const fl::Expression* e, F&& f) {
  if (e == nullptr) return;
  if (e->type() == fl::Expression::Proposition) {
    f(static_cast<const fl::Proposition*>(e));
  } else {
    const auto* op = static_cast<const fl::Operator*>(e);
    for_each_proposition(op->left, f);
    for_each_proposition(op->right, f);
  }
}

template <class F>
void for_each_operator(const fl::Expression* e, F&& f) {
  if (e == nullptr || e->type() == fl::Expression::Proposition) return;
  const auto* op = static_cast<const fl::Operator*>(e);
  f(op);
  for_each_operator(op->left, f);
  for_each_operator(op->right, f);
}

bool is_one_of(const fl::Norm* n, std::initializer_list<const char*> names, bool allow_null) {
  if (n == nullptr) return allow_null;
  for (const char* name : names)
    if (n->className() == name) return true;
  return false;
}

bool is_membership_term(const fl::Term* t) {
  return dynamic_cast<const fl::Triangle*>(t) || dynamic_cast<const fl::Trapezoid*>(t) ||
         dynamic_cast<const fl::Gaussian*>(t);
}

// A term's parameters as the evaluator needs them: no NaN, vertices in
// order (shoulders may be infinite), a positive finite spread.
void check_term(const fl::Term* t, const std::string& where, const std::function<void(const std::string&)>& fail) {
  const std::string name = where + ", term \"" + t->getName() + "\"";
  std::vector<double> v;
  if (const auto* tri = dynamic_cast<const fl::Triangle*>(t)) {
    v = {tri->getVertexA(), tri->getVertexB(), tri->getVertexC()};
  } else if (const auto* tr = dynamic_cast<const fl::Trapezoid*>(t)) {
    v = {tr->getVertexA(), tr->getVertexB(), tr->getVertexC(), tr->getVertexD()};
  } else if (const auto* g = dynamic_cast<const fl::Gaussian*>(t)) {
    if (!std::isfinite(g->getMean()) || !(g->getStandardDeviation() > 0.0) ||
        !std::isfinite(g->getStandardDeviation()))
      fail(name + ": a Gaussian needs a finite mean and a finite standard deviation > 0");
  } else if (const auto* k = dynamic_cast<const fl::Constant*>(t)) {
    if (!std::isfinite(k->getValue())) fail(name + ": the constant must be finite");
  } else if (const auto* lin = dynamic_cast<const fl::Linear*>(t)) {
    for (double c : lin->coefficients())
      if (!std::isfinite(c)) fail(name + ": the coefficients must be finite");
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) fail(name + ": a vertex is NaN");
    if (i > 0 && !(v[i - 1] <= v[i])) fail(name + ": the vertices must be in increasing order");
  }
  if (!std::isfinite(t->getHeight()) || !(t->getHeight() >= 0.0)) fail(name + ": the height must be finite and >= 0");
}

// What the compiled evaluator supports; anything else is refused at load so
// a design never runs on a system it would evaluate differently.
void check_supported(const fl::Engine& e, const std::string& origin) {
  auto fail = [&](const std::string& what) { throw InputError(origin, what); };
  std::string status;
  if (!e.isReady(&status)) fail("fuzzy system is not complete: " + first_line(status));
  if (e.numberOfInputVariables() == 0 || e.numberOfOutputVariables() == 0 || e.numberOfRuleBlocks() == 0)
    fail("a fuzzy system needs at least one input, one output and one rule block");
  // Rules name variables: two of one name would be read as whichever
  // fuzzylite finds first.
  std::vector<std::string> names;
  for (const fl::InputVariable* v : e.inputVariables()) names.push_back(v->getName());
  for (const fl::OutputVariable* v : e.outputVariables()) names.push_back(v->getName());
  std::sort(names.begin(), names.end());
  for (std::size_t i = 1; i < names.size(); ++i)
    if (names[i] == names[i - 1]) fail("two variables are named \"" + names[i] + "\": variable names must be unique");
  for (const fl::InputVariable* v : e.inputVariables()) {
    if (!v->isEnabled()) fail("input \"" + v->getName() + "\" is disabled (not supported)");
    if (!(std::isfinite(v->getMinimum()) && std::isfinite(v->getMaximum()) && v->getMinimum() < v->getMaximum()))
      fail("input \"" + v->getName() + "\": range must be finite with min < max");
    if (v->numberOfTerms() == 0) fail("input \"" + v->getName() + "\" has no terms");
    for (const fl::Term* t : v->terms()) {
      if (!is_membership_term(t))
        fail("input \"" + v->getName() + "\", term \"" + t->getName() + "\": type " + t->className() +
             " is not supported on inputs (expected Triangle, Trapezoid or Gaussian)");
      check_term(t, "input \"" + v->getName() + "\"", fail);
    }
  }
  for (const fl::OutputVariable* v : e.outputVariables()) {
    const std::string name = "output \"" + v->getName() + "\"";
    if (!v->isEnabled()) fail(name + " is disabled (not supported)");
    if (!(std::isfinite(v->getMinimum()) && std::isfinite(v->getMaximum()) && v->getMinimum() < v->getMaximum()))
      fail(name + ": range must be finite with min < max");
    if (v->isLockPreviousValue()) fail(name + ": lock-previous is not supported (the evaluator keeps no state)");
    if (v->numberOfTerms() == 0) fail(name + " has no terms");
    const fl::Defuzzifier* d = v->getDefuzzifier();
    const std::string dname = d ? d->className() : "none";
    if (dname == "Centroid") {
      if (!is_one_of(v->getAggregation(), {"Maximum", "AlgebraicSum"}, false))
        fail(name + ": a centroid output needs Maximum or AlgebraicSum aggregation");
      const int resolution = static_cast<const fl::Centroid*>(d)->getResolution();
      if (resolution < 1 || resolution > kMaxCentroidResolution)
        fail(name + ": centroid resolution must be in [1, " + std::to_string(kMaxCentroidResolution) + "], got " +
             std::to_string(resolution));
      for (const fl::Term* t : v->terms())
        if (!is_membership_term(t))
          fail(name + ", term \"" + t->getName() + "\": a centroid output takes Triangle, Trapezoid or Gaussian terms");
    } else if (dname == "WeightedAverage" || dname == "WeightedSum") {
      const auto* w = static_cast<const fl::WeightedDefuzzifier*>(d);
      if (w->getType() == fl::WeightedDefuzzifier::Tsukamoto) fail(name + ": Tsukamoto defuzzification is not supported");
      for (const fl::Term* t : v->terms()) {
        if (!dynamic_cast<const fl::Constant*>(t) && !dynamic_cast<const fl::Linear*>(t))
          fail(name + ", term \"" + t->getName() + "\": a weighted (Takagi-Sugeno) output takes Constant or Linear terms");
        if (const auto* lin = dynamic_cast<const fl::Linear*>(t)) {
          const std::size_t n = e.numberOfInputVariables(), c = lin->coefficients().size();
          if (c != n && c != n + 1)
            fail(name + ", term \"" + t->getName() + "\": Linear takes " + std::to_string(n) + " or " +
                 std::to_string(n + 1) + " coefficients (one per input, then a constant), got " + std::to_string(c));
        }
      }
    } else {
      fail(name + ": defuzzifier " + dname + " is not supported (expected Centroid, WeightedAverage or WeightedSum)");
    }
    for (const fl::Term* t : v->terms()) check_term(t, name, fail);
  }
  for (const fl::RuleBlock* b : e.ruleBlocks()) {
    const std::string name = "rule block \"" + b->getName() + "\"";
    if (!b->isEnabled()) fail(name + " is disabled (not supported)");
    if (!is_one_of(b->getConjunction(), {"Minimum", "AlgebraicProduct"}, true))
      fail(name + ": conjunction must be Minimum or AlgebraicProduct");
    if (!is_one_of(b->getDisjunction(), {"Maximum", "AlgebraicSum"}, true))
      fail(name + ": disjunction must be Maximum or AlgebraicSum");
    if (!is_one_of(b->getImplication(), {"Minimum", "AlgebraicProduct"}, true))
      fail(name + ": implication must be Minimum or AlgebraicProduct");
    if (b->getActivation() && b->getActivation()->className() != "General")
      fail(name + ": activation " + b->getActivation()->className() + " is not supported (expected General)");
    for (const fl::Rule* r : b->rules()) {
      if (!r->isLoaded()) fail(name + ": rule \"" + r->getText() + "\" did not load");
      if (!r->isEnabled()) fail(name + ": rule \"" + r->getText() + "\" is disabled (not supported)");
      for_each_operator(r->getAntecedent()->getExpression(), [&](const fl::Operator* op) {
        const bool is_and = op->name == fl::Rule::andKeyword();
        if (is_and ? b->getConjunction() == nullptr : b->getDisjunction() == nullptr)
          fail(name + ": rule \"" + r->getText() + "\" uses \"" + op->name + "\" but the block has no " +
               (is_and ? "conjunction" : "disjunction"));
      });
      for_each_proposition(r->getAntecedent()->getExpression(), [&](const fl::Proposition* p) {
        if (has_hedges(p)) fail(name + ": rule \"" + r->getText() + "\" uses a hedge (not supported)");
        if (!dynamic_cast<const fl::InputVariable*>(p->variable))
          fail(name + ": rule \"" + r->getText() + "\" tests an output variable (not supported)");
      });
      for (const fl::Proposition* p : r->getConsequent()->conclusions()) {
        if (has_hedges(p)) fail(name + ": rule \"" + r->getText() + "\" uses a hedge (not supported)");
        const auto* out = dynamic_cast<const fl::OutputVariable*>(p->variable);
        if (!out) fail(name + ": rule \"" + r->getText() + "\" concludes on an input variable");
        if (out->getDefuzzifier()->className() == "Centroid" && b->getImplication() == nullptr)
          fail(name + ": a rule on a centroid output needs an implication (Minimum or AlgebraicProduct)");
      }
    }
  }
}

// MATLAB's meaning of a .fis output (see the header).
void apply_matlab_conventions(fl::Engine& e) {
  for (fl::OutputVariable* v : e.outputVariables()) {
    const double lo = v->getMinimum(), hi = v->getMaximum();
    v->setDefaultValue(0.5 * (lo + hi));
    v->setLockPreviousValue(false);
    if (auto* c = dynamic_cast<fl::Centroid*>(v->getDefuzzifier())) {
      c->setResolution(kMatlabCentroidPoints);
      const double h = (hi - lo) / (kMatlabCentroidPoints - 1);
      v->setRange(lo - 0.5 * h, hi + 0.5 * h);
    }
  }
}

// Rules are written as term indices; fuzzylite prints them with the decimals
// of every number ("1.00000000000000000"), which MATLAB reads but people do
// not: print whole numbers as integers.
std::string tidy_fis_rules(const std::string& fis) {
  std::istringstream in(fis);
  std::ostringstream out;
  bool rules = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') rules = line == "[Rules]";
    if (rules && !line.empty() && line[0] != '[') {
      std::string tidy, token;
      auto flush = [&] {
        if (token.empty()) return;
        const std::size_t dot = token.find('.');
        if (dot != std::string::npos && token.find_first_not_of('0', dot + 1) == std::string::npos)
          token.erase(dot);
        tidy += token;
        token.clear();
      };
      for (char ch : line) {
        if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-') {
          token += ch;
        } else {
          flush();
          tidy += ch;
        }
      }
      flush();
      // "1 , 2 (1) : 1" -> "1, 2 (1) : 1"
      std::string compact;
      for (std::size_t i = 0; i < tidy.size(); ++i) {
        if (tidy[i] == ' ' && i + 1 < tidy.size() && tidy[i + 1] == ',') continue;
        compact += tidy[i];
      }
      out << compact << '\n';
    } else {
      out << line << '\n';
    }
  }
  return out.str();
}

}  // namespace

FuzzyFormat fuzzy_format_of_path(const std::string& path) {
  auto ends_with = [&](const char* ext) {
    const std::string e(ext);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".fll")) return FuzzyFormat::fll;
  if (ends_with(".fis")) return FuzzyFormat::fis;
  throw InputError(path, "a fuzzy system file must end in .fis (MATLAB) or .fll (fuzzylite)");
}

FuzzySystem::FuzzySystem(std::unique_ptr<fl::Engine> engine, std::string origin)
    : engine_(std::move(engine)), origin_(std::move(origin)) {}

FuzzySystem::FuzzySystem(const FuzzySystem& other) : engine_(other.clone_engine()), origin_(other.origin_) {}
FuzzySystem& FuzzySystem::operator=(const FuzzySystem& other) {
  if (this != &other) {
    engine_ = other.clone_engine();
    origin_ = other.origin_;
  }
  return *this;
}
FuzzySystem::FuzzySystem(FuzzySystem&&) noexcept = default;
FuzzySystem& FuzzySystem::operator=(FuzzySystem&&) noexcept = default;
FuzzySystem::~FuzzySystem() = default;

FuzzySystem FuzzySystem::parse(std::string_view text, FuzzyFormat format, const std::string& origin) {
  if (format == FuzzyFormat::fis) {
    check_fis_text(text, origin);
  } else {
    check_fll_text(text, origin);
  }
  std::unique_ptr<fl::Engine> e;
  {
    // The .fis reader also passes rule weights through text printed with
    // fuzzylite's settings: with 17 digits they keep every digit.
    const FuzzyliteSettings settings;
    try {
      const std::string s(text);
      e.reset(format == FuzzyFormat::fis ? fl::FisImporter().fromString(s) : fl::FllImporter().fromString(s));
    } catch (const fl::Exception& ex) {
      throw InputError(origin, "fuzzylite cannot read it: " + first_line(ex.what()));
    } catch (const std::exception& ex) {
      throw InputError(origin, std::string("fuzzylite cannot read it: ") + ex.what());
    }
  }
  // fuzzylite's FLL reader drops a rule it cannot load with only a log line.
  for (const fl::RuleBlock* b : e->ruleBlocks())
    for (const fl::Rule* r : b->rules())
      if (!r->isLoaded()) {
        const std::size_t line = line_containing(text, r->getText());
        throw InputError(origin, (line ? "line " + std::to_string(line) + ": " : std::string()) + "rule \"" +
                                     r->getText() + "\" does not load");
      }
  if (format == FuzzyFormat::fis) apply_matlab_conventions(*e);
  return from_engine(std::move(e), origin);
}

FuzzySystem FuzzySystem::from_engine(std::unique_ptr<fl::Engine> engine, const std::string& origin) {
  if (!engine) throw InputError(origin, "no fuzzy system");
  check_supported(*engine, origin);
  return FuzzySystem(std::move(engine), origin);
}

std::unique_ptr<fl::Engine> FuzzySystem::clone_engine() const { return std::unique_ptr<fl::Engine>(engine_->clone()); }

std::string FuzzySystem::to_fll() const {
  const FuzzyliteSettings settings;
  return fl::FllExporter().toString(engine_.get()) + "\n";
}

std::string FuzzySystem::to_fis() const {
  std::unique_ptr<fl::Engine> e = clone_engine();
  for (fl::OutputVariable* v : e->outputVariables()) {
    const FuzzyRange r = universe(*v);  // back to the range MATLAB samples from end to end
    v->setRange(r.min, r.max);
  }
  std::string out;
  {
    const FuzzyliteSettings settings;
    try {
      out = fl::FisExporter().toString(e.get());
    } catch (const fl::Exception& ex) {
      throw InputError(origin_, "cannot be written as MATLAB .fis: " + first_line(ex.what()));
    }
  }
  // fuzzylite heads the file with a '#' comment; MATLAB's comment mark is '%'.
  if (!out.empty() && out[0] == '#') out[0] = '%';
  return tidy_fis_rules(out);
}

std::vector<std::string> FuzzySystem::fis_differences() const {
  std::vector<std::string> notes;
  for (const fl::InputVariable* v : engine_->inputVariables())
    if (v->isLockValueInRange())
      notes.push_back("input \"" + v->getName() + "\" is clamped to its range (lock-range); MATLAB does not clamp");
  for (const fl::OutputVariable* v : engine_->outputVariables()) {
    const std::string name = "output \"" + v->getName() + "\"";
    const auto* c = dynamic_cast<const fl::Centroid*>(v->getDefuzzifier());
    if (c && c->getResolution() != kMatlabCentroidPoints)
      notes.push_back(name + ": centroid over " + std::to_string(c->getResolution()) +
                      " cell midpoints; MATLAB samples 101 points from end to end");
    const FuzzyRange r = universe(*v);
    const double mid = 0.5 * (r.min + r.max);
    if (!(std::abs(v->getDefaultValue() - mid) <= 1e-12 * std::max(1.0, std::abs(mid))))
      notes.push_back(name + ": with no rule fired it gives " + number(v->getDefaultValue()) +
                      "; MATLAB gives the middle of the range");
    if (v->isLockValueInRange()) notes.push_back(name + " is clamped to its range (lock-range); MATLAB does not clamp");
  }
  // .fis has one set of operators, and rules that test each input once.
  const fl::RuleBlock* first = engine_->getRuleBlock(0);
  const auto name_of = [](const fl::Norm* n) { return n ? n->className() : std::string("none"); };
  for (const fl::RuleBlock* b : engine_->ruleBlocks()) {
    if (b != first && (name_of(b->getConjunction()) != name_of(first->getConjunction()) ||
                       name_of(b->getDisjunction()) != name_of(first->getDisjunction()) ||
                       name_of(b->getImplication()) != name_of(first->getImplication())))
      notes.push_back("rule block \"" + b->getName() + "\" has other operators than the first; .fis keeps the first's");
    for (const fl::Rule* r : b->rules()) {
      std::vector<const fl::Variable*> seen;
      for_each_proposition(r->getAntecedent()->getExpression(), [&](const fl::Proposition* p) {
        if (std::find(seen.begin(), seen.end(), p->variable) != seen.end())
          notes.push_back("rule \"" + r->getText() + "\" tests \"" + p->variable->getName() +
                          "\" twice; .fis keeps the first test");
        seen.push_back(p->variable);
      });
    }
  }
  return notes;
}

std::size_t FuzzySystem::input_count() const { return engine_->numberOfInputVariables(); }
std::size_t FuzzySystem::output_count() const { return engine_->numberOfOutputVariables(); }
std::string FuzzySystem::input_name(std::size_t i) const { return engine_->getInputVariable(i)->getName(); }
std::string FuzzySystem::output_name(std::size_t i) const { return engine_->getOutputVariable(i)->getName(); }
FuzzyRange FuzzySystem::input_range(std::size_t i) const {
  const auto* v = engine_->getInputVariable(i);
  return {v->getMinimum(), v->getMaximum()};
}
FuzzyRange FuzzySystem::output_range(std::size_t i) const { return universe(*engine_->getOutputVariable(i)); }
double FuzzySystem::output_default(std::size_t i) const { return engine_->getOutputVariable(i)->getDefaultValue(); }

FuzzyRange universe(const fl::Variable& v) {
  const auto* out = dynamic_cast<const fl::OutputVariable*>(&v);
  const auto* c = out ? dynamic_cast<const fl::Centroid*>(out->getDefuzzifier()) : nullptr;
  if (c && c->getResolution() == kMatlabCentroidPoints) {
    const double h = (v.getMaximum() - v.getMinimum()) / kMatlabCentroidPoints;
    return {v.getMinimum() + 0.5 * h, v.getMaximum() - 0.5 * h};
  }
  return {v.getMinimum(), v.getMaximum()};
}

FuzzyReference::FuzzyReference(const FuzzySystem& system) : engine_(system.clone_engine()) {}
FuzzyReference::~FuzzyReference() = default;

void FuzzyReference::process(std::span<const double> in, std::span<double> out) {
  for (std::size_t i = 0; i < in.size() && i < engine_->numberOfInputVariables(); ++i)
    engine_->getInputVariable(i)->setValue(in[i]);
  engine_->process();
  for (std::size_t i = 0; i < out.size() && i < engine_->numberOfOutputVariables(); ++i)
    out[i] = engine_->getOutputVariable(i)->getValue();
}

}  // namespace sptune
