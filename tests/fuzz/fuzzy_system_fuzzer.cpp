// A fuzzy-system file (.fll or .fis; the first byte chooses) as a controller
// parameter reads it: parsed by fuzzylite and checked, compiled for the
// sample loop and evaluated at the middle of its input ranges, and written
// back in both formats, which must read again.
#include <vector>

#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"
#include "tests/fuzz/only_input_errors.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const FuzzyFormat format = data[0] % 2 ? FuzzyFormat::fis : FuzzyFormat::fll;
  return fuzz::only_input_errors([&] {
    const FuzzySystem system = FuzzySystem::parse(fuzz::as_text(data + 1, size - 1), format, "fuzz-system");
    const CompiledFuzzy compiled(system);
    auto ws = compiled.workspace();
    std::vector<double> in(compiled.input_count()), out(compiled.output_count());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const FuzzyRange r = system.input_range(i);
      in[i] = 0.5 * (r.min + r.max);
    }
    compiled.evaluate(in, out, ws);
    (void)FuzzySystem::parse(system.to_fll(), FuzzyFormat::fll, "fuzz-system (written as FLL)");
    (void)FuzzySystem::parse(system.to_fis(), FuzzyFormat::fis, "fuzz-system (written as FIS)");
  });
}
