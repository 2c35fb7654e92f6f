#pragma once
// The plant integrator seen by the sampled loop: restarted at every control
// sample (the zero-order-held input jumps there), then advanced to the next
// sample, possibly through intermediate output times.
#include <string>

namespace sptune {

// The right-hand side. Return 0 on success, > 0 for a recoverable failure
// (an adaptive integrator retries with a smaller step), < 0 to stop.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int rhs(double t, const double* y, double* ydot) = 0;
};

class PlantIntegrator {
 public:
  virtual ~PlantIntegrator() = default;
  virtual void reset(OdeSystem& system, double t0, const double* y0) = 0;
  virtual bool advance(double t_out, double* y) = 0;
  virtual const std::string& last_error() const = 0;
  virtual long rhs_evaluations() const = 0;  // cumulative since construction
};

}  // namespace sptune
