#include "optim/report/verify_page.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/input_error.hpp"
#include "optim/report/html_text.hpp"
#include "optim/report/output_files.hpp"
#include "optim/report/output_page.hpp"
#include "optim/report/report_page.hpp"
#include "optim/report/svg_chart.hpp"
#include "optim/report/trace_charts.hpp"

namespace sptune::report {

namespace {

using nlohmann::json;


constexpr int kBins = 30;

// A limit's metric as verify labels it: "worst max_error[x,y,z]".
std::string limit_label(const json& limit) {
  std::string dofs;
  for (const json& x : limit.value("dofs", json::array())) {
    if (!dofs.empty()) dofs += ',';
    dofs += x.get<std::string>();
  }
  std::string label = "worst ";
  label += json_text(limit, "metric");
  if (!dofs.empty()) {
    label += '[';
    label += dofs;
    label += ']';
  }
  return label;
}

class VerifyPage : OutputPage {
 public:
  using OutputPage::OutputPage;

  std::string render() {
    if (std::filesystem::exists(dir_ / "run.json")) run_ = read("run.json");
    v_ = read("verify.json");
    return page("verify-report", "verify", [&] {
      for (const json& m : v_.at("metrics")) metrics_.push_back(m.get<std::string>());
      for (const json& p : v_.at("parameters")) parameters_.push_back(p.at("name").get<std::string>());
      std::string body = summary() + failure();
      file_ = dir_ / "samples.csv";
      const CsvTable samples(file_);
      body += histograms(samples) + failure_vs_parameters(samples);
      file_ = dir_ / "verify.json";
      return body + sensitivity() + worst_sample() + output_file_links(dir_, link_base_, id("files"));
    });
  }

 private:
  std::string summary() const {
    const json& c = v_.at("controller");
    std::string cases;
    for (const json& x : v_.at("cases")) cases += (cases.empty() ? "" : ", ") + x.get<std::string>();
    std::string limits;
    for (const json& l : v_.value("limits", json::array())) {
      std::string text = limit_label(l);
      if (l.contains("max")) text += " \u2264 " + number(l.at("max").get<double>(), 6);
      if (l.contains("min")) text += " \u2265 " + number(l.at("min").get<double>(), 6);
      limits += (limits.empty() ? "" : "; ") + text;
    }
    std::vector<std::vector<std::string>> rows = {
        {"scenario", escape(json_text(v_, "scenario")) + " <small>(" + escape(json_text(v_, "scenario_source")) + ")</small>"},
        {"controller", "<code>" + escape(json_text(c, "type")) + "</code>" +
                           (c.contains("source") ? " from <code>" + escape(json_text(c, "source")) + "</code>" : "")},
        {"cases", escape(cases)},
        {"samples", json_text(v_, "completed_samples") + " completed of " + json_text(v_, "samples") + ", seed " + json_text(v_, "seed")},
        {"failure limits", escape(limits.empty() ? "none (a sample fails only when it does not finish)" : limits)},
        {"sptune", escape(json_text(v_, "sptune_version"))}};
    if (run_.is_object() && run_.contains("wall_seconds"))
      rows.push_back({"wall time", number(run_.at("wall_seconds").get<double>(), 3) + " s"});
    return html_section(id("summary-section"), "Verification", html_table({"", ""}, rows, id("summary"), "summary"));
  }

  std::string failure() const {
    const json& f = v_.at("failure_probability");
    const auto interval = f.at("interval");
    std::string s = "<p id=\"" + escape(id("failure")) + "\" class=\"failure-probability\">Failure probability <b>" +
                    number(100 * f.at("estimate").get<double>(), 3) + " %</b> (" + json_text(f, "failures") + " of " +
                    json_text(f, "samples") + " samples), " + number(100 * f.value("confidence", 0.95), 3) + " % interval [" +
                    number(100 * interval.at(0).get<double>(), 3) + ", " + number(100 * interval.at(1).get<double>(), 3) +
                    "] % (" + escape(json_text(f, "method")) + ").</p>\n";
    std::vector<std::vector<std::string>> rows;
    const json by_reason = f.value("by_reason", json::object());
    for (const auto& [reason, n] : by_reason.items()) rows.push_back({escape(reason), n.dump()});
    if (!rows.empty()) s += html_table({"reason", "samples"}, rows, id("failure-reasons"));
    return html_section(id("failure-section"), "Failure probability", s);
  }

