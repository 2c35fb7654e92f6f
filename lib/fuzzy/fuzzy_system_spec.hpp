#pragma once
// A fuzzy system in a scenario or controller file: a reference to a .fis or
// .fll file (relative to the file that names it), or the text inline.
//   "switching": {"file": "task_fsmc_switching.fis"}
//   "switching": {"fll": "Engine: ...\n..."}
// Read and checked when the document loads, so a bad system is reported
// with its file and line before anything runs. Saved inline (FLL), so a
// written gains or parameter file stands on its own.
#include <memory>
#include <nlohmann/json_fwd.hpp>  // declarations only: the loader is in the .cpp
#include <optional>
#include <string>

#include "lib/config/field_checker.hpp"
#include "lib/config/field_doc.hpp"
#include "lib/config/json_path.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"

namespace sptune {

struct FuzzySystemSpec {
  std::optional<std::string> file;
  std::optional<std::string> fis;
  std::optional<std::string> fll;
  std::optional<std::string> source;  // the file an inline copy was read from (messages name it)

  template <class V>
  void visit_fields(V& v) {
    v.field("file", file, {.description = ".fis (MATLAB) or .fll (fuzzylite) file, relative to this document"});
    v.field("fis", fis, {.description = "the system inline, as MATLAB .fis text"});
    v.field("fll", fll, {.description = "the system inline, as fuzzylite FLL text"});
    v.field("source", source, {.description = "the file an inline system was read from (for messages)"});
  }
  void check(const FieldChecker& c) const;
  void resolve(const FieldChecker& c);

  // The loaded system and its compiled evaluator, built once by resolve()
  // and shared by every controller made from these parameters (each keeps
  // only its own CompiledFuzzy::Workspace). A design's fuzzy genes replace
  // `compiled` by an edited copy (optim/gain_layout.hpp); `system` and the
  // text then stay the system as read, and the candidate's written
  // parameters come from its genes.
  std::shared_ptr<const FuzzySystem> system;
  std::shared_ptr<const CompiledFuzzy> compiled;
};

// Controller parameters are kept as JSON until a controller is built, often
// far from the file they were read from: replace every top-level parameter
// that refers to a fuzzy system file ({"file": "x.fis"}) by the system
// inline, read relative to `at` (the parameters' document and path).
void inline_fuzzy_files(nlohmann::json& params, const JsonPath& at);

}  // namespace sptune
