#pragma once
// Output folders of runs: --out DIR, or runs/<timestamp>-<command>-<name>/.
// Checked writable before any simulation starts.
#include <filesystem>
#include <string>

namespace sptune::cli {

// Creates the folder (and parents); throws InputError naming it when it
// cannot be created or written.
std::filesystem::path prepare_run_folder(const std::string& out, const std::string& command, const std::string& name);

}  // namespace sptune::cli
