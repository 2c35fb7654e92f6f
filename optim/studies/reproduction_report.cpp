#include "optim/studies/reproduction_report.hpp"

#include <cmath>
#include <map>
#include <ostream>
#include <sstream>

#include "lib/config/input_error.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_record.hpp"
#include "optim/studies/thesis_conclusions.hpp"

namespace sptune {
namespace {

std::string cell(std::string s) {  // a markdown table cell: no bare pipes or newlines
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + cell(c) + " |";
  return s + "\n";
}

std::string rule(std::size_t n) {
  std::string s = "|";
  for (std::size_t i = 0; i < n; ++i) s += "---|";
  return s + "\n";
}

struct Record {
  bool present = false;
  nlohmann::json doc;
};

Record read_record(const StudyDefinition& study, const std::filesystem::path& results) {
  const auto path = results / study.name / "study.json";
  if (!std::filesystem::exists(path)) return {};
  nlohmann::json doc = read_json_file(path);
  if (!doc.is_object() || doc.value("study", std::string()) != study.name || !doc.contains("figures") ||
      !doc["figures"].is_array() || !doc.contains("claims") || !doc["claims"].is_array())
    throw InputError(path.string(), "not the study record of " + study.name);
  return {true, std::move(doc)};
}

const nlohmann::json* find_by_id(const nlohmann::json& list, const std::string& id) {
  for (const auto& e : list)
    if (e.is_object() && e.value("id", std::string()) == id) return &e;
  return nullptr;
}

// sptune's value of a figure, when measured.
bool measured(const nlohmann::json& doc, const std::string& id, double& value) {
  const nlohmann::json* f = find_by_id(doc["figures"], id);
  if (f == nullptr || !f->contains("sptune") || !(*f)["sptune"].is_number()) return false;
  value = (*f)["sptune"].get<double>();
  return true;
}

std::string verdict_of(const nlohmann::json& doc, const std::string& id, std::string* evidence = nullptr) {
  const nlohmann::json* c = find_by_id(doc["claims"], id);
  if (c == nullptr) return "not measured";
  if (evidence) *evidence = c->value("evidence", std::string());
  return c->value("verdict", std::string("not measured"));
}

// The declared comparisons and their outcomes, when the claim has them.
std::vector<std::string> rule_of(const nlohmann::json& doc, const std::string& id) {
  std::vector<std::string> lines;
  const nlohmann::json* c = find_by_id(doc["claims"], id);
  if (c != nullptr && c->contains("rule"))
    for (const auto& l : (*c)["rule"]) lines.push_back(l.get<std::string>());
  return lines;
}

// Chapter 8: each conclusion with the verdicts of the claims that test it,
// then the thesis' statements that its own tables contradict. `records` are
// the studies' records, read once by the report, by study name.
void conclusions_section(std::ostream& o, const std::vector<StudyDefinition>& studies,
                         const std::map<std::string, Record>& records) {
  const auto study_named = [&](const std::string& name) -> const StudyDefinition* {
    for (const auto& s : studies)
      if (s.name == name) return &s;
    return nullptr;
  };
  o << "<a id=\"conclusions\"></a>\n## The thesis' conclusions (chapter 8)\n\n"
       "Each conclusion with the claims above that test it. Its verdict follows theirs: **holds** when every one "
       "holds, **not reproduced** when none holds even partly, **partly** otherwise, **not tested** without a "
       "claim.\n\n";
  o << row({"#", "conclusion", "tested by", "sptune", "note"}) << rule(5);
  for (const auto& c : thesis_conclusions()) {
    std::vector<std::string> verdicts;
    std::string tested;
    for (const auto& ref : c.tested_by) {
      const auto r = records.find(ref.study);
      const std::string v = r != records.end() && r->second.present ? verdict_of(r->second.doc, ref.claim) : "not measured";
      verdicts.push_back(v);
      tested += (tested.empty() ? "" : "; ") + std::string("[") + ref.study + "](#" + ref.study + ") `" + ref.claim +
                "`: " + v;
    }
    o << row({std::to_string(c.number), c.text, tested, "**" + conclusion_verdict(verdicts) + "**", c.note});
  }
  o << "\n### Where the thesis contradicts its own tables\n\n";
  o << row({"where", "the text says", "its tables give"}) << rule(3);
  for (const auto& k : thesis_contradictions()) {
    std::string given;
    for (const auto& q : k.ratios) {
      const StudyDefinition* s = study_named(q.study);
      const ThesisFigure* num = nullptr;
      const ThesisFigure* den = nullptr;
      if (s)
        for (const ThesisFigure& f : s->figures) {  // pointers into the definition, which outlives this
          if (f.id == q.numerator) num = &f;
          if (f.id == q.denominator) den = &f;
        }
      given += (given.empty() ? "" : "; ") + q.what + ": " +
               (num && den ? sig(num->thesis, 4) + " / " + sig(den->thesis, 4) + " = " + sig(num->thesis / den->thesis, 3)
                           : std::string("(figure not typed)"));
    }
    o << row({k.where, k.text, given});
  }
  o << "\n";
}

}  // namespace

std::string reproduction_report(const std::vector<StudyDefinition>& studies, const std::filesystem::path& results) {
  std::ostringstream o;
  o << "# Reproduction of the thesis' studies\n\n"
       "Generated by `sptune reproduce` from `results/<study>/study.json`: do not edit by hand. After a\n"
       "study's text changes, `sptune reproduce --report` regenerates it from the committed results; a\n"
       "test fails when this file differs from what they generate.\n\n"
       "Each section sets the thesis' figures (with the table, figure or equation they come from) beside\n"
       "what sptune measures under the conditions stated, with the ratio sptune / thesis, and checks the\n"
       "thesis' claims. Where they differ by more than 2x, or a claim does not hold, the last column\n"
       "says why. Method and decisions: [docs/reproduce.md](../docs/reproduce.md).\n\n";
  o << row({"study", "thesis", "what it reproduces"}) << rule(3);
  for (const auto& s : studies) o << row({"[" + s.name + "](#" + s.name + ")", s.section, s.title});
  o << "\n";
  std::map<std::string, Record> records;
  for (const auto& s : studies) {
    o << "<a id=\"" << s.name << "\"></a>\n## " << s.name << " — " << s.title << "\n\n";
    o << "Thesis: " << s.section << ". Command: `sptune reproduce " << s.name << "` (outputs in `results/" << s.name
      << "/`).\n\n"
      << s.conditions << "\n\n";
    const Record& r = records.emplace(s.name, read_record(s, results)).first->second;
    if (!r.present) {
      o << "*Not run yet: no `results/" << s.name << "/study.json`.*\n\n";
      continue;
    }
    if (r.doc.value("quick", false))
      o << "**These results come from a `--quick` run (short horizons, small populations): not the full study.**\n\n";
    if (!s.figures.empty()) {
      o << row({"quantity", "source", "thesis", "sptune", "sptune / thesis", "why they differ"}) << rule(6);
      std::map<std::string, std::string> shown;  // an explanation is printed once per table, then referred to
      for (const auto& f : s.figures) {
        double v = 0.0;
        const bool has = measured(r.doc, f.id, v);
        const double ratio = has ? figure_ratio(f.thesis, v) : std::nan("");
        const std::string unit = f.unit.empty() ? "" : " " + f.unit;
        const std::string why = figure_differs(f.thesis, has ? &v : nullptr) ? f.explanation : "";
        const auto first = shown.find(why);
        o << row({f.quantity, f.source, sig(f.thesis, 4) + unit, has ? sig(v, 3) + unit : "not measured",
                  std::isfinite(ratio) ? sig(ratio, 2) : "—",
                  !why.empty() && first != shown.end() ? "as for \"" + first->second + "\"" : why});
        shown.emplace(why, f.quantity);
      }
      o << "\n";
    }
    if (!s.claims.empty()) {
      o << row({"thesis claim", "source", "sptune", "evidence", "why"}) << rule(5);
      for (const auto& c : s.claims) {
        std::string evidence;
        const std::string v = verdict_of(r.doc, c.id, &evidence);
        for (const std::string& line : rule_of(r.doc, c.id)) evidence += (evidence.empty() ? "" : "; ") + std::string("rule — ") + line;
        o << row({c.claim, c.source, "**" + v + "**", evidence, v == "holds" ? "" : c.explanation});
      }
      o << "\n";
    }
    for (const auto& t : r.doc.value("tables", nlohmann::json::array())) {
      o << "**" << cell(t.value("title", std::string())) << "**\n\n";
      std::vector<std::string> cols;
      for (const auto& c : t.value("columns", nlohmann::json::array())) cols.push_back(c.get<std::string>());
      o << row(cols) << rule(cols.size());
      for (const auto& rr : t.value("rows", nlohmann::json::array())) {
        std::vector<std::string> cells;
        for (const auto& c : rr) cells.push_back(c.get<std::string>());
        o << row(cells);
      }
      o << "\n";
    }
    std::vector<std::string> svgs;
    for (const auto& f : r.doc.value("files", nlohmann::json::array()))
      if (f.get<std::string>().ends_with(".svg")) svgs.push_back(f.get<std::string>());
    if (!svgs.empty()) {
      o << "Plots:";
      for (std::size_t i = 0; i < svgs.size(); ++i)
        o << (i ? "," : "") << " [" << svgs[i] << "](" << s.name << "/" << svgs[i] << ")";
      o << ".\n\n";
    }
  }
  conclusions_section(o, studies, records);
  return o.str();
}

std::vector<std::string> unexplained_differences(const std::vector<StudyDefinition>& studies,
                                                 const std::filesystem::path& results) {
  std::vector<std::string> out;
  for (const auto& s : studies) {
    const Record r = read_record(s, results);
    if (!r.present) continue;
    for (const auto& f : s.figures) {
      double v = 0.0;
      const bool has = measured(r.doc, f.id, v);
      if (figure_differs(f.thesis, has ? &v : nullptr) && f.explanation.empty())
        out.push_back(s.name + "/" + f.id + (has ? ": differs by more than 2x" : ": not measured") +
                      " and has no explanation");
    }
    for (const auto& c : s.claims) {
      const std::string v = verdict_of(r.doc, c.id);
      if (v != "holds" && c.explanation.empty())
        out.push_back(s.name + "/" + c.id + ": verdict '" + v + "' and no explanation");
    }
  }
  return out;
}

}  // namespace sptune
