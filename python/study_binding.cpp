// sptune.reproduce: one thesis study of `sptune reproduce`, run into a folder
// (its CSV files and study.json; no plots, which need gnuplot and the CLI),
// returning the study's record -- figures side by side with the thesis',
// claims with their verdicts, tables -- as the dict study.json holds.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "lib/config/atomic_file.hpp"
#include "lib/config/input_error.hpp"
#include "optim/studies/study_record.hpp"
#include "optim/studies/study_registry.hpp"
#include "python/bindings.hpp"
#include "python/json_objects.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

py::object reproduce(const std::string& name, const std::filesystem::path& out, bool quick, std::uint64_t seed,
                     int threads, bool certify) {
  const StudyDefinition& study = find_study(name);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error || !std::filesystem::is_directory(out))
    throw InputError(out.string(), "cannot create the study folder: " + error.message());
  StudyContext ctx;
  ctx.dir = out;
  ctx.quick = quick;
  ctx.seed = seed;
  ctx.threads = threads;
  ctx.certify = certify;
  nlohmann::json record;
  {
    py::gil_scoped_release free;
    const StudyResult r = study.run(ctx);
    record = study_record(study, r, ctx);
    write_file_atomically(out / "study.json", record.dump(2) + "\n");
  }
  return to_python(record);
}

}  // namespace

void bind_study(py::module_& m) {
  m.def(
      "studies",
      [] {
        py::list out;
        for (const StudyDefinition& s : thesis_studies()) out.append(py::make_tuple(s.name, s.section, s.title));
        return out;
      },
      "The thesis studies of `sptune reproduce`: (name, thesis section, title) each.");
  m.def("reproduce", &reproduce, py::arg("study"), py::arg("out"), py::arg("quick") = false, py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("certify") = false,
        R"(Run one thesis study as `sptune reproduce STUDY --no-plots` does, into the folder `out`.

Returns the study's record (the dict its study.json holds): the thesis' figures beside
sptune's, the claims with their verdicts and evidence, the tables. quick: short horizons and
small populations, as --quick. Raises InputError for an unknown study (with a suggestion).)");
}

}  // namespace sptune::python
