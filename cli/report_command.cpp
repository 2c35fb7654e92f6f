// `sptune report DIR... [--out FILE]`: report.html rebuilt from output folders
// of design, verify and reproduce (docs/report.md).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "optim/report/run_report.hpp"

namespace sptune::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out;
};

void run_report(const ReportArgs& a) {
  std::vector<std::filesystem::path> dirs(a.dirs.begin(), a.dirs.end());
  if (!a.out.empty()) {
    report::write_report(dirs, a.out);  // recognises every folder before it reads one
    std::cout << a.out << "\n";
  } else {
    for (const auto& d : dirs) (void)report::output_kind(d);  // refuse before writing any page
    for (const auto& d : dirs) {
      report::write_report({d}, d / "report.html");
      std::cout << (d / "report.html").string() << "\n";
    }
  }
}

}  // namespace

void add_report_command(CLI::App& app, GlobalOptions& /*global*/) {
  auto* cmd = app.add_subcommand("report", "rebuild report.html from design, verify or reproduce output folders");
  auto a = std::make_shared<ReportArgs>();
  cmd->add_option("dirs", a->dirs, "output folders (each gets its report.html, unless --out joins them in one page)")
      ->required();
  cmd->add_option("-o,--out", a->out, "one page for all the folders, written to this file");
  cmd->callback([a] { run_report(*a); });
}

}  // namespace sptune::cli
