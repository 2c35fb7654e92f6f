#pragma once
// An adaptive explicit Runge-Kutta plant integrator from SUNDIALS ARKODE
// (ERKStep: Dormand-Prince 5(4) or Bogacki-Shampine 3(2), with their error
// control and dense output). A one-step method keeps no history, so the
// restart at every control sample, where the held input jumps, costs nothing
// beyond the step itself: ERKStepReset moves the solution, and each interval
// starts with the step the previous one ended with (the intervals of a
// sampled loop are alike). Like CvodeIntegrator it integrates the change of
// the state since the restart, so the relative tolerance applies to the
// motion within a sample. Built once per worker thread.
#include <memory>
#include <string>
#include <vector>

#include "lib/sim/plant_integrator.hpp"

namespace sptune {

enum class ErkTable { dormand_prince, bogacki_shampine };

struct ArkodeErkOptions {
  ErkTable table = ErkTable::dormand_prince;
  double rtol = 1e-4;
  std::vector<double> atol_per_state;  // one per state
  long max_steps = 100000;             // per advance() call
  // Accurate values inside an interval (advance() to a time short of the
  // stop time); without, every step costs one RHS evaluation less.
  bool dense_output = true;
  void validate(int size) const;       // throws InputError naming the field
};

class ArkodeErkIntegrator final : public PlantIntegrator {
 public:
  ArkodeErkIntegrator(int size, const ArkodeErkOptions& options);
  ~ArkodeErkIntegrator() override;
  ArkodeErkIntegrator(const ArkodeErkIntegrator&) = delete;
  ArkodeErkIntegrator& operator=(const ArkodeErkIntegrator&) = delete;

  void begin_run() override;
  void reset(OdeSystem& system, double t0, const double* y0, double t_stop) override;
  void extend(double t_stop) override;
  bool advance(double t_out, double* y) override;
  const std::string& last_error() const override { return error_; }
  IntegratorStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_;
  std::string error_;
};

}  // namespace sptune
