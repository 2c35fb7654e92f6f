#include "ga/checkpoint.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ga/config_error.hpp"
#include "ga/nsga2_options.hpp"
#include "ga/problem.hpp"

namespace sptune::ga {
namespace {

using nlohmann::json;
constexpr const char* kFormat = "sptune-ga-checkpoint";

json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json rows(const std::vector<double>& flat, std::size_t width, std::size_t n) {
  json out = json::array();
  for (std::size_t i = 0; i < n; ++i) {
    json row = json::array();
    for (std::size_t j = 0; j < width; ++j) row.push_back(number(flat[i * width + j]));
    out.push_back(std::move(row));
  }
  return out;
}

// Reading: every accessor names the JSON path it failed at.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw CheckpointError(file_, (where.empty() ? "/" : where) + ": " + what);
  }
  const json& at(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object()) fail(where, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(where + "/" + key, "missing");
    return *it;
  }
  double real(const json& j, const std::string& where) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      const auto s = j.get<std::string>();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    fail(where, "expected a number (or \"nan\", \"inf\", \"-inf\")");
  }
  std::uint64_t count(const json& j, const std::string& where) const {
    if (!j.is_number_unsigned()) fail(where, "expected a non-negative integer");
    return j.get<std::uint64_t>();
  }
  std::string text(const json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "expected a string");
    return j.get<std::string>();
  }
  // n rows of `width` numbers appended to `flat`.
  void rows(const json& j, std::size_t n, std::size_t width, std::vector<double>& flat,
            const std::string& where) const {
    if (!j.is_array() || j.size() != n) fail(where, "expected an array of " + std::to_string(n) + " rows");
    flat.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const std::string w = where + "/" + std::to_string(i);
      if (!j[i].is_array() || j[i].size() != width) fail(w, "expected " + std::to_string(width) + " values");
      for (std::size_t k = 0; k < width; ++k) flat.push_back(real(j[i][k], w + "/" + std::to_string(k)));
    }
  }

 private:
  std::string file_;
};

// A checkpoint of another scenario, design or GA setting: continuing it would
// mix two runs.
class Mismatch {
 public:
  explicit Mismatch(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void operator()(const std::string& field, const std::string& in_file, const std::string& now) const {
    throw CheckpointError(file_, "written by another run: " + field + " is " + in_file + " in the checkpoint but " +
                                     now + " now");
  }

 private:
  std::string file_;
};

}  // namespace

void save_checkpoint(const std::string& path, const Checkpoint& c) {
  json genes = json::array();
  for (const Gene& g : c.genes)
    genes.push_back({{"lower", number(g.lower)}, {"upper", number(g.upper)}, {"kind", std::string(to_string(g.kind))}});
  json reference = json::array();
  for (double r : c.reference_point) reference.push_back(number(r));
  json history = json::array();
  for (const GenerationRecord& r : c.history) {
    json best = json::array();
    for (double f : r.best_objectives) best.push_back(number(f));
    history.push_back({{"generation", r.generation}, {"evaluations", r.evaluations},
                       {"hypervolume", number(r.hypervolume)}, {"front_size", r.front_size},
                       {"wall_seconds", number(r.wall_seconds)}, {"engine_seconds", number(r.engine_seconds)},
                       {"best_objectives", best}});
  }
  const Population& p = c.population;
  const json doc = {
      {"format", kFormat},
      {"version", kCheckpointVersion},
      {"problem",
       {{"name", c.problem_name}, {"num_objectives", c.num_objectives}, {"num_constraints", c.num_constraints},
        {"genes", genes}}},
      {"settings",
       {{"population", c.population_size}, {"crossover_probability", number(c.crossover_probability)},
        {"eta_c", number(c.eta_c)}, {"mutation_probability", number(c.mutation_probability)},
        {"eta_m", number(c.eta_m)}, {"seed", c.seed}, {"reference_point", reference}}},
      {"state",
       {{"generation", c.generation}, {"evaluations", c.evaluations},
        {"non_finite_evaluations", c.non_finite_evaluations}, {"wall_seconds", number(c.wall_seconds)},
        {"evaluation_seconds", number(c.evaluation_seconds)}, {"rng", c.rng.to_text()},
        {"population",
         {{"decisions", rows(p.decisions, p.dimension, p.size())},
          {"objectives", rows(p.objectives, p.num_objectives, p.size())},
          {"constraints", rows(p.constraints, p.num_constraints, p.size())}}},
        {"history", history}}}};

  // The previous checkpoint is replaced only by a whole new one: a write that
  // fails (disk full, file-size limit) removes the temporary and leaves it.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw CheckpointError(path, "cannot write " + tmp + " (is the folder writable?)");
    out << doc.dump(1) << '\n';
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw CheckpointError(path, "writing the checkpoint failed (disk full?); the previous checkpoint is intact");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw CheckpointError(path, "cannot rename " + tmp + " over it: " + ec.message());
  }
}