  std::string histograms(const CsvTable& samples) const {
    std::string s;
    const auto status = samples.text("status");
    int k = 0;
    for (const std::string& m : metrics_) {
      const auto all = samples.numbers(m);
      std::vector<double> x;
      for (std::size_t i = 0; i < all.size(); ++i)
        if (status[i] == "completed" && std::isfinite(all[i])) x.push_back(all[i]);
      if (x.size() < 2) continue;
      const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
      const double lo = *lo_it, hi = *hi_it;
      // A spread over decades (a bimodal result) is binned in log10, as on the axis.
      const bool log = lo > 0 && hi > 100 * lo;
      const auto t = [&](double a) { return log ? std::log10(a) : a; };
      const auto inv = [&](double a) { return log ? std::pow(10.0, a) : a; };
      const double w = hi > lo ? (t(hi) - t(lo)) / kBins : 1.0;
      std::vector<double> edges, counts(kBins, 0.0);
      for (int b = 0; b <= kBins; ++b) edges.push_back(inv(t(lo) + b * w));
      if (!(hi > lo)) edges = {lo - 0.5 * std::abs(lo) * 1e-3 - 1e-300, hi + 0.5 * std::abs(hi) * 1e-3 + 1e-300}, counts = {0.0};
      for (double a : x) {
        const int b = hi > lo ? std::clamp(static_cast<int>((t(a) - t(lo)) / w), 0, kBins - 1) : 0;
        counts[static_cast<std::size_t>(b)] += 1.0;
      }
      SvgChart chart(560, 300, m + ": " + std::to_string(x.size()) + " completed samples");
      chart.x_axis(m, log);
      chart.y_axis("samples");
      chart.bars(edges, counts, 0);
      const json& st = v_.at("statistics").at(m);
      if (st.contains("p95") && st.at("p95").is_number()) chart.vertical_mark(st.at("p95").get<double>(), "P95", "p95");
      if (v_.contains("nominal") && v_.at("nominal").contains(m) && v_.at("nominal").at(m).is_number())
        chart.vertical_mark(v_.at("nominal").at(m).get<double>(), "nominal", "nominal");
      s += "<figure class=\"histogram\">" + chart.render(id("histogram-" + std::to_string(k++))) + "<figcaption>P50 " +
           number(st.value("p50", NAN)) + ", P95 " + number(st.value("p95", NAN)) + ", P99 " + number(st.value("p99", NAN)) +
           ", max " + number(st.value("max", NAN)) + "; nominal (unperturbed) " +
           (v_.at("nominal").contains(m) ? number(v_.at("nominal").at(m).get<double>()) : std::string("-")) +
           ".</figcaption></figure>\n";
    }
    return html_section(id("histograms-section"), "Metrics over the samples", "<div class=\"figure-grid\">\n" + s + "</div>\n");
  }

  // The metric the first limit bounds (what makes a sample fail), else the first metric.
  std::string failure_metric() const {
    for (const json& l : v_.value("limits", json::array())) {
      const std::string label = limit_label(l);
      if (std::find(metrics_.begin(), metrics_.end(), label) != metrics_.end()) return label;
    }
    return metrics_.front();
  }

  std::string failure_vs_parameters(const CsvTable& samples) const {
    const std::string metric = failure_metric();
    const auto y = samples.numbers(metric);
    const auto failed = samples.numbers("failed");
    const auto index = samples.numbers("sample");
    std::string s = "<p>Each sample's " + escape(metric) + " against each uncertain parameter; failed samples in red (hover "
                                                            "for the sample).</p>\n";
    int k = 0;
    std::string grid;
    for (const std::string& p : parameters_) {
      const auto x = samples.numbers(p);
      std::vector<double> px, py;
      SvgChart chart(560, 300, "failures against " + p);
      chart.x_axis(p);
      chart.y_axis(metric);
      int n_failed = 0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (failed[i] > 0) {
          ++n_failed;
          // An unfinished sample has no metric: it is drawn on the axis.
          const double yi = std::isfinite(y[i]) ? y[i] : 0.0;
          const std::string detail = "sample " + number(index[i], 10) + ": " + p + " = " + number(x[i], 5) + ", " + metric +
                                     " = " + number(y[i], 5) + " (failed)";
          chart.marker({x[i], yi, "point failed", detail, {}, 3.5});
        } else {
          px.push_back(x[i]), py.push_back(y[i]);
        }
      }
      chart.dots(px, py, "passed", 0);
      chart.legend_entry("failed (" + std::to_string(n_failed) + ")", "failed");
      const std::string fid = id("failure-" + std::to_string(k++));
      grid += figure_with_details(chart.render(fid), escape(p), fid + "-detail");
    }
    s += "<div class=\"figure-grid\">\n" + grid + "</div>\n";
    return html_section(id("failure-vs-parameters-section"), "Failures against each uncertain parameter", s);
  }

