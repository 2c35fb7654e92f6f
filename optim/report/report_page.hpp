#pragma once
// The report page's frame: one self-contained HTML document (inline CSS, a
// few lines of inline script that only pin a point's details on click), and
// the table and section markup the pages share.
#include <filesystem>
#include <string>
#include <vector>

namespace sptune::report {

// The whole document around `body`; `title` goes in <title>, and in an <h1>
// unless the body brings its own (`heading` false).
std::string html_document(const std::string& title, const std::string& body, bool heading = true);

// <table> with a header row; cells are HTML already (escape text first).
std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                       const std::string& id = {}, const std::string& css_class = {});

// A figure whose points carry tooltips: the panel below it shows the clicked
// point's (script); the tooltips show them without.
std::string figure_with_details(const std::string& svg, const std::string& caption, const std::string& panel_id);

std::string html_section(const std::string& id, const std::string& heading, const std::string& body);

// A warning line (e.g. an interrupted run, a failed certificate).
std::string html_warning(const std::string& text_html);

}  // namespace sptune::report

namespace sptune::report {

// Links to the files of an output folder, relative to `link_base`.
std::string output_file_links(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& id);

}  // namespace sptune::report
