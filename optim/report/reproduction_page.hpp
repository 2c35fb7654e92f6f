#pragma once
// The report of a `sptune reproduce` output root: REPRODUCTION.md as HTML
// (md4c, GitHub tables), each study's section followed by its figures, the
// SVG files the study drew, embedded as images.
#include <filesystem>
#include <string>

namespace sptune::report {

std::string reproduction_report(const std::filesystem::path& root, const std::string& anchor);

}  // namespace sptune::report
