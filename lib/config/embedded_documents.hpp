#pragma once
// Documents compiled into the binary (the thesis presets and the fuzzy
// systems they name), by their path in the repository, e.g.
// "scenarios/thesis/controllers/task_fsmc_switching.fis". A document read
// from the binary names itself "<embedded PATH>"; a file it refers to by a
// relative path is looked up here the same way a file on disk would be.
#include <optional>
#include <string>
#include <string_view>

namespace sptune {

std::optional<std::string_view> embedded_document(std::string_view repository_path);

// "<embedded scenarios/x.json>" -> "scenarios/x.json"; nullopt for a real file.
std::optional<std::string> embedded_document_path(std::string_view source);

}  // namespace sptune
