#include "lib/fuzzy/fuzzy_system_spec.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/config/embedded_documents.hpp"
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
    namespace fs = std::filesystem;
    const std::string& document = c.path().file;
    std::string text, origin;
    if (const auto embedded = embedded_document_path(document); embedded && fs::path(name).is_relative()) {
      // A document compiled into the binary names files compiled with it.
      const std::string path = (fs::path(*embedded).parent_path() / name).lexically_normal().generic_string();
      const auto doc = embedded_document(path);
      if (!doc) c.fail("file", "no file \"" + path + "\" is compiled into sptune");
      text = std::string(*doc);
      origin = "<embedded " + path + ">";
    } else {
      fs::path path(name);
      if (path.is_relative() && !document.empty() && document.front() != '<')
        path = fs::path(document).parent_path() / path;
      path = path.lexically_normal();
      std::ifstream in(path, std::ios::binary);
      if (!in) c.fail("file", "cannot open fuzzy system file \"" + path.string() + "\"");
      std::ostringstream buf;
      buf << in.rdbuf();
      text = buf.str();
      origin = path.string();
    }
    system = std::make_shared<const FuzzySystem>(FuzzySystem::parse(text, format, origin));
  }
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
