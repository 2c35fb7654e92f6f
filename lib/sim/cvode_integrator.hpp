#pragma once
// A reusable SUNDIALS CVODE instance for an ODE y' = f(t, y) of fixed size.
// Built once per worker thread and reset per simulation and per control
// sample (the input jumps there, so history must not carry across). All the
// SUNDIALS-version-specific calls live in the .cpp (the SUNContext signature
// changes in 7.x).
#include <memory>
#include <string>

#include "lib/sim/plant_integrator.hpp"

namespace sptune {


enum class CvodeMethod { adams, bdf };

struct CvodeOptions {
  CvodeMethod method = CvodeMethod::adams;  // non-stiff plant: Adams + fixed-point iteration
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 100000;  // per advance() call
  double max_step = 0.0;    // 0 = no limit
  void validate() const;    // throws InputError naming the field
};

struct CvodeStats {
  long steps = 0;
  long rhs_evals = 0;
  long resets = 0;
};

class CvodeIntegrator final : public PlantIntegrator {
 public:
  CvodeIntegrator(int size, const CvodeOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Restart at (t0, y0) with `system` as the right-hand side (CVodeReInit).
  void reset(OdeSystem& system, double t0, const double* y0) override;
  // Integrate to exactly t_out (stop time, no overshoot) and copy y(t_out).
  // Returns false on a CVODE failure; `last_error()` says which.
  bool advance(double t_out, double* y) override;

  const std::string& last_error() const override { return error_; }
  long rhs_evaluations() const override { return stats().rhs_evals; }
  CvodeStats stats() const;  // cumulative since construction
  int size() const { return size_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_;
  std::string error_;
};

}  // namespace sptune
