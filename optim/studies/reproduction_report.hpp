#pragma once
// results/REPRODUCTION.md, generated: one section per study, from the
// study's definition (claims, thesis figures, explanations: the text lives
// with the study) and its study.json (what sptune measured). Nothing in it is
// typed by hand, so it cannot drift from the committed numbers.
#include <filesystem>
#include <string>
#include <vector>

#include "optim/studies/study.hpp"

namespace sptune {

// Reads <results>/<study>/study.json for every study that has one; throws
// InputError naming a file that is not a study record.
std::string reproduction_report(const std::vector<StudyDefinition>& studies, const std::filesystem::path& results);

// The problems a reader would trip on: a figure that differs by more than 2x
// (or was not measured) or a claim not upheld, with no explanation.
std::vector<std::string> unexplained_differences(const std::vector<StudyDefinition>& studies,
                                                 const std::filesystem::path& results);

}  // namespace sptune
