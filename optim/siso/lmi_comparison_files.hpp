#pragma once
// The files of the SISO LMI-vs-GA comparison that `sptune compare-lmi` and
// the ch6-siso study both write: one trace CSV per design, sptune's final GA
// front, and the gnuplot scripts of thesis Figs 6.3-6.7 over those traces.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "optim/siso/lmi_comparison.hpp"

namespace sptune {

// "trace_<design>.csv": t, x1, x2, x3, s, u, about 2000 rows.
std::string lmi_trace_file(const ComparedDesign& d);
std::string lmi_trace_csv(const ComparedDesign& d);
// sptune's final feasible front: genes, then ISE, TV(u), u_m.
std::string lmi_front_csv(const LmiComparison& c);
// (svg file name, gnuplot script) for x1, x2, x3, s and u; the traces are read from `dir`.
std::vector<std::pair<std::string, std::string>> lmi_plot_scripts(const LmiComparison& c,
                                                                  const std::filesystem::path& dir);

}  // namespace sptune
