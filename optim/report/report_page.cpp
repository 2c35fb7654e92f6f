#include "optim/report/report_page.hpp"

#include <algorithm>

#include "optim/report/html_text.hpp"

namespace sptune::report {

namespace {

constexpr const char* kStyle = R"(
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",sans-serif;margin:0 auto;max-width:1180px;padding:0 18px 60px;color:#1b1b1b;background:#fff}
h1{font-size:24px;margin:22px 0 6px}h2{font-size:19px;margin:30px 0 8px;border-bottom:1px solid #ccc;padding-bottom:3px}
h3{font-size:16px;margin:20px 0 6px}code,pre{font:12.5px ui-monospace,"DejaVu Sans Mono",monospace}
pre{background:#f5f5f5;padding:8px;overflow-x:auto;white-space:pre-wrap}
table{border-collapse:collapse;margin:8px 0 14px;font-size:13px}th,td{border:1px solid #d0d0d0;padding:3px 7px;vertical-align:top}
th{background:#f0f0f0;text-align:left}td.num{text-align:right;font-variant-numeric:tabular-nums}
.warning{background:#fff4e0;border-left:4px solid #e08a00;padding:6px 10px;margin:8px 0}
.ok{color:#16741f;font-weight:600}.bad{color:#b3261e;font-weight:600}
nav ul{columns:3;list-style:none;padding:0}figure{margin:10px 0 18px}figcaption{font-size:12.5px;color:#444;max-width:900px}
.detail{min-height:1.5em;background:#f5f5f5;padding:6px 8px;font:12.5px ui-monospace,monospace;white-space:pre-wrap;max-width:900px}
svg.chart{background:#fff;max-width:100%;height:auto;font-family:system-ui,sans-serif}
svg.chart .title{font-size:13px;font-weight:600}svg.chart .tick,svg.chart .legend{font-size:11px;fill:#333}
svg.chart .label{font-size:12px}svg.chart .frame{fill:none;stroke:#555}svg.chart .grid{stroke:#e4e4e4}
svg.chart .axis{stroke:#555}svg.chart .series{fill:none;stroke-width:1.2}svg.chart .legend-line{stroke-width:2}
svg.chart .bar{opacity:.8}svg.chart .dots{stroke-width:4;stroke-linecap:round;opacity:.6;fill:none}svg.chart .mark{stroke:#b3261e;stroke-width:1.5;stroke-dasharray:5,3}
svg.chart .mark-label{font-size:11px;fill:#b3261e}svg.chart .mark.nominal{stroke:#2ca02c}svg.chart .mark-label.nominal{fill:#2ca02c}
svg.chart circle.point{stroke:#fff;stroke-width:.8;cursor:pointer}svg.chart circle.point:hover{stroke:#000;stroke-width:2}
circle.dominated{fill:#b8b8b8}circle.infeasible{fill:#f0b0b0}circle.front{fill:#1f77b4}
circle.knee{fill:#ff7f0e}circle.ga-choice{fill:#9467bd}circle.final{fill:#d62728}circle.base{fill:#2ca02c}
circle.failed{fill:#d62728}circle.offscale{stroke:#000;stroke-dasharray:2,2}
svg.chart circle.selected{stroke:#000;stroke-width:2.5}
.bound{display:inline-block;width:90px;height:8px;background:#e8e8e8;position:relative;vertical-align:middle}
.bound i{position:absolute;top:-2px;width:3px;height:12px;background:#1f77b4}.bound.near i{background:#d62728}
.files a{margin-right:10px}.figure-grid{display:flex;flex-wrap:wrap;gap:0 14px}.figure-grid figure{margin:6px 0}
)";

// Pins a point's details in its figure's panel; the page reads the same without it.
constexpr const char* kScript = R"(
document.documentElement.dataset.script = "ran";
document.addEventListener("click", function (e) {
  var p = e.target.closest ? e.target.closest("circle.point") : null;
  var title = p ? p.querySelector("title") : null;
  if (!title) return;
  var fig = p.closest("figure");
  var panel = fig ? document.getElementById(fig.dataset.panel) : null;
  if (!panel) return;
  fig.querySelectorAll(".selected").forEach(function (q) { q.classList.remove("selected"); });
  p.classList.add("selected");
  panel.textContent = title.textContent;
});
)";

}  // namespace

std::string html_document(const std::string& title, const std::string& body, bool heading) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         // Nothing outside this file: no fetch, font, frame or remote image can load.
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
         "script-src 'unsafe-inline'; img-src data:\">\n"
         "<meta name=\"generator\" content=\"sptune report\">\n<title>" +
         escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n" +
         (heading ? "<h1>" + escape(title) + "</h1>\n" : std::string()) + body + "<script>" + kScript +
         "</script>\n</body>\n</html>\n";
}

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                       const std::string& id, const std::string& css_class) {
  std::string s = "<table";
  if (!id.empty()) s += " id=\"" + escape(id) + "\"";
  if (!css_class.empty()) s += " class=\"" + escape(css_class) + "\"";
  s += ">\n";
  bool named = false;
  for (const auto& h : header) named = named || !h.empty();
  if (named) {  // a table of name-value rows has no header
    s += "<thead><tr>";
    for (const auto& h : header) s += "<th>" + h + "</th>";
    s += "</tr></thead>\n";
  }
  s += "<tbody>\n";
  for (const auto& row : rows) {
    s += "<tr>";
    for (const auto& c : row) s += "<td>" + c + "</td>";
    s += "</tr>\n";
  }
  return s + "</tbody>\n</table>\n";
}

std::string figure_with_details(const std::string& svg, const std::string& caption, const std::string& panel_id) {
  return "<figure data-panel=\"" + escape(panel_id) + "\">\n" + svg + "<div class=\"detail\" id=\"" + escape(panel_id) +
         "\">Hover over a point for its genes and objectives; click to keep them here.</div>\n<figcaption>" + caption +
         "</figcaption>\n</figure>\n";
}

std::string html_section(const std::string& id, const std::string& heading, const std::string& body) {
  return "<section id=\"" + escape(id) + "\">\n<h2>" + escape(heading) + "</h2>\n" + body + "</section>\n";
}

std::string html_warning(const std::string& text_html) { return "<p class=\"warning\">" + text_html + "</p>\n"; }

}  // namespace sptune::report

namespace sptune::report {

std::string output_file_links(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& id) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "report.html") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string s;
  for (const auto& n : names) {
    const std::string href = std::filesystem::absolute(dir / n).lexically_relative(std::filesystem::absolute(link_base)).generic_string();
    s += "<a href=\"" + escape(href) + "\">" + escape(n) + "</a> ";
  }
  return html_section(id, "Files", "<p class=\"files\">" + s + "</p>\n<p>Folder: <code>" + escape(dir.string()) +
                                        "</code></p>\n");
}

}  // namespace sptune::report