  std::string sensitivity() const {
    if (!v_.contains("sensitivity") || !v_.at("sensitivity").contains("ranked")) return "";
    const json& sens = v_.at("sensitivity");
    std::vector<std::string> gains;
    std::vector<std::vector<double>> values;
    std::vector<std::vector<std::string>> rows;
    for (const json& g : sens.at("ranked")) {
      gains.push_back(g.at("gain").get<std::string>());
      std::vector<double> row;
      std::vector<std::string> cells = {"<code>" + escape(gains.back()) + "</code>"};
      for (const std::string& m : metrics_) {
        const json& e = g.at("elasticity");
        const double v = e.contains(m) && e.at(m).is_number() ? e.at(m).get<double>() : NAN;
        row.push_back(v);
        cells.push_back(number(v, 3));
      }
      values.push_back(row);
      rows.push_back(cells);
    }
    std::vector<std::string> header = {"gain"};
    for (const auto& m : metrics_) header.push_back(escape(m));
    return html_section(id("sensitivity-section"), "Gain sensitivity",
                        "<figure>" +
                            horizontal_bar_chart("elasticity d ln J / d ln gain", gains, metrics_, values, "elasticity") +
                            "<figcaption>" + escape(json_text(sens, "method")) + "</figcaption></figure>\n" +
                            html_table(header, rows, id("sensitivity"), "sensitivity"));
  }

  std::string worst_sample() const {
    if (!v_.contains("worst_sample")) return "";
    const json& w = v_.at("worst_sample");
    std::vector<std::vector<std::string>> rows;
    for (const char* part : {"values", "metrics"}) {
      const json items = w.value(part, json::object());  // held: items() does not extend a temporary's life
      for (const auto& [k, x] : items.items())
        rows.push_back({escape(k), x.is_number() ? number(x.get<double>(), 6) : escape(x.dump())});
    }
    std::string s = "<p>Sample " + json_text(w, "index") + (w.value("failed", false) ? " (failed: " + escape(json_text(w, "failure")) + ")" : "") +
                    ", the one verify ranked worst. Rerun it from this folder:</p>\n<pre id=\"" +
                    escape(id("rerun")) + "\" class=\"rerun\">cd " + escape(dir_.string()) + " &amp;&amp; " +
                    escape(json_text(w, "rerun")) + "</pre>\n";
    if (run_.is_object() && run_.contains("worst_sample_rerun_identical"))
      s += std::string("<p>Rerun by verify itself: ") +
           (run_.at("worst_sample_rerun_identical").get<bool>() ? "<span class=\"ok\">identical metrics</span>"
                                                                 : "<span class=\"bad\">different metrics</span>") +
           ".</p>\n";
    s += html_table({"parameter or metric", "value"}, rows, id("worst-sample"), "worst-sample");
    for (const json& c : v_.at("cases")) {  // its traces, where the folder keeps them
      const std::string name = c.get<std::string>();
      const auto file = dir_ / ("trace-worst-" + name + ".csv");
      if (std::filesystem::exists(file))
        s += "<h3>the worst sample on case " + escape(name) + "</h3>\n" + trace_figures(CsvTable(file), name, id("trace-" + name));
    }
    return html_section(id("worst-sample-section"), "Worst sample", s);
  }

  json v_, run_;
  std::vector<std::string> metrics_, parameters_;
};

}  // namespace

std::string verify_report(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor) {
  return VerifyPage(dir, link_base, anchor).render();
}

}  // namespace sptune::report
