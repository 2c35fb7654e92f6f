#pragma once
// `report.html`: one self-contained page for the output folders of design,
// verify and reproduce (docs/report.md). A folder is recognised by what its
// command writes; anything else is an InputError naming it.
#include <filesystem>
#include <string>
#include <vector>

namespace sptune::report {

enum class OutputKind { design, verify, reproduction };

// Throws InputError when `dir` is not an sptune output folder.
OutputKind output_kind(const std::filesystem::path& dir);

// The page for `dirs` (one section each), its links relative to `link_base`.
std::string report_html(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& link_base);

// Writes the page to `file` atomically (never a half-written page).
void write_report(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& file);

}  // namespace sptune::report
