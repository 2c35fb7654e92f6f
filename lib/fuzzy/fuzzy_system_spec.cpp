#include "lib/fuzzy/fuzzy_system_spec.hpp"

#include "lib/config/referenced_file.hpp"
#include "lib/config/json_saver.hpp"

namespace sptune {

void FuzzySystemSpec::check(const FieldChecker& c) const {
  const int given = int(file.has_value()) + int(fis.has_value()) + int(fll.has_value());
  if (given != 1) c.fail("", "give exactly one of \"file\", \"fis\" or \"fll\" for a fuzzy system");
}

void FuzzySystemSpec::resolve(const FieldChecker& c) {
  const std::string here = c.path().where();
  if (fis) {
    // An inline copy names the file it came from, but its line numbers are its own.
    system = std::make_shared<const FuzzySystem>(
        FuzzySystem::parse(*fis, FuzzyFormat::fis, source ? *source + " (inline copy at " + here + "/fis)" : here + "/fis"));
  } else if (fll) {
    system = std::make_shared<const FuzzySystem>(
        FuzzySystem::parse(*fll, FuzzyFormat::fll, source ? *source + " (inline copy at " + here + "/fll)" : here + "/fll"));
  } else {
    const std::string& name = *file;
    FuzzyFormat format{};
    try {
      format = fuzzy_format_of_path(name);
    } catch (const InputError& e) {
      c.fail("file", e.what());
    }
    const ReferencedFile referenced = read_referenced_file(c, "file", name, "fuzzy system file");
    system = std::make_shared<const FuzzySystem>(FuzzySystem::parse(referenced.text, format, referenced.origin));
  }
  compiled = std::make_shared<const CompiledFuzzy>(*system);
  // Saved inline: a written parameter file does not depend on where its
  // source files were.
  if (file) {
    fll = system->to_fll();
    source = system->origin();
    file.reset();
  }
}

void inline_fuzzy_files(nlohmann::json& params, const JsonPath& at) {
  if (!params.is_object()) return;
  for (auto it = params.begin(); it != params.end(); ++it) {
    if (!it.value().is_object() || !it.value().contains("file")) continue;
    const auto spec = load_from_json<FuzzySystemSpec>(it.value(), at.key(it.key()));
    it.value() = save_value(spec);
  }
}

}  // namespace sptune
