#include "optim/report/design_page.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lib/config/input_error.hpp"
#include "optim/front_choice.hpp"
#include "optim/report/html_text.hpp"
#include "optim/report/output_files.hpp"
#include "optim/report/report_page.hpp"
#include "optim/report/svg_chart.hpp"
#include "optim/report/trace_charts.hpp"

namespace sptune::report {

namespace {

using nlohmann::json;

std::string text_of(const json& j, const char* key) { return json_text(j, key); }
std::vector<double> numbers_of(const json& j) { return json_numbers(j); }

// A gain value as text: a scalar, a vector (one value when all are equal), a
// matrix by rows; a fuzzy system is named, not printed.
std::string value_text(const json& v) {
  if (v.is_number()) return number(v.get<double>(), 6);
  if (v.is_array() && !v.empty() && v.front().is_array()) {
    std::string s;
    for (const json& row : v) s += (s.empty() ? "" : "; ") + value_text(row);
    return s;
  }
  if (v.is_array()) {
    const auto x = numbers_of(v);
    if (!x.empty() && std::all_of(x.begin(), x.end(), [&](double a) { return a == x.front(); }))
      return number(x.front(), 6) + " (all " + std::to_string(x.size()) + ")";
    std::string s;
    for (double a : x) s += (s.empty() ? "" : ", ") + number(a, 6);
    return s;
  }
  if (v.is_object() && (v.contains("fll") || v.contains("fis"))) return "fuzzy system (in gains.json)";
  return v.dump();
}

// "g1[3]" -> "g1"
std::string gene_parameter(const std::string& gene) { return gene.substr(0, gene.find('[')); }

struct PopulationPoint {
  std::vector<double> genes, objectives;
  double violation = 0.0;
  int rank = 0;
  bool ga_choice = false, chosen = false;
};

std::string point_detail(const std::string& role, const std::vector<std::string>& objective_names,
                         const std::vector<double>& objectives, const std::vector<std::string>& gene_names,
                         const std::vector<double>& genes, double violation) {
  std::string s = role + "\n";
  for (std::size_t i = 0; i < objective_names.size() && i < objectives.size(); ++i)
    s += objective_names[i] + " = " + number(objectives[i], 6) + "\n";
  if (violation > 0) s += "constraint violation " + number(violation) + " (infeasible)\n";
  std::string line;
  for (std::size_t i = 0; i < gene_names.size() && i < genes.size(); ++i) {
    const std::string item = gene_names[i] + " = " + number(genes[i], 5);
    if (!line.empty() && line.size() + item.size() > 90) s += line + "\n", line.clear();
    line += (line.empty() ? "" : ", ") + item;
  }
  return s + line;
}

// An axis range over `v` with 5 % margins (in log10 on a log axis).
std::pair<double, double> padded_range(const std::vector<double>& v, bool log) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x) && (!log || x > 0)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (log) {
    const double pad = std::max(0.05 * std::log10(hi / lo), 0.02);
    return {lo / std::pow(10.0, pad), hi * std::pow(10.0, pad)};
  }
  const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1e-12, 0.05 * std::abs(lo));
  return {lo - pad, hi + pad};
}

