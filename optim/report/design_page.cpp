#include "optim/report/design_page.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lib/config/input_error.hpp"
#include "optim/front_choice.hpp"
#include "optim/report/html_text.hpp"
#include "optim/report/output_files.hpp"
#include "optim/report/output_page.hpp"
#include "optim/report/report_page.hpp"
#include "optim/report/svg_chart.hpp"
#include "optim/report/trace_charts.hpp"

namespace sptune::report {

namespace {

using nlohmann::json;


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
    const auto x = json_numbers(v);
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

class DesignPage : OutputPage {
 public:
  using OutputPage::OutputPage;

  std::string render() {
    run_ = read("run.json");
    pareto_ = read("pareto.json");
    if (std::filesystem::exists(dir_ / "gains.json")) {
      gains_ = read("gains.json");
      // What the page reads of it, checked here so that an error names this file.
      for (const char* key : {"cases", "parameters", "objectives_per_case"})
        if (!gains_.is_object() || !gains_.contains(key))
          throw InputError(file_.string(), std::string("not as sptune design writes it: no \"") + key + "\"");
      for (const json& p : gains_.at("parameters"))
        if (!p.is_object() || !p.contains("name") || !p.contains("value"))
          throw InputError(file_.string(), "not as sptune design writes it: a parameter without name or value");
    }
    return page("design-report", "design", [&] {
      read_population();
      return summary() + front() + hypervolume() + gains_table() + genes_table() + per_case() + certificate() +
             chattering() + traces() + out_of_sample() + output_file_links(dir_, link_base_, id("files"));
    });
  }

 private:
  void read_population() {
    file_ = dir_ / "pareto.json";
    for (const json& n : pareto_.at("objective_names")) objective_names_.push_back(n.get<std::string>());
    for (const json& n : pareto_.at("gene_names")) gene_names_.push_back(n.get<std::string>());
    for (const json& e : pareto_.at("population")) {
      PopulationPoint p;
      p.genes = json_numbers(e.at("genes"));
      p.objectives = json_numbers(e.at("objectives"));
      p.violation = e.value("violation", 0.0);
      p.rank = e.value("rank", 0);
      p.ga_choice = e.value("ga_choice", false);
      p.chosen = e.value("chosen", false);
      population_.push_back(std::move(p));
    }
    if (pareto_.contains("refined") && pareto_.at("refined").is_object()) refined_ = pareto_.at("refined");
    // The knee, as front_choice picks it without preference weights, and its
    // log rule for the axes.
    std::vector<std::vector<double>> front;
    for (std::size_t i = 0; i < population_.size(); ++i)
      if (population_[i].rank == 0 && population_[i].violation <= 0) front.push_back(population_[i].objectives), front_index_.push_back(i);
    if (!front.empty()) {
      knee_ = front_index_[choose_point(front, std::nullopt)];
      log_axis_ = front_scale(front).log;
    }
    file_ = dir_ / "run.json";
  }

  // The design's final genes: the refined point when it was kept, else the chosen one.
  std::optional<std::vector<double>> final_genes() const {
    if (refined_.is_object() && refined_.value("chosen", false)) return json_numbers(refined_.at("genes"));
    for (const auto& p : population_)
      if (p.chosen) return p.genes;
    for (const auto& p : population_)
      if (p.ga_choice) return p.genes;
    return std::nullopt;
  }

