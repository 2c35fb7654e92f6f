#include "optim/gain_layout.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/did_you_mean.hpp"
#include "lib/config/input_error.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/fuzzy/fuzzy_system_spec.hpp"

namespace sptune {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

GainLayout::GainLayout(const DesignSpec& spec, const std::string& source) : base_(spec.params) {
  const JsonPath search_at{source, "/design/search"};
  // A searched name must be a parameter of the controller: said at the search
  // key, not later where the design's params are read with it.
  {
    const nlohmann::json schema = controller_parameter_schema(spec.controller);
    std::vector<std::string> known;
    for (auto it = schema.at("properties").begin(); it != schema.at("properties").end(); ++it) known.push_back(it.key());
    for (const auto& [key, range] : spec.search) {
      const std::string head = key.substr(0, key.find('.'));
      if (std::find(known.begin(), known.end(), head) == known.end())
        throw InputError(search_at.key(key).where(),
                         unknown_name_message("parameter of " + spec.controller, head, known));
    }
  }
  auto fuzzy_system = [&](const std::string& param, const std::string& key) {
    if (const auto it = fuzzy_base_.find(param); it != fuzzy_base_.end()) return it->second;
    const auto p = base_.find(param);
    if (p == base_.end() || !p->is_object())
      throw InputError(search_at.key(key).where(), "\"" + key + "\" searches the fuzzy system in parameter \"" + param +
                                                      "\", but the design's params give none there");
    const auto s = load_from_json<FuzzySystemSpec>(*p, JsonPath{source, "/design/params/" + param});
    fuzzy_base_[param] = s.system;
    fuzzy_compiled_[param] = s.compiled;  // compiled once, by the spec
    return s.system;
  };
  for (const auto& [key, range] : spec.search) {
    Entry e;
    e.first = genes_.size();
    const std::string where = search_at.key(key).where();
    e.where = search_at.key(key).pointer;
    if (ends_with(key, ".rules")) {
      e.kind = Kind::rules;
      e.param = key.substr(0, key.size() - 6);
      if (range.log || range.per_axis || range.symmetric)
        throw InputError(where, "rule conclusions are integer genes: log, per_axis and symmetric do not apply");
      e.rules = std::make_shared<const FuzzyRuleConclusions>(*fuzzy_system(e.param, key), where);
      e.count = e.rules->count();
      for (std::size_t i = 0; i < e.count; ++i) {
        const double hi = std::min(range.upper, static_cast<double>(e.rules->term_counts()[i] - 1));
        const double lo = std::max(range.lower, 0.0);
        if (!(std::ceil(lo) <= std::floor(hi)))
          throw InputError(where, "no output term index lies in [" + nlohmann::json(range.lower).dump() + ", " +
                                      nlohmann::json(range.upper).dump() + "] (terms are numbered from 0)");
        genes_.push_back({lo, hi, ga::GeneKind::integer});
        names_.push_back(key + "[" + std::to_string(i) + "]");
      }
    } else if (ends_with(key, ".breakpoints")) {
      e.kind = Kind::breakpoints;
      const std::string head = key.substr(0, key.size() - 12);
      const auto dot = head.rfind('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == head.size())
        throw InputError(where, "expected \"<param>.<variable>.breakpoints\"");
      e.param = head.substr(0, dot);
      if (range.per_axis) throw InputError(where, "per_axis does not apply to breakpoints");
      if (!(range.lower > 0.0)) throw InputError(where, "breakpoint gap weights need lower > 0");
      e.breakpoints =
          std::make_shared<const FuzzyBreakpoints>(*fuzzy_system(e.param, key), head.substr(dot + 1), range.symmetric, where);
      e.count = e.breakpoints->weight_count();
      for (std::size_t i = 0; i < e.count; ++i) {
        genes_.push_back({range.lower, range.upper, range.log ? ga::GeneKind::log : ga::GeneKind::real});
        names_.push_back(key + "[" + std::to_string(i) + "]");
      }
    } else {
      // "<param>" or a nested "<param>.<field>" ("network.hidden").
      if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos ||
          key.find_first_of("/~") != std::string::npos)
        throw InputError(where, "expected \"<param>\", \"<param>.<field>\", \"<param>.<variable>.breakpoints\" or "
                                "\"<param>.rules\"");
      if (range.symmetric) throw InputError(where, "symmetric applies to breakpoints only");
      if (range.integer && range.log) throw InputError(where, "an integer gene cannot also be log-scaled");
      if (range.integer && !(std::ceil(range.lower) <= std::floor(range.upper)))
        throw InputError(where, "no integer lies in [" + nlohmann::json(range.lower).dump() + ", " +
                                    nlohmann::json(range.upper).dump() + "]");
      e.kind = Kind::gain;
      e.param = key;
      std::string pointer = "/" + key;
      for (char& ch : pointer)
        if (ch == '.') ch = '/';
      e.pointer = nlohmann::json::json_pointer(pointer);
      // Every enclosing parameter must be an object (or absent, and then made one).
      for (auto parent = e.pointer.parent_pointer(); !parent.empty(); parent = parent.parent_pointer())
        if (base_.contains(parent) && !base_.at(parent).is_object())
          throw InputError(where, "\"" + key + "\" searches a field of \"" + parent.to_string().substr(1) +
                                      "\", but that parameter is no object in the design's params");
      e.per_axis = range.per_axis;
      e.integer = range.integer;
      e.count = range.per_axis ? 6 : 1;
      const ga::GeneKind kind = range.integer ? ga::GeneKind::integer : range.log ? ga::GeneKind::log : ga::GeneKind::real;
      const ga::Gene gene{range.lower, range.upper, kind};
      for (std::size_t i = 0; i < e.count; ++i) {
        genes_.push_back(gene);
        names_.push_back(range.per_axis ? key + "[" + std::to_string(i) + "]" : key);
      }
    }
    entries_.push_back(std::move(e));
  }
  // A fuzzy system searched by .breakpoints/.rules is written whole: a gene
  // on one of its fields would have no effect.
  for (const Entry& e : entries_)
    if (e.kind == Kind::gain) {
      const std::string head = e.param.substr(0, e.param.find('.'));
      if (fuzzy_base_.count(head))
        throw InputError(search_at.key(e.param).where(),
                         "\"" + head + "\" is a fuzzy system searched by its breakpoints or rules; its other "
                         "fields cannot be genes too");
    }
  // The typed start of every candidate: the parameters at the lower corner
  // (every searched value is written by apply()), with each searched fuzzy
  // system as read and compiled once.
  std::unique_ptr<ControllerParameters> typed =
      load_controller_parameters({spec.controller, parameters(lower_corner())}, JsonPath{source, "/design"});
  for (const auto& [param, system] : fuzzy_base_) {
    FuzzySystemSpec* f = typed->fuzzy_system(param);
    if (!f) throw InputError(search_at.where(), "\"" + param + "\" is no fuzzy system parameter of " + spec.controller);
    f->system = system;
    f->compiled = fuzzy_compiled_[param];
  }
  typed_ = std::move(typed);
}

void GainLayout::apply(std::span<const double> x, ControllerParameters& params) const {
  std::map<std::string, std::shared_ptr<CompiledFuzzy>> edited;
  std::vector<double> values;
  for (const Entry& e : entries_) {
    const auto first = x.begin() + static_cast<std::ptrdiff_t>(e.first);
    const std::span<const double> genes(first, first + static_cast<std::ptrdiff_t>(e.count));
    if (e.kind == Kind::gain) {
      values.assign(genes.begin(), genes.end());
      if (e.integer)
        for (double& v : values) v = static_cast<double>(std::llround(v));
      params.set_numbers(e.param, values, JsonPath{"", e.where});
      continue;
    }
    auto it = edited.find(e.param);
    if (it == edited.end()) it = edited.emplace(e.param, std::make_shared<CompiledFuzzy>(*fuzzy_compiled_.at(e.param))).first;
    if (e.kind == Kind::rules) {
      e.rules->apply(*it->second, genes);
    } else {
      e.breakpoints->apply(*it->second, genes);
    }
  }
  for (auto& [param, compiled] : edited) params.fuzzy_system(param)->compiled = std::move(compiled);
}

nlohmann::json GainLayout::parameters(std::span<const double> x) const {
  nlohmann::json p = base_;
  std::map<std::string, FuzzySystem> edited;
  for (const Entry& e : entries_) {
    const auto first = x.begin() + static_cast<std::ptrdiff_t>(e.first);
    const std::span<const double> genes(first, first + static_cast<std::ptrdiff_t>(e.count));
    if (e.kind == Kind::gain) {
      const auto value = [&](double g) {
        return e.integer ? nlohmann::json(static_cast<long long>(std::llround(g))) : nlohmann::json(g);
      };
      if (e.per_axis) {
        nlohmann::json six = nlohmann::json::array();
        for (double g : genes) six.push_back(value(g));
        p[e.pointer] = six;
      } else {
        p[e.pointer] = value(genes[0]);
      }
      continue;
    }
    auto it = edited.find(e.param);
    if (it == edited.end()) it = edited.emplace(e.param, *fuzzy_base_.at(e.param)).first;
    it->second = e.kind == Kind::rules ? e.rules->apply(it->second, genes) : e.breakpoints->apply(it->second, genes);
  }
  for (const auto& [param, system] : edited)
    p[param] = nlohmann::json{{"fll", system.to_fll()}, {"source", "tuned from " + system.origin()}};
  return p;
}

std::vector<double> GainLayout::values(std::span<const double> x, const std::string& param) const {
  for (const Entry& e : entries_)
    if (e.kind == Kind::gain && e.param == param)
      return {x.begin() + static_cast<std::ptrdiff_t>(e.first), x.begin() + static_cast<std::ptrdiff_t>(e.first + e.count)};
  return {};
}

std::vector<double> GainLayout::lower_corner() const {
  std::vector<double> x;
  for (const ga::Gene& g : genes_) x.push_back(g.lower);
  return x;
}

std::vector<double> GainLayout::upper_corner() const {
  std::vector<double> x;
  for (const ga::Gene& g : genes_) x.push_back(g.upper);
  return x;
}

std::vector<double> GainLayout::from_base(std::string* why) const {
  const auto refuse = [why](const std::string& reason) {
    if (why) *why = reason;
    return std::vector<double>{};
  };
  std::vector<double> x(genes_.size());
  for (const Entry& e : entries_) {
    std::vector<double> v;
    if (e.kind == Kind::rules) {
      v = e.rules->indices();
    } else if (e.kind == Kind::breakpoints) {
      // The system's own gaps, scaled to a mean weight of 1 (only ratios count).
      v = e.breakpoints->weights();
      double mean = 0.0;
      for (double w : v) mean += w / static_cast<double>(v.size());
      for (double& w : v) w /= mean;
    } else {
      if (!base_.contains(e.pointer)) return refuse("design.params gives no \"" + e.param + "\"");
      const auto it = &base_.at(e.pointer);
      for (std::size_t i = 0; i < e.count; ++i) {
        if (it->is_number()) {
          v.push_back(it->get<double>());
        } else if (it->is_array() && it->size() == 6 && (*it)[e.per_axis ? i : 0].is_number()) {
          if (!e.per_axis) {  // a shared gene can only start from equal values
            for (const auto& y : *it)
              if (y != (*it)[0])
                return refuse("design.params gives \"" + e.param + "\" six different values " + it->dump() +
                              " and it is searched as one shared gene (\"per_axis\": true searches six)");
          }
          v.push_back((*it)[e.per_axis ? i : 0].get<double>());
        } else {
          return refuse("design.params' \"" + e.param + "\" is " + it->dump() + ", not a number or six");
        }
      }
    }
    for (std::size_t i = 0; i < e.count; ++i) {
      const ga::Gene& g = genes_[e.first + i];
      if (!(v[i] >= g.lower && v[i] <= g.upper))
        return refuse(names_[e.first + i] + " = " + nlohmann::json(v[i]).dump() + " in design.params lies outside its search range [" +
                      nlohmann::json(g.lower).dump() + ", " + nlohmann::json(g.upper).dump() + "]");
      x[e.first + i] = v[i];
    }
  }
  return x;
}

}  // namespace sptune
