#pragma once
// A reusable SUNDIALS CVODE instance for an ODE y' = f(t, y) of fixed size.
// CVODE integrates the change of y since the last restart, so the relative
// tolerance applies to the motion within an interval, not to y itself.
// Built once per worker thread and reset per simulation and at every control
// sample where the input jumps (history must not carry across a jump). All the
// SUNDIALS-version-specific calls live in the .cpp (the SUNContext signature
// changes in 7.x).
#include <memory>
#include <string>
#include <vector>

#include "lib/sim/plant_integrator.hpp"

namespace sptune {


enum class CvodeMethod { adams, bdf };

// How each restarted interval takes its first step: CVODE's own estimate
// (cvHin, a few right-hand-side evaluations every sample), or the first step
// the previous interval of this run succeeded with (the intervals of a
// sampled loop are alike, so that step is already tuned).
enum class CvodeFirstStep { estimate, learnt };

struct CvodeOptions {
  CvodeMethod method = CvodeMethod::adams;  // non-stiff plant: Adams + fixed-point iteration
  double rtol = 1e-8;
  double atol = 1e-10;
  std::vector<double> atol_per_state;  // empty: `atol` for every state; else one per state
  long max_steps = 100000;  // per advance() call
  double max_step = 0.0;    // 0 = no limit
  CvodeFirstStep first_step = CvodeFirstStep::learnt;
  void validate(int size) const;  // throws InputError naming the field
};

class CvodeIntegrator final : public PlantIntegrator {
 public:
  CvodeIntegrator(int size, const CvodeOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void begin_run() override;
  // Restart at (t0, y0) with `system` as the right-hand side (CVodeReInit),
  // order 1 again, with a stop time at t_stop.
  void reset(OdeSystem& system, double t0, const double* y0, double t_stop) override;
  // Keep the multistep history; only move the stop time.
  void extend(double t_stop) override;
  // Integrate to exactly t_out (never past the stop time) and copy y(t_out).
  // Returns false on a CVODE failure; `last_error()` says which.
  bool advance(double t_out, double* y) override;

  const std::string& last_error() const override { return error_; }
  IntegratorStats stats() const override;  // cumulative since construction
  int size() const { return size_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_;
  std::string error_;
};

}  // namespace sptune