bool spans_decades(const std::vector<double>& v) {
  double lo = INFINITY, hi = 0;
  for (double x : v) {
    if (!(x > 0) || !std::isfinite(x)) return false;
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  return !v.empty() && hi > kLogScaleSpan * lo;
}

class DesignPage {
 public:
  DesignPage(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor)
      : dir_(dir), link_base_(link_base), anchor_(anchor) {}

  std::string render() {
    file_ = dir_ / "run.json";
    run_ = read_output_json(file_);
    file_ = dir_ / "pareto.json";
    pareto_ = read_output_json(file_);
    if (std::filesystem::exists(dir_ / "gains.json")) {
      file_ = dir_ / "gains.json";
      gains_ = read_output_json(file_);
      // What the page reads of it, checked here so that an error names this file.
      for (const char* key : {"cases", "parameters", "objectives_per_case"})
        if (!gains_.is_object() || !gains_.contains(key))
          throw InputError(file_.string(), std::string("not as sptune design writes it: no \"") + key + "\"");
      for (const json& p : gains_.at("parameters"))
        if (!p.is_object() || !p.contains("name") || !p.contains("value"))
          throw InputError(file_.string(), "not as sptune design writes it: a parameter without name or value");
    }
    try {
      file_ = dir_ / "run.json";
      read_population();
      std::string body = summary() + front() + hypervolume() + gains_table() + genes_table() + per_case() + certificate() +
                         chattering() + traces() + out_of_sample() + files();
      return "<div class=\"design-report\" id=\"" + escape(anchor_) + "\">\n" + body + "</div>\n";
    } catch (const json::exception& e) {
      throw InputError(file_.string(), std::string("not as sptune design writes it: ") + e.what());
    }
  }

 private:
  std::string id(const std::string& part) const { return anchor_ + "-" + part; }

  void read_population() {
    file_ = dir_ / "pareto.json";
    for (const json& n : pareto_.at("objective_names")) objective_names_.push_back(n.get<std::string>());
    for (const json& n : pareto_.at("gene_names")) gene_names_.push_back(n.get<std::string>());
    for (const json& e : pareto_.at("population")) {
      PopulationPoint p;
      p.genes = numbers_of(e.at("genes"));
      p.objectives = numbers_of(e.at("objectives"));
      p.violation = e.value("violation", 0.0);
      p.rank = e.value("rank", 0);
      p.ga_choice = e.value("ga_choice", false);
      p.chosen = e.value("chosen", false);
      population_.push_back(std::move(p));
    }
    if (pareto_.contains("refined") && pareto_.at("refined").is_object()) refined_ = pareto_.at("refined");
    // The knee, as front_choice picks it without preference weights.
    std::vector<std::vector<double>> front;
    for (std::size_t i = 0; i < population_.size(); ++i)
      if (population_[i].rank == 0 && population_[i].violation <= 0) front.push_back(population_[i].objectives), front_index_.push_back(i);
    if (!front.empty()) knee_ = front_index_[choose_point(front, std::nullopt)];
    file_ = dir_ / "run.json";
  }

  // The design's final genes: the refined point when it was kept, else the chosen one.
  std::optional<std::vector<double>> final_genes() const {
    if (refined_.is_object() && refined_.value("chosen", false)) return numbers_of(refined_.at("genes"));
    for (const auto& p : population_)
      if (p.chosen) return p.genes;
    for (const auto& p : population_)
      if (p.ga_choice) return p.genes;
    return std::nullopt;
  }

  std::string summary() const {
    const json& d = run_.at("design");
    std::vector<std::vector<std::string>> rows = {
        {"scenario", escape(text_of(run_, "scenario")) + " <small>(" + escape(text_of(run_, "scenario_source")) + ")</small>"},
        {"controller", "<code>" + escape(text_of(d, "controller")) + "</code>"},
        {"objectives", escape([&] {
           std::string s;
           for (const auto& n : objective_names_) s += (s.empty() ? "" : ", ") + n;
           return s;
         }())},
        {"GA", std::to_string(run_.value("generations", 0)) + " generations, " + std::to_string(run_.value("evaluations", 0)) +
                   " evaluations, population " + text_of(d.at("ga"), "population") + "; " +
                   escape(text_of(run_, "termination"))},
        {"seed, threads", text_of(run_, "seed") + ", " + text_of(run_, "threads")},
        {"wall time", number(run_.value("wall_seconds", 0.0), 3) + " s"},
        {"sptune", escape(text_of(run_, "sptune_version"))}};
    if (gains_.is_object() && gains_.contains("scenario_hash"))
      rows.push_back({"scenario / platform hash", "<code>" + escape(text_of(gains_, "scenario_hash")) + " / " +
                                                     escape(text_of(gains_, "platform_hash")) + "</code>"});
    std::string s = html_table({"", ""}, rows, id("summary"), "summary");
    if (run_.value("interrupted", false))
      s += html_warning("Stopped by the user: these are the outputs of the last whole generation, not refined, certified "
                        "or proved. Resume with <code>sptune design --resume checkpoint.json</code>.");
    if (!gains_.is_object()) s += html_warning("No feasible design was found: there are no gains.");
    return html_section(id("summary-section"), "Design run", s);
  }

  std::string front() const {
    const std::size_t m = objective_names_.size();
    if (m < 2 || population_.empty())
      return html_section(id("front-section"), "Pareto front", "<p>A front needs two objectives; this design has " +
                                                                    std::to_string(m) + ".</p>\n");
    std::string s;
    const auto final_x = final_genes();
    std::vector<double> final_f;
    if (refined_.is_object() && refined_.value("chosen", false)) final_f = numbers_of(refined_.at("objectives"));
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        std::vector<double> fa, fb;
        for (std::size_t i : front_index_) fa.push_back(population_[i].objectives[a]), fb.push_back(population_[i].objectives[b]);
        SvgChart chart(760, 480, objective_names_[a] + " vs " + objective_names_[b]);
        const bool log_a = spans_decades(fa), log_b = spans_decades(fb);
        chart.x_axis(objective_names_[a], log_a);
        chart.y_axis(objective_names_[b], log_b);
        // The axes span the feasible population and the final design; a base
        // design far off (the thesis gains on a harder problem) is drawn at the edge.
        std::vector<double> ra, rb;
        for (const auto& p : population_)
          if (p.violation <= 0) ra.push_back(p.objectives[a]), rb.push_back(p.objectives[b]);
        if (ra.empty())
          for (const auto& p : population_) ra.push_back(p.objectives[a]), rb.push_back(p.objectives[b]);
        if (final_f.size() > b) ra.push_back(final_f[a]), rb.push_back(final_f[b]);
        const auto [xa_lo, xa_hi] = padded_range(ra, log_a);
        const auto [yb_lo, yb_hi] = padded_range(rb, log_b);
        chart.x_range(xa_lo, xa_hi);
        chart.y_range(yb_lo, yb_hi);
        // Population first, marked points over them.
        for (std::size_t i = 0; i < population_.size(); ++i) {
          const auto& p = population_[i];
          const std::string kind = p.violation > 0 ? "infeasible" : (p.rank == 0 ? "front" : "dominated");
          const std::string detail = point_detail(kind == "front" ? "front point " + std::to_string(i)
                                                                  : kind + " point " + std::to_string(i),
                                                  objective_names_, p.objectives, gene_names_, p.genes, p.violation);
          chart.marker({p.objectives[a], p.objectives[b], "point pop " + kind, detail, {{"index", std::to_string(i)}}, 3.5});
        }
        const auto mark = [&](const std::vector<double>& f, const std::vector<double>& x, const std::string& role,
                              const std::string& css, double violation) {
          if (f.size() <= b) return;
          const std::string detail = point_detail(role, objective_names_, f, gene_names_, x, violation);
          chart.marker({f[a], f[b], "point " + css, detail, {{"role", css}}, 6.0});
        };
        if (run_.contains("base_design")) {
          const json& base = run_.at("base_design");
          mark(numbers_of(base.at("objectives")), {}, "base design (the scenario's gains)", "base", base.value("violation", 0.0));
        }
        if (knee_) mark(population_[*knee_].objectives, population_[*knee_].genes, "knee of the front", "knee", 0.0);
        for (const auto& p : population_)
          if (p.ga_choice) mark(p.objectives, p.genes, "the GA's choice", "ga-choice", p.violation);
        if (!final_f.empty() && final_x) mark(final_f, *final_x, "final design (refined)", "final", 0.0);
        else
          for (const auto& p : population_)
            if (p.chosen) mark(p.objectives, p.genes, "final design", "final", p.violation);
        chart.legend_entry("front", "front");
        chart.legend_entry("dominated", "dominated");
        chart.legend_entry("infeasible", "infeasible");
        chart.legend_entry("knee", "knee");
        chart.legend_entry("GA's choice", "ga-choice");
        chart.legend_entry("final (chosen)", "final");
        chart.legend_entry("base design", "base");
        const std::string fid = id("front-" + std::to_string(a) + "-" + std::to_string(b));
        s += figure_with_details(chart.render(fid),
                                 "The last population: " + std::to_string(front_index_.size()) + " points on the front of " +
                                     std::to_string(population_.size()) +
                                     ". The base design is the scenario's own gains on the same objectives" +
                                     (run_.at("base_design").value("violation", 0.0) > 0 ? " (infeasible)" : "") + ".",
                                 fid + "-detail");
      }
    return html_section(id("front-section"), "Pareto front", s);
  }

  std::string hypervolume() const {
    const auto file = dir_ / "history.csv";
    if (!std::filesystem::exists(file)) return "";
    const CsvTable t(file);
    SvgChart chart(760, 300, "hypervolume of the front over generations");
    chart.x_axis("generation");
    chart.y_axis("hypervolume");
    chart.line(t.numbers("generation"), t.numbers("hypervolume"), "hypervolume", 0);
    std::string ref;
    if (run_.contains("reference_point")) ref = " Reference point " + escape(run_.at("reference_point").dump()) + " (" +
                                                escape(text_of(run_, "reference_point_source")) + ").";
    return html_section(id("hypervolume-section"), "Hypervolume",
                        "<figure>" + chart.render(id("hypervolume")) + "<figcaption>From history.csv." + ref +
                            "</figcaption></figure>\n");
  }

  std::string gains_table() const {
    if (!gains_.is_object() || !gains_.contains("parameters")) return "";
    std::vector<std::vector<std::string>> rows;
    for (const json& p : gains_.at("parameters"))
      rows.push_back({"<code>" + escape(text_of(p, "name")) + "</code>", escape(text_of(p, "description")),
                      escape(text_of(p, "unit")), escape(value_text(p.at("value")))});
    std::string note = gains_.value("refined", false)
                           ? "<p>After " + escape(text_of(gains_.at("refinement"), "algorithm")) + " refinement (" +
                                 text_of(gains_.at("refinement"), "evaluations") + " evaluations).</p>\n"
                           : "";
    return html_section(id("gains-section"), "Chosen gains",
                        note + html_table({"parameter", "meaning", "unit", "value"}, rows, id("gains"), "gains") +
                            "<p>The same numbers, with the controller type, are in <code>gains.json</code>.</p>\n");
  }

  std::string genes_table() const {
    const auto x = final_genes();
    if (!x) return "";
    const json& search = run_.at("design").at("search");
    std::vector<std::pair<std::string, std::string>> contacts;
    for (const json& c : run_.value("bound_contacts", json::array())) contacts.emplace_back(text_of(c, "gene"), text_of(c, "bound"));
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < gene_names_.size() && i < x->size(); ++i) {
      const std::string& g = gene_names_[i];
      const std::string p = gene_parameter(g);
      if (!search.contains(p)) {
        rows.push_back({"<code>" + escape(g) + "</code>", number((*x)[i], 6), "", "", ""});
        continue;
      }
      const json& r = search.at(p);
      const double lo = r.at("lower").get<double>(), hi = r.at("upper").get<double>();
      const bool log = r.value("log", false) && lo > 0;
      const auto t = [&](double v) { return log ? std::log10(v) : v; };
      const double pos = hi > lo ? std::clamp((t((*x)[i]) - t(lo)) / (t(hi) - t(lo)), 0.0, 1.0) : 0.5;
      std::string contact;
      for (const auto& [gene, bound] : contacts)
        if (gene == g) contact = "<span class=\"bad\">at its " + escape(bound) + " bound</span>";
      const bool near = pos < 0.01 || pos > 0.99;
      if (contact.empty() && near) contact = "<span class=\"bad\">within 1 % of a bound</span>";
      rows.push_back({"<code>" + escape(g) + "</code>", number((*x)[i], 6),
                      number(lo, 4) + " to " + number(hi, 4) + (log ? " (log)" : ""),
                      "<span class=\"bound" + std::string(near ? " near" : "") + "\" title=\"" + number(100 * pos, 3) +
                          " % of the range\"><i style=\"left:" + number(std::clamp(pos * 87.0, 0.0, 87.0), 3) +
                          "px\"></i></span> " + number(100 * pos, 3) + " %",
                      contact});
    }
    return html_section(id("genes-section"), "Genes against their search ranges",
                        html_table({"gene", "final value", "search range", "position in range", "bound"}, rows, id("genes"),
                                   "genes") +
                            "<p>Position in the range is measured on the gene's own scale (log10 for a log gene). A gene "
                            "at a bound means the optimum may lie outside the range searched.</p>\n");
  }

  std::string per_case() const {
    if (!gains_.is_object() || !gains_.contains("objectives_per_case")) return "";
    std::vector<std::string> header = {"case", "status"};
    for (const auto& n : objective_names_) header.push_back(escape(n));
    std::vector<std::vector<std::string>> rows;
    for (const auto& [name, c] : gains_.at("objectives_per_case").items()) {
      std::vector<std::string> row = {escape(name), escape(text_of(c, "status"))};
      for (const auto& n : objective_names_) row.push_back(c.contains(n) ? number(c.at(n).get<double>(), 5) : "");
      rows.push_back(row);
    }
    if (gains_.contains("objectives")) {
      std::vector<std::string> row = {"<b>design (aggregated)</b>", ""};
      for (const auto& n : objective_names_)
        row.push_back(gains_.at("objectives").contains(n) ? "<b>" + number(gains_.at("objectives").at(n).get<double>(), 5) + "</b>" : "");
      rows.push_back(row);
    }
    return html_section(id("cases-section"), "Objectives per case", html_table(header, rows, id("cases"), "cases"));
  }

  std::string certificate() const {
    if (!run_.contains("fixed_step_certificate")) return "";
    const json& c = run_.at("fixed_step_certificate");
    std::string s;
    if (c.contains("skipped")) {
      s = "<p id=\"" + escape(id("certificate")) + "\">Not made: " + escape(text_of(c, "skipped")) + "</p>\n";
      return html_section(id("certificate-section"), "Fixed-step certificate", s);
    }
    const double threshold = c.value("threshold", 0.01);
    const bool passed = c.value("passed", false);
    s += std::string("<p>") + (passed ? "<span class=\"ok\">Passed</span>" : "<span class=\"bad\">Failed</span>") +
         ": the designs re-simulated with " + escape(text_of(c.at("reference"), "method")) + " at rtol " +
         escape(text_of(c.at("reference"), "rtol")) + " deviate from the fixed-step (" +
         escape(text_of(c.at("checked"), "method")) + ", step " + number(c.value("step", 0.0)) +
         " s) objectives by at most " + number(100 * c.value("worst", 0.0), 3) + " % (threshold " + number(100 * threshold) +
         " %); " + number(c.value("wall_seconds", 0.0), 3) + " s.</p>\n";
    std::vector<std::string> quantities;
    for (const json& q : c.at("quantities")) quantities.push_back(q.get<std::string>());
    std::vector<std::vector<std::string>> rows;
    for (const json& k : c.at("candidates")) {
      const auto fixed = numbers_of(k.at("fixed_step")), ref = numbers_of(k.at("reference")),
                 dev = numbers_of(k.at("relative_deviation"));
      for (std::size_t q = 0; q < quantities.size() && q < dev.size(); ++q)
        rows.push_back({escape(text_of(k, "role")), escape(quantities[q]), number(fixed[q], 7), number(ref[q], 7),
                        number(100 * dev[q], 3) + " %",
                        dev[q] <= threshold ? "<span class=\"ok\">ok</span>" : "<span class=\"bad\">over</span>"});
    }
    s += html_table({"design", "quantity", "fixed step", "reference", "deviation", ""}, rows, id("certificate"), "certificate");
    return html_section(id("certificate-section"), "Fixed-step certificate", s);
  }

  std::string chattering() const {
    if (!run_.contains("chattering_check")) return "";
    const json& c = run_.at("chattering_check");
    std::vector<std::vector<std::string>> rows;
    if (c.contains("force_reversal_rate"))
      rows.push_back({"force reversal rate", number(c.at("force_reversal_rate").get<double>()),
                      number(c.value("force_reversal_rate_limit", 0.0)), escape(text_of(c, "force_reversal_rate_on"))});
    if (c.contains("force_swing"))
      rows.push_back({"force swing", number(c.at("force_swing").get<double>()), number(c.value("force_swing_limit", 0.0)), ""});
    if (c.contains("switching_margin")) {
      const json& m = c.at("switching_margin");
      rows.push_back({"switching loop gain (" + escape(text_of(m, "space")) + ", " + escape(text_of(m, "axis")) + ")",
                      number(m.value("loop_gain", 0.0)), number(m.value("limit", 0.0)), escape(text_of(m, "on"))});
    }
    std::string s = html_table({"check", "value", "limit", "where"}, rows, id("chattering"), "chattering");
    for (const json& w : c.value("warnings", json::array())) s += html_warning(escape(w.is_string() ? w.get<std::string>() : w.dump()));
    return html_section(id("chattering-section"), "Chattering check", s);
  }

  std::string traces() const {
    if (!gains_.is_object() || !gains_.contains("cases")) return "";
    std::string s;
    for (const json& c : gains_.at("cases")) {
      const std::string name = c.get<std::string>();
      const auto file = dir_ / ("trace-" + name + ".csv");
      if (!std::filesystem::exists(file)) continue;
      s += "<h3>case " + escape(name) + "</h3>\n" + trace_figures(CsvTable(file), name, id("trace-" + name));
    }
    if (s.empty()) return "";
    return html_section(id("traces-section"), "The final design on each case", s);
  }

  std::string out_of_sample() const {
    if (!run_.contains("out_of_sample")) return "";
    const json& o = run_.at("out_of_sample");
    if (o.is_object() && o.contains("skipped"))
      return html_section(id("out-of-sample-section"), "Out-of-sample proof", "<p>Not made: " + escape(text_of(o, "skipped")) + "</p>\n");
    std::string s = "<p>Each design re-simulated on uncertainty samples it was not tuned on.</p>\n";
    std::vector<std::vector<std::string>> rows;
    for (const json& p : o) {
      const auto interval = numbers_of(p.at("failure_interval_95"));
      const std::string prob = number(100 * p.value("failure_probability", 0.0), 3) + " % [" + number(100 * interval.at(0), 3) +
                               ", " + number(100 * interval.at(1), 3) + "] %";
      for (const json& q : p.at("objectives"))
        rows.push_back({escape(text_of(p, "design")), text_of(p, "samples"), text_of(p, "failures"), prob,
                        text_of(p, "design_sample_failures") + " of " + text_of(p, "design_samples"), escape(text_of(q, "metric")),
                        number(q.value("in_sample_p95", 0.0), 5), number(q.value("out_of_sample_p95", 0.0), 5)});
      for (const json& w : p.value("warnings", json::array()))
        s += html_warning(escape(w.is_string() ? w.get<std::string>() : w.dump()));
    }
    s += html_table({"design", "samples", "failures", "P(failure), 95 % interval", "failures on its design samples", "metric",
                     "P95 on design samples", "P95 out of sample"},
                    rows, id("out-of-sample"), "out-of-sample");
    return html_section(id("out-of-sample-section"), "Out-of-sample proof", s);
  }

  std::string files() const { return output_file_links(dir_, link_base_, id("files")); }

  std::filesystem::path dir_, link_base_;
  std::string anchor_;
  mutable std::filesystem::path file_;
  json run_, pareto_, gains_, refined_;
  std::vector<std::string> objective_names_, gene_names_;
  std::vector<PopulationPoint> population_;
  std::vector<std::size_t> front_index_;
  std::optional<std::size_t> knee_;
};

}  // namespace

std::string design_report(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor) {
  return DesignPage(dir, link_base, anchor).render();
}

}  // namespace sptune::report
