#pragma once
// Output folders of runs: --out DIR, or runs/<timestamp>-<command>-<name>/.
// Checked writable before any simulation starts.
#include <filesystem>
#include <string>

namespace sptune::cli {

// Creates the folder (and parents); throws InputError naming it when it
// cannot be created or written.
std::filesystem::path prepare_run_folder(const std::string& out, const std::string& command, const std::string& name);

// report.html into a finished output folder (docs/report.md). A page that
// cannot be built is a warning (the run's own files are written by then); a
// page that cannot be written fails like any other output.
void write_run_report(const std::filesystem::path& dir, bool quiet);

}  // namespace sptune::cli
