#include "lib/config/referenced_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/config/embedded_documents.hpp"

namespace sptune {

ReferencedFile read_referenced_file(const FieldChecker& c, std::string_view key, const std::string& name,
                                    std::string_view what) {
  namespace fs = std::filesystem;
  const std::string& document = c.path().file;
  if (const auto named = embedded_document_path(name)) {  // "<embedded PATH>", as a saved copy names it
    const auto doc = embedded_document(*named);
    if (!doc) c.fail(key, "no file \"" + *named + "\" is compiled into sptune");
    return {std::string(*doc), name};
  }
  if (const auto embedded = embedded_document_path(document); embedded && fs::path(name).is_relative()) {
    const std::string path = (fs::path(*embedded).parent_path() / name).lexically_normal().generic_string();
    const auto doc = embedded_document(path);
    if (!doc) c.fail(key, "no file \"" + path + "\" is compiled into sptune");
    return {std::string(*doc), "<embedded " + path + ">"};
  }
  fs::path path(name);
  if (path.is_relative() && !document.empty() && document.front() != '<') path = fs::path(document).parent_path() / path;
  path = path.lexically_normal();
  std::ifstream in(path, std::ios::binary);
  if (!in) c.fail(key, "cannot open " + std::string(what) + " \"" + path.string() + "\"");
  std::ostringstream buf;
  buf << in.rdbuf();
  return {buf.str(), path.string()};
}

}  // namespace sptune
