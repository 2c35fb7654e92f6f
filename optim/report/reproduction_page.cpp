#include "optim/report/reproduction_page.hpp"

#include <md4c-html.h>

#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "optim/report/html_text.hpp"
#include "optim/report/output_files.hpp"

namespace sptune::report {

namespace {

void append(const MD_CHAR* text, MD_SIZE size, void* out) { static_cast<std::string*>(out)->append(text, size); }

std::string markdown_html(const std::string& markdown, const std::filesystem::path& file) {
  std::string html;
  if (md_html(markdown.data(), static_cast<MD_SIZE>(markdown.size()), append, &html, MD_DIALECT_GITHUB, 0) != 0)
    throw InputError(file.string(), "the Markdown could not be rendered");
  return html;
}

// The study's figures (the SVG files its study.json lists), as images: each
// keeps its own ids and styles, and an image cannot fetch anything.
std::string study_figures(const std::filesystem::path& root, const std::string& study) {
  const auto record = root / study / "study.json";
  if (!std::filesystem::exists(record)) return "";
  const nlohmann::json s = read_json_file(record);
  std::string html;
  try {
    for (const auto& f : s.value("files", nlohmann::json::array())) {
      const std::string name = f.get<std::string>();
      if (name.size() < 4 || name.compare(name.size() - 4, 4, ".svg") != 0) continue;
      const auto file = root / study / name;
      if (!std::filesystem::exists(file)) continue;
      html += "<figure class=\"study-figure\"><img alt=\"" + escape(study + "/" + name) + "\" src=\"" +
              data_url(read_output_text(file), "image/svg+xml") + "\"><figcaption><code>" + escape(study + "/" + name) +
              "</code></figcaption></figure>\n";
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(record.string(), std::string("not as sptune reproduce writes it: ") + e.what());
  }
  return html.empty() ? "" : "<h3>Figures</h3>\n" + html;
}

}  // namespace

std::string reproduction_report(const std::filesystem::path& root, const std::string& anchor) {
  const auto file = root / "REPRODUCTION.md";
  const std::string md = read_output_text(file);
  // Each study's section starts at its anchor line, `<a id="study"></a>`.
  const std::string open = "<a id=\"", close = "\"></a>";
  std::string body;
  std::size_t pos = 0;
  std::string study;  // of the chunk being rendered
  while (true) {
    std::size_t next = md.find("\n" + open, pos);
    const std::string chunk = md.substr(pos, next == std::string::npos ? std::string::npos : next + 1 - pos);
    body += markdown_html(chunk, file);
    if (!study.empty()) body += study_figures(root, study);
    if (next == std::string::npos) break;
    const std::size_t start = next + 1 + open.size(), end = md.find(close, start);
    if (end == std::string::npos) throw InputError(file.string(), "a study anchor is not closed");
    study = md.substr(start, end - start);
    pos = next + 1;
  }
  return "<div class=\"reproduction-report\" id=\"" + escape(anchor) + "\">\n" + body + "</div>\n";
}

}  // namespace sptune::report
