#include "optim/report/run_report.hpp"

#include "lib/config/atomic_file.hpp"
#include "lib/config/input_error.hpp"
#include "optim/report/design_page.hpp"
#include "optim/report/html_text.hpp"
#include "optim/report/report_page.hpp"
#include "optim/report/reproduction_page.hpp"
#include "optim/report/verify_page.hpp"

namespace sptune::report {

OutputKind output_kind(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "not a folder");
  if (fs::exists(dir / "verify.json")) return OutputKind::verify;
  if (fs::exists(dir / "run.json") && fs::exists(dir / "pareto.json")) return OutputKind::design;
  if (fs::exists(dir / "REPRODUCTION.md")) return OutputKind::reproduction;
  throw InputError(dir.string(), "not an sptune output folder: it holds neither run.json and pareto.json (design), "
                                 "verify.json (verify) nor REPRODUCTION.md (reproduce)");
}

namespace {

std::string title_of(const std::filesystem::path& dir, OutputKind k) {
  const std::string name = std::filesystem::absolute(dir).lexically_normal().filename().string();
  switch (k) {
    case OutputKind::design: return "sptune design: " + name;
    case OutputKind::verify: return "sptune verify: " + name;
    case OutputKind::reproduction: return "Reproduction of the thesis' studies";
  }
  return name;
}

}  // namespace

std::string report_html(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& link_base) {
  std::vector<OutputKind> kinds;
  for (const auto& d : dirs) kinds.push_back(output_kind(d));  // every folder checked before any is read
  std::string body, nav;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    std::string anchor = "r";
    anchor += std::to_string(i);
    std::string section;
    switch (kinds[i]) {
      case OutputKind::design: section = design_report(dirs[i], link_base, anchor); break;
      case OutputKind::verify: section = verify_report(dirs[i], link_base, anchor); break;
      case OutputKind::reproduction: section = reproduction_report(dirs[i], anchor); break;
    }
    if (dirs.size() > 1) {
      nav += "<li><a href=\"#" + anchor + "\">" + escape(title_of(dirs[i], kinds[i])) + "</a></li>";
      body += "<h1 class=\"part\">" + escape(title_of(dirs[i], kinds[i])) + "</h1>\n";
    }
    body += section;
  }
  if (dirs.size() > 1) body = "<nav><ul>" + nav + "</ul></nav>\n" + body;
  const std::string title =
      dirs.size() == 1 ? title_of(dirs[0], kinds[0]) : "sptune report: " + std::to_string(dirs.size()) + " output folders";
  // REPRODUCTION.md alone on a page opens with its own heading.
  const bool own_heading = dirs.size() == 1 && kinds[0] == OutputKind::reproduction;
  return html_document(title, body, !own_heading);
}

void write_report(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& file) {
  const auto base = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  write_file_atomically(file, report_html(dirs, base));
}

}  // namespace sptune::report
