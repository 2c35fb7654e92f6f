#pragma once
// The report of a `sptune design` output folder: the front with the chosen,
// knee, GA-choice and base designs, the hypervolume, the gains and how near
// each gene is to its search bounds, the objectives per case, the fixed-step
// certificate, the final design's traces and the out-of-sample proof.
#include <filesystem>
#include <string>

namespace sptune::report {

// HTML for the page body; links to the folder's files are relative to
// `link_base` (the folder the page is written to). `anchor` prefixes every id.
std::string design_report(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor);

}  // namespace sptune::report
