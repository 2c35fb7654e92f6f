#include "optim/studies/fk_test_paths.hpp"

#include <cmath>

#include "lib/config/embedded_documents.hpp"
#include "lib/config/json_file.hpp"
#include "lib/config/name_choice.hpp"

namespace sptune {

void FkTestPath::check(const FieldChecker& c) const {
  check_choice(c, "shape", shape, {"circle", "helix", "line"});
  if (shape == "line" && (!from || !to)) c.fail("", "a line needs \"from\" and \"to\"");
  if (shape != "line" && (!radius || !z)) c.fail("", "a " + shape + " needs \"radius\" and \"z\"");
  if (shape == "helix" && !rise) c.fail("rise", "a helix needs \"rise\"");
}

Vec6 FkTestPath::pose(double s) const {
  constexpr double two_pi = 6.283185307179586;
  Vec6 p;
  if (shape == "line") {
    for (int i = 0; i < 3; ++i) p(i) = (*from)[i] + ((*to)[i] - (*from)[i]) * s;
  } else {
    p(0) = *radius * std::cos(two_pi * s);
    p(1) = *radius * std::sin(two_pi * s);
    p(2) = *z + (shape == "helix" ? *rise * s : 0.0);
  }
  for (int i = 0; i < 3; ++i) p(3 + i) = angle_offset[i] + angle_amplitude[i] * std::sin(two_pi * angle_cycles * s);
  return p;
}

FkTestPaths thesis_fk_test_paths() {
  const std::string path = "scenarios/thesis/fk/ch3_test_paths.json";
  const auto text = embedded_document(path);
  if (!text) throw InputError(path, "not compiled into sptune");
  const std::string source = "<embedded " + path + ">";
  return load_from_json<FkTestPaths>(parse_json_text(*text, source), JsonPath{source, ""});
}

}  // namespace sptune
