#pragma once
// The plant integrator seen by the sampled loop: restarted at every control
// sample where the zero-order-held input jumps, continued where it did not,
// then advanced to the next sample, possibly through intermediate output
// times.
#include <string>

namespace sptune {

// The right-hand side. Return 0 on success, > 0 for a recoverable failure
// (an adaptive integrator retries with a smaller step), < 0 to stop.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int rhs(double t, const double* y, double* ydot) = 0;
};

// Where an integrator's work goes, cumulative since construction. The
// fixed-step path fills only rhs_evals, steps and restarts.
struct IntegratorStats {
  long rhs_evals = 0;            // every call of the right-hand side, Jacobian quotients included
  long steps = 0;
  long restarts = 0;             // intervals begun afresh (the input jumped)
  long continued = 0;            // intervals continued without a restart (the input held)
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long jacobian_evals = 0;
  long order_sum = 0;            // method order reached at the end of each interval, summed
  IntegratorStats& operator+=(const IntegratorStats& o) {
    rhs_evals += o.rhs_evals;
    steps += o.steps;
    restarts += o.restarts;
    continued += o.continued;
    error_test_failures += o.error_test_failures;
    nonlinear_iterations += o.nonlinear_iterations;
    nonlinear_failures += o.nonlinear_failures;
    jacobian_evals += o.jacobian_evals;
    order_sum += o.order_sum;
    return *this;
  }
  IntegratorStats operator-(const IntegratorStats& o) const {
    return {rhs_evals - o.rhs_evals,        steps - o.steps,
            restarts - o.restarts,          continued - o.continued,
            error_test_failures - o.error_test_failures, nonlinear_iterations - o.nonlinear_iterations,
            nonlinear_failures - o.nonlinear_failures,   jacobian_evals - o.jacobian_evals,
            order_sum - o.order_sum};
  }
};

class PlantIntegrator {
 public:
  virtual ~PlantIntegrator() = default;
  // A new simulation begins: forget what earlier ones taught (e.g. a learnt
  // first step), so that a run depends on its own inputs alone.
  virtual void begin_run() {}
  // Restart at (t0, y0): the input jumped at t0. advance() never steps past
  // t_stop (the next sample), where the input jumps again.
  virtual void reset(OdeSystem& system, double t0, const double* y0, double t_stop) = 0;
  // The input did not change at the last t_stop: go on without a restart
  // to the new t_stop (the solution is as smooth there as anywhere).
  virtual void extend(double t_stop) = 0;
  virtual bool advance(double t_out, double* y) = 0;
  virtual const std::string& last_error() const = 0;
  virtual IntegratorStats stats() const = 0;
  long rhs_evaluations() const { return stats().rhs_evals; }
};

}  // namespace sptune
