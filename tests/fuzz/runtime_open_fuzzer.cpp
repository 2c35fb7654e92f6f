// The controller runtime's sptune_controller_open on a gains file or
// controller file a machine's loop is handed, through the C ABI: the first
// byte chooses the scenario (0: none, the built-in one the gains name; 1:
// scenarios/thesis/ch5_fast_loaded.json; 2: the leg-sensor example,
// legs_hybrid), the rest is the gains text. When it opens, a few steps on a
// reference and measurement drawn from the bytes (of the right kind, or now
// and then the wrong one). Every call must return a status; a crash, a
// sanitizer report or SPTUNE_ERROR_INTERNAL (a defect) fails.
#include <sptune/control.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/fuzz/input_stream.hpp"

namespace {

std::string read(const char* path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void check(sptune_status s, sptune_controller* c, const char* call) {
  if (s != SPTUNE_ERROR_INTERNAL) return;
  std::fprintf(stderr, "%s: internal error: %s\n", call, sptune_controller_last_error(c));
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Run from scenarios/thesis (tests/fuzz/CMakeLists.txt).
  static const char* const paths[] = {nullptr, "ch5_fast_loaded.json", "../examples/ch5_fast_legs_hybrid.json"};
  static const std::string texts[] = {"", read(paths[1]), read(paths[2])};
  if (size == 0) return 0;
  const int which = data[0] % 3;
  const std::string gains(reinterpret_cast<const char*>(data + 1), size - 1);
  sptune_open_options o;
  sptune_open_options_init(&o);
  o.gains_json = gains.c_str();
  o.gains_path = "controllers/fuzz-gains.json";  // the presets' fuzzy files lie beside it
  o.scenario_json = which == 0 ? nullptr : texts[which].c_str();
  o.scenario_path = paths[which];
  o.allow_other_scenario = data[0] & 4 ? 1 : 0;
  sptune::RandomStream stream = sptune::fuzz::input_stream(data, size);
  o.seed = stream.next_u64();
  sptune_controller* c = nullptr;
  const sptune_status opened = sptune_controller_open(&o, &c);
  check(opened, c, "open");
  if (opened == SPTUNE_OK) {
    const auto draw = [&](double half_width) { return half_width * (2.0 * stream.uniform() - 1.0); };
    const sptune_measurement_kind kind = sptune_controller_measurement_kind(c);
    const double ts = sptune_controller_sample_period(c);
    for (int k = 0; k < 4; ++k) {
      sptune_reference ref{};
      sptune_measurement m{};
      for (int i = 0; i < 6; ++i) {
        ref.pose[i] = (i == 2 ? 1.0 : 0.0) + draw(i < 3 ? 0.05 : 0.1);
        ref.rate[i] = draw(1.0);
        ref.acc[i] = draw(50.0);
        m.pose[i] = ref.pose[i] + draw(0.01);
        m.rate[i] = ref.rate[i] + draw(0.5);
        m.legs[i] = 1.0 + draw(0.3);
      }
      m.kind = stream.uniform() < 0.1 ? (kind == SPTUNE_MEASURE_POSE ? SPTUNE_MEASURE_LEGS : SPTUNE_MEASURE_POSE) : kind;
      sptune_output out;
      const sptune_status s = sptune_controller_step(c, k * ts, &ref, &m, &out);
      check(s, c, "step");
      if (s != SPTUNE_OK) check(sptune_controller_reset(c, nullptr), c, "reset");
    }
  }
  sptune_controller_close(c);
  return 0;
}
