#include "lib/fuzzy/fuzzy_text_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include <fl/Headers.h>

#include "lib/config/input_error.hpp"

namespace sptune {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

struct Line {
  std::size_t number;
  std::string_view text;  // trimmed, comment removed
};

// A name fuzzylite's rule parser reads back as one token.
bool is_plain_name(const std::string& name) {
  return !name.empty() &&
         std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

enum class Syntax { fis, fll };

// Comments exactly as fuzzylite's importers read them, so that both see the
// same lines: FIS drops what follows "#" or "//" and the lines that then
// start with "%" (a "%" further on is text); FLL drops what follows "#".
std::vector<Line> lines_of(std::string_view text, Syntax syntax) {
  std::vector<Line> out;
  std::size_t number = 0, start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view l = text.substr(start, end - start);
    ++number;
    if (const std::size_t c = l.find('#'); c != std::string_view::npos) l = l.substr(0, c);
    if (syntax == Syntax::fis)
      if (const std::size_t c = l.find("//"); c != std::string_view::npos) l = l.substr(0, c);
    l = trim(l);
    if (syntax == Syntax::fis && !l.empty() && l.front() == '%') l = {};
    if (!l.empty()) out.push_back({number, l});
    if (end == text.size()) break;
    start = end + 1;
  }
  return out;
}

[[noreturn]] void fail(const std::string& origin, std::size_t line, const std::string& what) {
  throw InputError(origin, "line " + std::to_string(line) + ": " + what);
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool parse_number(const std::string& w, double& v) {
  std::istringstream in(w);
  in >> v;
  return !in.fail() && in.eof();
}

// A whole number in [lo, hi] (tested as a double before any cast).
bool parse_count(const std::string& w, double lo, double hi, int& out) {
  double v = 0;
  if (!parse_number(w, v) || !(v >= lo && v <= hi) || v != std::floor(v)) return false;
  out = static_cast<int>(v);
  return true;
}

constexpr double kMaxCount = 100000;  // variables, terms, indices: far beyond any real system

// --- .fis ---------------------------------------------------------------

// MATLAB membership function types sptune evaluates, with their parameter
// counts (0: the count depends on the system, as for linear).
const std::map<std::string, int>& fis_term_types() {
  static const std::map<std::string, int> t = {{"trimf", 3}, {"trapmf", 4}, {"gaussmf", 2}, {"constant", 1},
                                               {"linear", 0}};
  return t;
}

std::string fis_type_list() {
  std::string s;
  for (const auto& [name, count] : fis_term_types()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

std::string unquote(std::string_view v) {
  v = trim(v);
  if (v.size() >= 2 && v.front() == '\'' && v.back() == '\'') v = v.substr(1, v.size() - 2);
  return std::string(v);
}

// fuzzylite's own translation of the [System] method names (MATLAB's or its
// class names). Its importer builds the norms before it meets an unknown one
// and then throws without freeing them, so the names are checked first.
class FisMethodNames : public fl::FisImporter {
 public:
  // "" when `value` names a method fuzzylite has; else what is wrong.
  std::string problem(const std::string& key, const std::string& value) const {
    if (value.empty()) return "";
    fl::FactoryManager& f = *fl::FactoryManager::instance();
    bool known = true;
    if (key == "AndMethod" || key == "ImpMethod") known = f.tnorm()->hasConstructor(translateTNorm(value));
    else if (key == "OrMethod" || key == "AggMethod") known = f.snorm()->hasConstructor(translateSNorm(value));
    else if (key == "DefuzzMethod") known = f.defuzzifier()->hasConstructor(translateDefuzzifier(value));
    return known ? "" : "unknown " + key + " '" + value + "'";
  }
};

}  // namespace

std::size_t line_containing(std::string_view text, std::string_view needle) {
  const std::size_t pos = text.find(needle);
  if (needle.empty() || pos == std::string_view::npos) return 0;
  return static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1;
}

void check_fis_text(std::string_view text, const std::string& origin) {
  struct Variable {
    std::size_t terms = 0;
  };
  std::optional<int> num_inputs, num_outputs;
  std::map<int, Variable> inputs, outputs;
  std::string section;
  int section_index = 0;
  std::vector<Line> rules;
  bool seen_system = false;
  for (const Line& line : lines_of(text, Syntax::fis)) {
    const std::string_view l = line.text;
    if (l.front() == '[') {
      if (l.back() != ']') fail(origin, line.number, "expected a section header like [System], got \"" + std::string(l) + "\"");
      section = std::string(l.substr(1, l.size() - 2));
      section_index = 0;
      if (section == "System") {
        seen_system = true;
      } else if (section.rfind("Input", 0) == 0 || section.rfind("Output", 0) == 0) {
        const bool is_input = section.rfind("Input", 0) == 0;
        const std::string number = section.substr(is_input ? 5 : 6);
        if (!parse_count(number, 1, kMaxCount, section_index))
          fail(origin, line.number, "expected [InputN] or [OutputN] with N >= 1, got [" + section + "]");
        auto& vars = is_input ? inputs : outputs;
        if (vars.count(section_index)) fail(origin, line.number, "[" + section + "] appears twice");
        vars[section_index];
        section = is_input ? "Input" : "Output";
      } else if (section != "Rules") {
        fail(origin, line.number, "unknown section [" + section + "] (expected [System], [InputN], [OutputN] or [Rules])");
      }
      continue;
    }
    if (section == "Rules") {
      rules.push_back(line);
      continue;
    }
    const std::size_t eq = l.find('=');
    if (eq == std::string_view::npos) fail(origin, line.number, "expected key=value, got \"" + std::string(l) + "\"");
    const std::string key(trim(l.substr(0, eq)));
    const std::string_view value = trim(l.substr(eq + 1));
    if (section.empty()) fail(origin, line.number, "\"" + key + "\" before the first section ([System] expected)");
    if (section == "System") {
      static const std::set<std::string> system_keys = {"Name",      "Type",      "Version",   "NumInputs",
                                                        "NumOutputs", "NumRules", "AndMethod", "OrMethod",
                                                        "ImpMethod", "AggMethod", "DefuzzMethod"};
      if (!system_keys.count(key)) fail(origin, line.number, "unknown key \"" + key + "\" in [System]");
      if (const std::string wrong = FisMethodNames().problem(key, unquote(value)); !wrong.empty())
        fail(origin, line.number, wrong + " (MATLAB's names: min, prod, max, probor, sum, centroid, bisector, mom, lom, "
                                          "som, wtaver, wtsum)");
      if (key == "NumInputs" || key == "NumOutputs") {
        int v = 0;
        if (!parse_count(std::string(value), 1, kMaxCount, v))
          fail(origin, line.number, key + " must be a positive integer, got \"" + std::string(value) + "\"");
        (key == "NumInputs" ? num_inputs : num_outputs) = v;
      }
      continue;
    }
    if (key == "Name" && !is_plain_name(unquote(value)))
      fail(origin, line.number, "variable name " + std::string(value) +
                                    " must be letters, digits and _ (as fuzzylite reads it in the rules)");
    if (key.rfind("MF", 0) == 0) {
      // MFk='name':'type',[p1 p2 ...]
      const std::size_t colon = value.find(':');
      const std::size_t comma = value.find(',', colon == std::string_view::npos ? 0 : colon);
      const std::size_t open = value.find('['), close = value.rfind(']');
      if (colon == std::string_view::npos || comma == std::string_view::npos || open == std::string_view::npos ||
          close == std::string_view::npos || close < open)
        fail(origin, line.number, "expected MFk='name':'type',[parameters], got \"" + std::string(l) + "\"");
      // fuzzylite writes each FIS rule as "if <var> is <term> ..." and parses that text:
      // a term name it cannot read back there makes it fail (and leak) mid-rule.
      const std::string name = unquote(value.substr(0, colon));
      if (!is_plain_name(name))
        fail(origin, line.number, "membership function name '" + name +
                                      "' must be letters, digits and _ (as fuzzylite reads it in the rules)");
      const std::string type = unquote(value.substr(colon + 1, comma - colon - 1));
      const auto it = fis_term_types().find(type);
      if (it == fis_term_types().end())
        fail(origin, line.number, "unknown or unsupported membership function type '" + type + "' (expected one of " +
                                      fis_type_list() + ")");
      const auto params = words(value.substr(open + 1, close - open - 1));
      for (const auto& p : params) {
        double v = 0;
        if (!parse_number(p, v)) fail(origin, line.number, "parameter \"" + p + "\" of " + key + " is not a number");
      }
      int expected = it->second;
      if (type == "linear") {
        if (!num_inputs) fail(origin, line.number, "a linear term needs NumInputs in [System] first");
        expected = *num_inputs + 1;
      }
      if (static_cast<int>(params.size()) != expected)
        fail(origin, line.number, "'" + type + "' takes " + std::to_string(expected) + " parameters, got " +
                                      std::to_string(params.size()));
      (section == "Input" ? inputs : outputs)[section_index].terms += 1;
    }
  }
  if (!seen_system) throw InputError(origin, "no [System] section: not a MATLAB .fis file");
  if (!num_inputs || !num_outputs) throw InputError(origin, "[System] must give NumInputs and NumOutputs");
  auto check_count = [&](const std::map<int, Variable>& vars, int expected, const char* what) {
    for (int i = 1; i <= expected; ++i)
      if (!vars.count(i))
        throw InputError(origin, "NumInputs/NumOutputs says " + std::to_string(expected) + " " + what +
                                     " but [" + (std::string(what) == "inputs" ? "Input" : "Output") +
                                     std::to_string(i) + "] is missing");
    if (static_cast<int>(vars.size()) != expected)
      throw InputError(origin, "more " + std::string(what) + " sections than the " + std::to_string(expected) +
                                   " [System] declares");
  };
  check_count(inputs, *num_inputs, "inputs");
  check_count(outputs, *num_outputs, "outputs");
  for (const Line& rule : rules) {
    // a1 a2 ..., c1 c2 ... (w) : connective
    const std::string_view r = rule.text;
    const std::size_t comma = r.find(','), open = r.find('('), close = r.find(')'), colon = r.find(':');
    if (comma == std::string_view::npos || open == std::string_view::npos || close == std::string_view::npos ||
        colon == std::string_view::npos || !(comma < open && open < close && close < colon))
      fail(origin, rule.number, "expected a rule \"a1 ... an, c1 ... cm (weight) : 1|2\", got \"" + std::string(r) + "\"");
    const auto ante = words(r.substr(0, comma));
    const auto cons = words(r.substr(comma + 1, open - comma - 1));
    if (static_cast<int>(ante.size()) != *num_inputs)
      fail(origin, rule.number, "rule has " + std::to_string(ante.size()) + " input indices, expected NumInputs = " +
                                    std::to_string(*num_inputs));
    if (static_cast<int>(cons.size()) != *num_outputs)
      fail(origin, rule.number, "rule has " + std::to_string(cons.size()) + " output indices, expected NumOutputs = " +
                                    std::to_string(*num_outputs));
    auto check_index = [&](const std::string& w, const Variable& v, const std::string& what) {
      double x = 0;
      if (!parse_number(w, x) || x != std::floor(x))
        fail(origin, rule.number, what + ": expected a term index, got \"" + w + "\"");
      if (x < 0)
        fail(origin, rule.number, what + ": negated terms (NOT, index " + w + ") are not supported");
      if (x > static_cast<double>(v.terms))
        fail(origin, rule.number, what + ": term index " + w + " but the variable has " + std::to_string(v.terms) +
                                      " terms (expected 0 to " + std::to_string(v.terms) + ")");
    };
    for (std::size_t i = 0; i < ante.size(); ++i)
      check_index(ante[i], inputs[static_cast<int>(i) + 1], "input " + std::to_string(i + 1));
    for (std::size_t i = 0; i < cons.size(); ++i)
      check_index(cons[i], outputs[static_cast<int>(i) + 1], "output " + std::to_string(i + 1));
    double w = 0;
    if (!parse_number(std::string(trim(r.substr(open + 1, close - open - 1))), w) || !(w >= 0 && w <= 1))
      fail(origin, rule.number, "rule weight must be a number in [0, 1]");
    const std::string conn(trim(r.substr(colon + 1)));
    if (conn != "1" && conn != "2") fail(origin, rule.number, "rule connective must be 1 (and) or 2 (or), got \"" + conn + "\"");
  }
}

// --- FLL ----------------------------------------------------------------

namespace {

// fuzzylite term classes sptune evaluates, with their parameter counts (an
// optional trailing height is allowed; 0: as many as the inputs + 1).
const std::map<std::string, int>& fll_term_types() {
  static const std::map<std::string, int> t = {
      {"Triangle", 3}, {"Trapezoid", 4}, {"Gaussian", 2}, {"Constant", 1}, {"Linear", 0}};  // Constant, Linear: no height
  return t;
}

}  // namespace

namespace {

// The norms, activation and defuzzifier an FLL file names, checked against
// fuzzylite's factories: its importer, like the .fis one, leaks what it built
// when a later name or parameter is wrong. "" when fine.
std::string fll_method_problem(const std::string& key, const std::string& value) {
  fl::FactoryManager& f = *fl::FactoryManager::instance();
  const auto w = words(value);
  if (w.empty() || w[0] == "none") return "";
  bool known = true;
  if (key == "conjunction" || key == "implication") known = f.tnorm()->hasConstructor(w[0]);
  else if (key == "disjunction" || key == "aggregation") known = f.snorm()->hasConstructor(w[0]);
  else if (key == "activation") known = f.activation()->hasConstructor(w[0]);
  else if (key == "defuzzifier") known = f.defuzzifier()->hasConstructor(w[0]);
  else return "";
  if (!known) return "unknown " + key + " \"" + w[0] + "\"";
  const bool norm = key != "activation" && key != "defuzzifier";
  double v = 0;
  if (norm && w.size() > 1) return key + " takes a name only, got \"" + value + "\"";
  if (key == "defuzzifier" && w.size() > 1 &&
      (w.size() > 2 || !(parse_number(w[1], v) || w[1] == "Automatic" || w[1] == "TakagiSugeno" || w[1] == "Tsukamoto")))
    return "defuzzifier takes a name and a resolution or a type, got \"" + value + "\"";
  if (key == "activation")
    for (std::size_t i = 1; i < w.size(); ++i)
      if (!parse_number(w[i], v)) return "parameter \"" + w[i] + "\" of the activation is not a number";
  return "";
}

}  // namespace

void check_fll_text(std::string_view text, const std::string& origin) {
  struct Variable {
    bool input = true;
    std::vector<std::string> terms;
  };
  std::map<std::string, Variable> vars;
  std::string current;  // the variable whose terms follow
  std::size_t input_count = 0;
  bool seen_engine = false;
  std::vector<Line> rules;
  std::vector<std::pair<std::size_t, std::size_t>> linear_terms;  // line, coefficients
  for (const Line& line : lines_of(text, Syntax::fll)) {
    const std::string_view l = line.text;
    const std::size_t colon = l.find(':');
    if (colon == std::string_view::npos)
      fail(origin, line.number, "expected \"key: value\", got \"" + std::string(l) + "\"");
    const std::string key(trim(l.substr(0, colon)));
    const std::string value(trim(l.substr(colon + 1)));
    if (const std::string wrong = fll_method_problem(key, value); !wrong.empty()) fail(origin, line.number, wrong);
    if (key == "Engine") {
      seen_engine = true;
    } else if (key == "InputVariable" || key == "OutputVariable") {
      if (value.empty()) fail(origin, line.number, key + " needs a name");
      if (vars.count(value)) fail(origin, line.number, "variable \"" + value + "\" is defined twice");
      vars[value].input = key == "InputVariable";
      if (key == "InputVariable") ++input_count;
      current = value;
    } else if (key == "RuleBlock") {
      current.clear();
    } else if (key == "term") {
      if (current.empty()) fail(origin, line.number, "a term outside an InputVariable or OutputVariable");
      const auto w = words(value);
      if (w.size() < 2) fail(origin, line.number, "expected \"term: name Type parameters\"");
      const auto it = fll_term_types().find(w[1]);
      if (it == fll_term_types().end()) {
        std::string list;
        for (const auto& [name, n] : fll_term_types()) list += (list.empty() ? "" : ", ") + name;
        fail(origin, line.number, "unknown or unsupported term type \"" + w[1] + "\" (expected one of " + list + ")");
      }
      const std::size_t given = w.size() - 2;
      if (w[1] == "Constant") {
        if (given != 1) fail(origin, line.number, "Constant takes 1 parameter (its value), got " + std::to_string(given));
      } else if (it->second == 0) {
        linear_terms.push_back({line.number, given});  // checked once every input is known
      } else if (given != static_cast<std::size_t>(it->second) && given != static_cast<std::size_t>(it->second) + 1) {
        fail(origin, line.number, w[1] + " takes " + std::to_string(it->second) + " parameters (or " +
                                      std::to_string(it->second + 1) + " with a height), got " + std::to_string(given));
      }
      for (std::size_t i = 2; i < w.size(); ++i) {
        double v = 0;
        if (!parse_number(w[i], v) && w[i] != "nan" && w[i] != "inf" && w[i] != "-inf")
          fail(origin, line.number, "parameter \"" + w[i] + "\" of term \"" + w[0] + "\" is not a number");
      }
      vars[current].terms.push_back(w[0]);
    } else if (key == "rule") {
      rules.push_back(line);
    }
  }
  if (!seen_engine) throw InputError(origin, "no \"Engine:\" line: not an FLL file");
  for (const auto& [number, given] : linear_terms)
    if (given != input_count && given != input_count + 1)
      fail(origin, number, "Linear takes " + std::to_string(input_count) + " or " + std::to_string(input_count + 1) +
                               " coefficients (one per input variable, then a constant), got " + std::to_string(given));
  for (const Line& rule : rules) {
    // if <var> is [hedge] <term> (and|or ...) then <var> is <term> (and ...) [with w]
    std::string body(rule.text.substr(rule.text.find(':') + 1));
    std::replace(body.begin(), body.end(), '(', ' ');  // grouping does not change what is named
    std::replace(body.begin(), body.end(), ')', ' ');
    auto w = words(body);
    if (w.empty() || w[0] != "if") fail(origin, rule.number, "a rule must start with \"if\"");
    const auto then = std::find(w.begin(), w.end(), "then");
    if (then == w.end()) fail(origin, rule.number, "a rule needs \"then\"");
    auto check_props = [&](std::vector<std::string>::iterator b, std::vector<std::string>::iterator e, bool input_side) {
      for (auto it = b; it != e;) {
        const std::string& name = *it;
        if (name == "with") return;
        const auto v = vars.find(name);
        if (v == vars.end()) {
          std::string list;
          for (const auto& [n, var] : vars) list += (list.empty() ? "" : ", ") + n;
          fail(origin, rule.number, "rule names unknown variable \"" + name + "\" (variables: " + list + ")");
        }
        if (input_side != v->second.input)
          fail(origin, rule.number, "\"" + name + "\" is an " + (v->second.input ? "input" : "output") +
                                        " variable, expected an " + (input_side ? "input" : "output") + " here");
        if (++it == e || *it != "is") fail(origin, rule.number, "expected \"" + name + " is <term>\"");
        if (++it == e) fail(origin, rule.number, "expected a term after \"" + name + " is\"");
        const auto& terms = v->second.terms;
        if (std::find(terms.begin(), terms.end(), *it) == terms.end()) {
          std::string list;
          for (const auto& t : terms) list += (list.empty() ? "" : ", ") + t;
          fail(origin, rule.number, "rule names unknown term \"" + *it + "\" of \"" + name + "\" (terms: " + list +
                                        "; hedges are not supported)");
        }
        ++it;
        if (it == e) return;
        if (*it == "with") return;
        if (*it != "and" && *it != "or") fail(origin, rule.number, "expected \"and\", \"or\" or \"then\", got \"" + *it + "\"");
        ++it;
      }
    };
    check_props(w.begin() + 1, then, true);
    check_props(then + 1, w.end(), false);
  }
}

}  // namespace sptune
