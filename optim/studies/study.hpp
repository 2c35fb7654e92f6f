#pragma once
// A thesis study of `sptune reproduce`: what it simulates, the thesis figures
// and claims it is compared against (typed once, as data, with the table,
// figure or equation they come from), and the run that measures sptune's
// side. Each study lives in its own file and is listed in study_registry.cpp.
//
// A study writes its files through StudyContext (plain files atomically,
// plots through the caller's renderer, so gnuplot stays in the CLI) and
// returns what it measured; study_record.hpp turns that into study.json, and
// reproduction_report.hpp turns the study.json files into REPRODUCTION.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/studies/claim_rule.hpp"

namespace sptune {

// A number printed in the thesis, next to which the study puts its own.
struct ThesisFigure {
  std::string id;           // key of the measured value in StudyResult::measured
  std::string quantity;     // what it is, e.g. "overshoot, no load, Λ = 200"
  std::string source;       // "Table 5.1", "(6.59)", "Fig. 5.6, text"
  double thesis = 0.0;
  std::string unit;         // as compared: sptune's value is in the same unit
  std::string explanation;  // why the two differ (required when they differ by > 2x)
};

// A qualitative statement of the thesis; the run decides whether it holds:
// by the comparisons declared with it (claim_rule.hpp), or, for a claim
// without them, by the study's own code.
struct ThesisClaim {
  std::string id;
  std::string source;
  std::string claim;
  std::string explanation;  // why sptune's verdict is what it is, when it is not "holds"
  std::vector<ClaimComparison> rules = {};
};

struct ClaimVerdict {
  std::string verdict;   // "holds" | "partly" | "not reproduced"
  std::string evidence;  // generated from the measured numbers
};

// A table of sptune's own numbers (cells already formatted).
struct StudyTable {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

struct StudyResult {
  std::map<std::string, double> measured;  // ThesisFigure::id -> sptune's value
  std::map<std::string, ClaimVerdict> verdicts;
  std::vector<StudyTable> tables;
  nlohmann::json details = nlohmann::json::object();  // anything else worth keeping
  std::vector<std::string> files;                     // written, relative to the study folder
};

struct StudyContext {
  std::filesystem::path dir;  // the study's output folder (exists, writable)
  bool quick = false;         // short horizons, small populations (CI)
  std::uint64_t seed = 1;
  int threads = 0;            // 0 = all cores; results do not depend on it
  bool certify = false;       // certify the GA designs' fixed step against tight CVODE
  std::function<void(const std::string&)> progress;  // one line per stage (may be empty)
  // Renders a gnuplot script (which sets its output to "@OUT@") to
  // dir/<name>; returns false when no plot was made. May be empty.
  std::function<bool(const std::string& script, const std::string& name)> plot;

  void say(const std::string& line) const;
  // Writes dir/<name> atomically and records it in `result.files`.
  void write(StudyResult& result, const std::string& name, const std::string& contents) const;
  void render(StudyResult& result, const std::string& name, const std::string& script) const;
};

struct StudyDefinition {
  std::string name;        // e.g. "ch5-step"
  std::string section;     // thesis section and tables/figures it reproduces
  std::string title;
  std::string conditions;  // markdown: what is simulated and how (shown in the report)
  std::vector<ThesisFigure> figures;
  std::vector<ThesisClaim> claims;
  std::function<StudyResult(const StudyContext&)> run;
};

}  // namespace sptune