  std::string summary() const {
    const json& d = run_.at("design");
    std::vector<std::vector<std::string>> rows = {
        {"scenario", escape(json_text(run_, "scenario")) + " <small>(" + escape(json_text(run_, "scenario_source")) + ")</small>"},
        {"controller", "<code>" + escape(json_text(d, "controller")) + "</code>"},
        {"objectives", escape([&] {
           std::string s;
           for (const auto& n : objective_names_) s += (s.empty() ? "" : ", ") + n;
           return s;
         }())},
        {"GA", std::to_string(run_.value("generations", 0)) + " generations, " + std::to_string(run_.value("evaluations", 0)) +
                   " evaluations, population " + json_text(d.at("ga"), "population") + "; " +
                   escape(json_text(run_, "termination"))},
        {"seed, threads", json_text(run_, "seed") + ", " + json_text(run_, "threads")},
        {"wall time", number(run_.value("wall_seconds", 0.0), 3) + " s"},
        {"sptune", escape(json_text(run_, "sptune_version"))}};
    if (gains_.is_object() && gains_.contains("scenario_hash"))
      rows.push_back({"scenario / platform hash", "<code>" + escape(json_text(gains_, "scenario_hash")) + " / " +
                                                     escape(json_text(gains_, "platform_hash")) + "</code>"});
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
    if (refined_.is_object() && refined_.value("chosen", false)) final_f = json_numbers(refined_.at("objectives"));
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        SvgChart chart(760, 480, objective_names_[a] + " vs " + objective_names_[b]);
        chart.x_axis(objective_names_[a], a < log_axis_.size() && log_axis_[a]);
        chart.y_axis(objective_names_[b], b < log_axis_.size() && log_axis_[b]);
        // The axes span the feasible population and the marked designs; a base
        // design far off (the thesis gains on a harder problem) is drawn at the
        // edge, and so are infeasible points where there are feasible ones.
        const bool any_feasible = std::any_of(population_.begin(), population_.end(),
                                              [](const PopulationPoint& p) { return p.violation <= 0; });
        // Population first, marked points over them.
        for (std::size_t i = 0; i < population_.size(); ++i) {
          const auto& p = population_[i];
          const std::string kind = p.violation > 0 ? "infeasible" : (p.rank == 0 ? "front" : "dominated");
          const std::string detail = point_detail(kind == "front" ? "front point " + std::to_string(i)
                                                                  : kind + " point " + std::to_string(i),
                                                  objective_names_, p.objectives, gene_names_, p.genes, p.violation);
          chart.marker({p.objectives[a], p.objectives[b], "point pop " + kind, detail, {{"index", std::to_string(i)}}, 3.5,
                        p.violation <= 0 || !any_feasible});
        }
        const auto mark = [&](const std::vector<double>& f, const std::vector<double>& x, const std::string& role,
                              const std::string& css, double violation, bool fits_axes = true) {
          if (f.size() <= b) return;
          const std::string detail = point_detail(role, objective_names_, f, gene_names_, x, violation);
          chart.marker({f[a], f[b], "point " + css, detail, {{"role", css}}, 6.0, fits_axes});
        };
        if (run_.contains("base_design")) {
          const json& base = run_.at("base_design");
          mark(json_numbers(base.at("objectives")), {}, "base design (the scenario's gains)", "base", base.value("violation", 0.0),
               false);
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
                                                escape(json_text(run_, "reference_point_source")) + ").";
    return html_section(id("hypervolume-section"), "Hypervolume",
                        "<figure>" + chart.render(id("hypervolume")) + "<figcaption>From history.csv." + ref +
                            "</figcaption></figure>\n");
  }

  std::string gains_table() const {
    if (!gains_.is_object() || !gains_.contains("parameters")) return "";
    std::vector<std::vector<std::string>> rows;
    for (const json& p : gains_.at("parameters"))
      rows.push_back({"<code>" + escape(json_text(p, "name")) + "</code>", escape(json_text(p, "description")),
                      escape(json_text(p, "unit")), escape(value_text(p.at("value")))});
    std::string note = gains_.value("refined", false)
                           ? "<p>After " + escape(json_text(gains_.at("refinement"), "algorithm")) + " refinement (" +
                                 json_text(gains_.at("refinement"), "evaluations") + " evaluations).</p>\n"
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
    for (const json& c : run_.value("bound_contacts", json::array())) contacts.emplace_back(json_text(c, "gene"), json_text(c, "bound"));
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
      std::vector<std::string> row = {escape(name), escape(json_text(c, "status"))};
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
      s = "<p id=\"" + escape(id("certificate")) + "\">Not made: " + escape(json_text(c, "skipped")) + "</p>\n";
      return html_section(id("certificate-section"), "Fixed-step certificate", s);
    }
    const double threshold = c.value("threshold", 0.01);
    const bool passed = c.value("passed", false);
    s += std::string("<p>") + (passed ? "<span class=\"ok\">Passed</span>" : "<span class=\"bad\">Failed</span>") +
         ": the designs re-simulated with " + escape(json_text(c.at("reference"), "method")) + " at rtol " +
         escape(json_text(c.at("reference"), "rtol")) + " deviate from the fixed-step (" +
         escape(json_text(c.at("checked"), "method")) + ", step " + number(c.value("step", 0.0)) +
         " s) objectives by at most " + number(100 * c.value("worst", 0.0), 3) + " % (threshold " + number(100 * threshold) +
         " %); " + number(c.value("wall_seconds", 0.0), 3) + " s.</p>\n";
    std::vector<std::string> quantities;
    for (const json& q : c.at("quantities")) quantities.push_back(q.get<std::string>());
    std::vector<std::vector<std::string>> rows;
    for (const json& k : c.at("candidates")) {
      const auto fixed = json_numbers(k.at("fixed_step")), ref = json_numbers(k.at("reference")),
                 dev = json_numbers(k.at("relative_deviation"));
      for (std::size_t q = 0; q < quantities.size() && q < dev.size(); ++q)
        rows.push_back({escape(json_text(k, "role")), escape(quantities[q]), number(fixed[q], 7), number(ref[q], 7),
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
                      number(c.value("force_reversal_rate_limit", 0.0)), escape(json_text(c, "force_reversal_rate_on"))});
    if (c.contains("force_swing"))
      rows.push_back({"force swing", number(c.at("force_swing").get<double>()), number(c.value("force_swing_limit", 0.0)), ""});
    if (c.contains("switching_margin")) {
      const json& m = c.at("switching_margin");
      rows.push_back({"switching loop gain (" + escape(json_text(m, "space")) + ", " + escape(json_text(m, "axis")) + ")",
                      number(m.value("loop_gain", 0.0)), number(m.value("limit", 0.0)), escape(json_text(m, "on"))});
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
      return html_section(id("out-of-sample-section"), "Out-of-sample proof", "<p>Not made: " + escape(json_text(o, "skipped")) + "</p>\n");
    std::string s = "<p>Each design re-simulated on uncertainty samples it was not tuned on.</p>\n";
    std::vector<std::vector<std::string>> rows;
    for (const json& p : o) {
      const auto interval = json_numbers(p.at("failure_interval_95"));
      const std::string prob = number(100 * p.value("failure_probability", 0.0), 3) + " % [" + number(100 * interval.at(0), 3) +
                               ", " + number(100 * interval.at(1), 3) + "] %";
      for (const json& q : p.at("objectives"))
        rows.push_back({escape(json_text(p, "design")), json_text(p, "samples"), json_text(p, "failures"), prob,
                        json_text(p, "design_sample_failures") + " of " + json_text(p, "design_samples"), escape(json_text(q, "metric")),
                        number(q.value("in_sample_p95", 0.0), 5), number(q.value("out_of_sample_p95", 0.0), 5)});
      for (const json& w : p.value("warnings", json::array()))
        s += html_warning(escape(w.is_string() ? w.get<std::string>() : w.dump()));
    }
    s += html_table({"design", "samples", "failures", "P(failure), 95 % interval", "failures on its design samples", "metric",
                     "P95 on design samples", "P95 out of sample"},
                    rows, id("out-of-sample"), "out-of-sample");
    return html_section(id("out-of-sample-section"), "Out-of-sample proof", s);
  }

  json run_, pareto_, gains_, refined_;
  std::vector<std::string> objective_names_, gene_names_;
  std::vector<PopulationPoint> population_;
  std::vector<std::size_t> front_index_;
  std::optional<std::size_t> knee_;
  std::vector<bool> log_axis_;  // per objective, over the front
};

}  // namespace

std::string design_report(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor) {
  return DesignPage(dir, link_base, anchor).render();
}

}  // namespace sptune::report