Checkpoint load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path, "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_checkpoint(buffer.str(), path);
}

Checkpoint parse_checkpoint(std::string_view text, const std::string& path) {
  const Reader r(path);
  // A checkpoint is four levels deep; anything much deeper is not one, and
  // is refused while parsing, before anything recurses over it.
  constexpr int max_depth = 64;
  const json::parser_callback_t depth_check = [&](int depth, json::parse_event_t event, json&) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= max_depth)
      throw CheckpointError(path, "not an sptune GA checkpoint (JSON nested deeper than " +
                                      std::to_string(max_depth) + " levels)");
    return true;
  };
  json doc;
  try {
    doc = json::parse(text.begin(), text.end(), depth_check);
  } catch (const json::exception& e) {
    throw CheckpointError(path, std::string("truncated or not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("format", json()) != kFormat)
    throw CheckpointError(path, std::string("not an sptune GA checkpoint (no \"format\": \"") + kFormat + "\")");
  const auto version = r.count(r.at(doc, "version", ""), "/version");
  if (version != kCheckpointVersion)
    r.fail("/version", "version " + std::to_string(version) + " is not supported (this build reads version " +
                           std::to_string(kCheckpointVersion) + ")");

  Checkpoint c;
  const json& prob = r.at(doc, "problem", "");
  c.problem_name = r.text(r.at(prob, "name", "/problem"), "/problem/name");
  c.num_objectives = r.count(r.at(prob, "num_objectives", "/problem"), "/problem/num_objectives");
  c.num_constraints = r.count(r.at(prob, "num_constraints", "/problem"), "/problem/num_constraints");
  const json& genes = r.at(prob, "genes", "/problem");
  if (!genes.is_array() || genes.empty()) r.fail("/problem/genes", "expected a non-empty array");
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const std::string w = "/problem/genes/" + std::to_string(i);
    Gene g;
    g.lower = r.real(r.at(genes[i], "lower", w), w + "/lower");
    g.upper = r.real(r.at(genes[i], "upper", w), w + "/upper");
    try {
      g.kind = gene_kind_from_string(r.text(r.at(genes[i], "kind", w), w + "/kind"));
    } catch (const ConfigError& e) {
      r.fail(w + "/kind", e.what());
    }
    c.genes.push_back(g);
  }
  try {
    validate_genes(c.genes);
  } catch (const ConfigError& e) {
    r.fail("/problem/genes", e.what());
  }

  const json& set = r.at(doc, "settings", "");
  c.population_size = r.count(r.at(set, "population", "/settings"), "/settings/population");
  c.crossover_probability = r.real(r.at(set, "crossover_probability", "/settings"), "/settings/crossover_probability");
  c.eta_c = r.real(r.at(set, "eta_c", "/settings"), "/settings/eta_c");
  c.mutation_probability = r.real(r.at(set, "mutation_probability", "/settings"), "/settings/mutation_probability");
  c.eta_m = r.real(r.at(set, "eta_m", "/settings"), "/settings/eta_m");
  c.seed = r.count(r.at(set, "seed", "/settings"), "/settings/seed");
  const json& ref = r.at(set, "reference_point", "/settings");
  if (!ref.is_array()) r.fail("/settings/reference_point", "expected an array");
  for (std::size_t j = 0; j < ref.size(); ++j)
    c.reference_point.push_back(r.real(ref[j], "/settings/reference_point/" + std::to_string(j)));

  const json& st = r.at(doc, "state", "");
  c.generation = r.count(r.at(st, "generation", "/state"), "/state/generation");
  c.evaluations = r.count(r.at(st, "evaluations", "/state"), "/state/evaluations");
  c.non_finite_evaluations = r.count(r.at(st, "non_finite_evaluations", "/state"), "/state/non_finite_evaluations");
  c.wall_seconds = r.real(r.at(st, "wall_seconds", "/state"), "/state/wall_seconds");
  c.evaluation_seconds = r.real(r.at(st, "evaluation_seconds", "/state"), "/state/evaluation_seconds");
  try {
    c.rng = Rng::from_text(r.text(r.at(st, "rng", "/state"), "/state/rng"));
  } catch (const ConfigError& e) {
    r.fail("/state/rng", e.what());
  }
  const json& pop = r.at(st, "population", "/state");
  const std::size_t n = c.population_size;
  // Sized only after the rows are read, so a corrupt count cannot allocate.
  c.population = Population(c.genes.size(), c.num_objectives, c.num_constraints);
  r.rows(r.at(pop, "decisions", "/state/population"), n, c.genes.size(), c.population.decisions,
         "/state/population/decisions");
  r.rows(r.at(pop, "objectives", "/state/population"), n, c.num_objectives, c.population.objectives,
         "/state/population/objectives");
  r.rows(r.at(pop, "constraints", "/state/population"), n, c.num_constraints, c.population.constraints,
         "/state/population/constraints");
  c.population.resize(n);
  // Decisions are what the engine varies next: each must lie inside its gene
  // (and on an integer for an integer gene), as the engine itself keeps them.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < c.genes.size(); ++k) {
      const double x = c.population.decisions[i * c.genes.size() + k];
      const Gene& g = c.genes[k];
      if (!(x >= g.lower && x <= g.upper) || (g.kind == GeneKind::integer && x != std::round(x)))
        r.fail("/state/population/decisions/" + std::to_string(i) + "/" + std::to_string(k),
               "value " + format_number(x) + " is outside its gene [" + format_number(g.lower) + ", " +
                   format_number(g.upper) + "] " + std::string(to_string(g.kind)));
    }
  const json& hist = r.at(st, "history", "/state");
  if (!hist.is_array() || hist.empty() || hist.size() - 1 != c.generation)
    r.fail("/state/history", "expected an array of generation + 1 = " + std::to_string(c.generation + 1) + " records");
  for (std::size_t i = 0; i < hist.size(); ++i) {
    const std::string w = "/state/history/" + std::to_string(i);
    GenerationRecord g;
    g.generation = r.count(r.at(hist[i], "generation", w), w + "/generation");
    g.evaluations = r.count(r.at(hist[i], "evaluations", w), w + "/evaluations");
    g.hypervolume = r.real(r.at(hist[i], "hypervolume", w), w + "/hypervolume");
    g.front_size = r.count(r.at(hist[i], "front_size", w), w + "/front_size");
    g.wall_seconds = r.real(r.at(hist[i], "wall_seconds", w), w + "/wall_seconds");
    g.engine_seconds = r.real(r.at(hist[i], "engine_seconds", w), w + "/engine_seconds");
    // Optional: checkpoints written before it was recorded have none.
    if (hist[i].is_object() && hist[i].contains("best_objectives")) {
      const json& best = hist[i].at("best_objectives");
      if (!best.is_array()) r.fail(w + "/best_objectives", "expected an array of numbers");
      for (std::size_t k = 0; k < best.size(); ++k)
        g.best_objectives.push_back(r.real(best[k], w + "/best_objectives/" + std::to_string(k)));
    }
    c.history.push_back(g);
  }
  return c;
}

