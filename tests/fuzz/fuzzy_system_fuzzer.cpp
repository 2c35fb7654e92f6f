// A fuzzy-system file (.fll or .fis; the first byte chooses) as a controller
// parameter reads it: parsed by fuzzylite and checked, compiled for the
// sample loop, and written back in both formats, which must read again. The
// compiled evaluator is checked against fuzzylite's own Engine::process() at
// inputs drawn from the file's bytes, inside and just outside each range: a
// difference beyond the tested 1e-9 (relative to the output range) aborts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"
#include "tests/fuzz/input_stream.hpp"
#include "tests/fuzz/only_input_errors.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const FuzzyFormat format = data[0] % 2 ? FuzzyFormat::fis : FuzzyFormat::fll;
  return fuzz::only_input_errors([&] {
    const FuzzySystem system = FuzzySystem::parse(fuzz::as_text(data + 1, size - 1), format, "fuzz-system");
    const CompiledFuzzy compiled(system);
    auto ws = compiled.workspace();
    FuzzyReference reference(system);
    std::vector<double> in(compiled.input_count()), out(compiled.output_count()), expected(out.size());
    RandomStream stream = fuzz::input_stream(data, size);
    for (int point = 0; point < 8; ++point) {
      for (std::size_t i = 0; i < in.size(); ++i) {
        const FuzzyRange r = system.input_range(i);
        in[i] = point == 0 ? 0.5 * (r.min + r.max) : r.min + (1.2 * stream.uniform() - 0.1) * (r.max - r.min);
      }
      compiled.evaluate(in, out, ws);
      reference.process(in, expected);
      for (std::size_t o = 0; o < out.size(); ++o) {
        const FuzzyRange r = system.output_range(o);
        const double scale = std::max({1.0, std::abs(r.max - r.min), std::abs(expected[o])});
        const bool same = std::isnan(expected[o]) ? std::isnan(out[o]) : std::abs(out[o] - expected[o]) <= 1e-9 * scale;
        if (!same) {
          std::fprintf(stderr, "compiled %.17g, fuzzylite %.17g at output %zu, point %d\n", out[o], expected[o], o, point);
          __builtin_trap();
        }
      }
    }
    (void)FuzzySystem::parse(system.to_fll(), FuzzyFormat::fll, "fuzz-system (written as FLL)");
    (void)FuzzySystem::parse(system.to_fis(), FuzzyFormat::fis, "fuzz-system (written as FIS)");
  });
}
