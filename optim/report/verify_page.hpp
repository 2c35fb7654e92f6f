#pragma once
// The report of a `sptune verify` output folder: the failure probability with
// its interval, a histogram of each metric with P95 and the nominal value
// marked, each sample against each uncertain parameter with the failures
// marked, the gain sensitivities and the worst sample with its rerun command.
#include <filesystem>
#include <string>

namespace sptune::report {

std::string verify_report(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor);

}  // namespace sptune::report
