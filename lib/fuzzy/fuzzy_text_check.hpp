#pragma once
// Line-by-line checks of .fis and FLL text before fuzzylite parses it, so a
// bad file is reported with its line and what was expected (fuzzylite's own
// messages name neither). They cover what sptune supports: the term types
// and parameter counts the compiled evaluator knows, and rules naming known
// variables and terms. fuzzylite still does the parsing.
#include <string>
#include <string_view>

namespace sptune {

// Throw InputError "origin: line N: ..." at the first problem.
void check_fis_text(std::string_view text, const std::string& origin);
void check_fll_text(std::string_view text, const std::string& origin);

// The 1-based line of the first line containing `needle` (0 if none).
std::size_t line_containing(std::string_view text, std::string_view needle);

}  // namespace sptune
