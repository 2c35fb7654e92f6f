#pragma once
// A fuzzy inference system, held as a fuzzylite engine: read from FLL
// (fuzzylite's language) or MATLAB/Octave .fis text, written back to both.
// Immutable once built; copies clone the engine. fuzzylite's own process()
// is kept as the reference the compiled evaluator (compiled_fuzzy.hpp) is
// tested against, never for the inner loop.
//
// MATLAB and fuzzylite differ on three points; sptune follows MATLAB for
// .fis text, so a system behaves as its author saw it in MATLAB:
//  - centroid: MATLAB samples 101 points from min to max, fuzzylite samples
//    N cell midpoints. A .fis output is held as fuzzylite Centroid 101 over
//    the range widened by half a step on each side, whose midpoints are
//    exactly MATLAB's points; the .fis writer narrows it back. FLL text keeps
//    fuzzylite's meaning as written.
//  - no rule fired: MATLAB returns the middle of the output range, fuzzylite
//    the variable's `default` (NaN unless given). A .fis output gets the
//    middle as its default.
//  - decimals: fuzzylite writes 3 (fixed) unless told; sptune writes 17
//    significant digits, so a written file reads back to the same doubles.
// docs/fuzzy.md gives the details and the differences that remain.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fl {
class Engine;
class Variable;
}

namespace sptune {

enum class FuzzyFormat { fll, fis };

// "fll" / "fis" from a file name's extension; throws InputError otherwise.
FuzzyFormat fuzzy_format_of_path(const std::string& path);

struct FuzzyRange {
  double min = 0.0, max = 0.0;
};

class FuzzySystem {
 public:
  // Throws InputError "origin: line N: ..." naming what was expected.
  static FuzzySystem parse(std::string_view text, FuzzyFormat format, const std::string& origin);
  // Takes a configured engine (e.g. an edited clone); checks it as parse does.
  static FuzzySystem from_engine(std::unique_ptr<fl::Engine> engine, const std::string& origin);

  FuzzySystem(const FuzzySystem& other);
  FuzzySystem& operator=(const FuzzySystem& other);
  FuzzySystem(FuzzySystem&&) noexcept;
  FuzzySystem& operator=(FuzzySystem&&) noexcept;
  ~FuzzySystem();

  std::string to_fll() const;
  std::string to_fis() const;
  // Where writing .fis changes the behaviour (a centroid resolution other
  // than MATLAB's 101, a default other than the range middle, ...): one
  // sentence per difference; empty when MATLAB computes what sptune does.
  std::vector<std::string> fis_differences() const;

  const std::string& origin() const { return origin_; }
  const fl::Engine& engine() const { return *engine_; }
  std::unique_ptr<fl::Engine> clone_engine() const;

  std::size_t input_count() const;
  std::size_t output_count() const;
  std::string input_name(std::size_t i) const;
  std::string output_name(std::size_t i) const;
  FuzzyRange input_range(std::size_t i) const;
  // The range as a MATLAB user wrote it (universe()).
  FuzzyRange output_range(std::size_t i) const;
  // What output i gives where no rule fires (NaN unless the system says).
  double output_default(std::size_t i) const;

 private:
  FuzzySystem(std::unique_ptr<fl::Engine> engine, std::string origin);
  std::unique_ptr<fl::Engine> engine_;
  std::string origin_;
};

// A variable's universe as written: its range, except that an output held as
// Centroid 101 (how a .fis centroid output is held) is narrowed back by half
// a sampling step on each side, to the range MATLAB samples end to end.
FuzzyRange universe(const fl::Variable& v);

// fuzzylite's own Engine::process() on a private copy of a system: the
// reference the compiled evaluator is tested against. Not for control loops
// (it allocates and is many times slower).
class FuzzyReference {
 public:
  explicit FuzzyReference(const FuzzySystem& system);
  ~FuzzyReference();
  FuzzyReference(const FuzzyReference&) = delete;
  FuzzyReference& operator=(const FuzzyReference&) = delete;
  void process(std::span<const double> in, std::span<double> out);

 private:
  std::unique_ptr<fl::Engine> engine_;
};

}  // namespace sptune
