#pragma once
// Charts of a closed-loop trace (the CSV TraceRecorder writes): the tracking
// errors of position (mm) and orientation (mrad), and the six leg forces (kN).
#include <string>

#include "optim/report/output_files.hpp"

namespace sptune::report {

std::string trace_figures(const CsvTable& trace, const std::string& case_name, const std::string& id_prefix);

}  // namespace sptune::report