void check_checkpoint_matches(const Checkpoint& c, const Problem& problem, const Nsga2Options& options) {
  auto num = [](double v) { return format_number(v); };
  auto cnt = [](std::size_t v) { return std::to_string(v); };
  const Mismatch mismatch(options.resume_from);
  if (c.problem_name != problem.name()) mismatch("problem name", c.problem_name, problem.name());
  const auto genes = problem.genes();
  if (c.genes.size() != genes.size()) mismatch("problem dimension (genes)", cnt(c.genes.size()), cnt(genes.size()));
  if (c.num_objectives != problem.num_objectives())
    mismatch("num_objectives", cnt(c.num_objectives), cnt(problem.num_objectives()));
  if (c.num_constraints != problem.num_constraints())
    mismatch("num_constraints", cnt(c.num_constraints), cnt(problem.num_constraints()));
  for (std::size_t i = 0; i < genes.size(); ++i)
    if (!(c.genes[i] == genes[i]))
      mismatch("genes[" + cnt(i) + "]",
               "[" + num(c.genes[i].lower) + ", " + num(c.genes[i].upper) + "] " + std::string(to_string(c.genes[i].kind)),
               "[" + num(genes[i].lower) + ", " + num(genes[i].upper) + "] " + std::string(to_string(genes[i].kind)));
  if (c.population_size != options.population) mismatch("population", cnt(c.population_size), cnt(options.population));
  if (c.crossover_probability != options.crossover_probability)
    mismatch("crossover_probability", num(c.crossover_probability), num(options.crossover_probability));
  if (c.eta_c != options.eta_c) mismatch("eta_c", num(c.eta_c), num(options.eta_c));
  const double pm = options.mutation_probability_for(genes.size());
  if (c.mutation_probability != pm) mismatch("mutation_probability", num(c.mutation_probability), num(pm));
  if (c.eta_m != options.eta_m) mismatch("eta_m", num(c.eta_m), num(options.eta_m));
  if (c.seed != options.seed) mismatch("seed", std::to_string(c.seed), std::to_string(options.seed));
  auto list = [&](const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t j = 0; j < v.size(); ++j) out += (j ? ", " : "") + num(v[j]);
    return out + "]";
  };
  if (c.reference_point != options.reference_point)
    mismatch("reference_point", list(c.reference_point), list(options.reference_point));
}

}  // namespace sptune::ga
