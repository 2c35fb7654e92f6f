#include "lib/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "lib/config/input_error.hpp"
#include "lib/sim/sundials_context.hpp"

namespace sptune {

void CvodeOptions::validate(int size) const {
  if (!(rtol > 0.0) || !std::isfinite(rtol)) throw InputError("cvode options: rtol", "must be > 0");
  if (!(atol > 0.0) || !std::isfinite(atol)) throw InputError("cvode options: atol", "must be > 0");
  if (!atol_per_state.empty() && static_cast<int>(atol_per_state.size()) != size)
    throw InputError("cvode options: atol_per_state", "needs one tolerance per state (" + std::to_string(size) + ")");
  for (double a : atol_per_state)
    if (!(a > 0.0) || !std::isfinite(a)) throw InputError("cvode options: atol_per_state", "every entry must be > 0");
  if (max_steps < 1) throw InputError("cvode options: max_steps", "must be >= 1");
  if (!(max_step >= 0.0) || !std::isfinite(max_step)) throw InputError("cvode options: max_step", "must be >= 0");
}

struct CvodeIntegrator::Impl {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  SUNNonlinearSolver nls = nullptr;
  OdeSystem* system = nullptr;
  CvodeOptions options;
  IntegratorStats closed;      // intervals already finished (CVodeReInit zeroes CVODE's counters)
  bool open = false;           // an interval is being integrated
  bool first_advance = false;  // no step taken since the last restart
  double learnt_h0 = 0.0;      // 0: let CVODE estimate

  // CVODE integrates the change d = y - base since the restart, so that its
  // relative tolerance applies to the motion within the interval (micrometres)
  // rather than to the pose (about a metre): the tracking errors the metrics
  // measure are of the size of that motion, not of the pose.
  std::vector<double> base, absolute;

  static int rhs(realtype t, N_Vector d, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    const double* dv = N_VGetArrayPointer(d);
    for (std::size_t i = 0; i < self->base.size(); ++i) self->absolute[i] = self->base[i] + dv[i];
    return self->system->rhs(t, self->absolute.data(), N_VGetArrayPointer(ydot));
  }

  // CVODE's counters since the last CVodeReInit.
  IntegratorStats since_restart() const {
    IntegratorStats s;
    long nsetups = 0, nfe_ls = 0, nje = 0;
    int qlast = 0, qcur = 0;
    realtype hinused = 0, hlast = 0, hcur = 0, tcur = 0;
    CVodeGetIntegratorStats(mem, &s.steps, &s.rhs_evals, &nsetups, &s.error_test_failures, &qlast, &qcur, &hinused,
                            &hlast, &hcur, &tcur);
    CVodeGetNonlinSolvStats(mem, &s.nonlinear_iterations, &s.nonlinear_failures);
    if (ls) {
      CVodeGetNumJacEvals(mem, &nje);
      CVodeGetNumLinRhsEvals(mem, &nfe_ls);
    }
    s.jacobian_evals = nje;
    s.rhs_evals += nfe_ls;
    return s;
  }

  // Before a restart: bank the finished interval's counters.
  void close_interval() {
    if (!open) return;
    int q = 0;
    CVodeGetLastOrder(mem, &q);
    closed.order_sum += q;
    closed += since_restart();  // its restart and order counts are zero
    open = false;
  }

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (abstol) N_VDestroy(abstol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CvodeIntegrator::CvodeIntegrator(int size, const CvodeOptions& options) : impl_(std::make_unique<Impl>()), size_(size) {
  if (size < 1) throw std::invalid_argument("CvodeIntegrator: size must be >= 1");
  options.validate(size);
  Impl& m = *impl_;
  m.options = options;
  m.ctx = make_sundials_context();
  m.base.assign(static_cast<std::size_t>(size), 0.0);
  m.absolute.assign(static_cast<std::size_t>(size), 0.0);
  m.y = N_VNew_Serial(size, m.ctx);
  m.abstol = N_VNew_Serial(size, m.ctx);
  if (!m.y || !m.abstol) throw std::runtime_error("CVODE allocation failed");
  N_VConst(0.0, m.y);
  for (int i = 0; i < size; ++i)
    N_VGetArrayPointer(m.abstol)[i] =
        options.atol_per_state.empty() ? options.atol : options.atol_per_state[static_cast<std::size_t>(i)];
  m.mem = CVodeCreate(options.method == CvodeMethod::adams ? CV_ADAMS : CV_BDF, m.ctx);
  if (!m.mem) throw std::runtime_error("CVODE allocation failed");
  if (CVodeInit(m.mem, &Impl::rhs, 0.0, m.y) != CV_SUCCESS) throw std::runtime_error("CVodeInit failed");
  CVodeSetUserData(m.mem, &m);
  CVodeSVtolerances(m.mem, options.rtol, m.abstol);
  CVodeSetMaxNumSteps(m.mem, options.max_steps);
  if (options.max_step > 0.0) CVodeSetMaxStep(m.mem, options.max_step);
  if (options.method == CvodeMethod::adams) {
    m.nls = SUNNonlinSol_FixedPoint(m.y, 0, m.ctx);
    CVodeSetNonlinearSolver(m.mem, m.nls);
  } else {
    m.a = SUNDenseMatrix(size, size, m.ctx);
    m.ls = SUNLinSol_Dense(m.y, m.a, m.ctx);
    CVodeSetLinearSolver(m.mem, m.ls, m.a);
  }
  // The fixed-point iteration stops once its correction is below 0.3 of the
  // local error test (CVODE's default 0.1): one iteration per step instead of
  // two here, at no measurable cost in accuracy (docs/simulation.md).
  if (options.method == CvodeMethod::adams) CVodeSetNonlinConvCoef(m.mem, 0.3);
  // Failures are reported through advance()'s return value, not printed.
  CVodeSetErrFile(m.mem, nullptr);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::begin_run() { impl_->learnt_h0 = 0.0; }

void CvodeIntegrator::reset(OdeSystem& system, double t0, const double* y0, double t_stop) {
  Impl& m = *impl_;
  m.close_interval();
  m.system = &system;
  std::memcpy(m.base.data(), y0, sizeof(double) * static_cast<std::size_t>(size_));
  N_VConst(0.0, m.y);
  CVodeReInit(m.mem, t0, m.y);
  // 0 asks CVODE to estimate (its default); otherwise the learnt step.
  CVodeSetInitStep(m.mem, m.options.first_step == CvodeFirstStep::learnt ? m.learnt_h0 : 0.0);
  CVodeSetStopTime(m.mem, t_stop);
  ++m.closed.restarts;
  m.open = true;
  m.first_advance = true;
  error_.clear();
}

void CvodeIntegrator::extend(double t_stop) {
  Impl& m = *impl_;
  int q = 0;
  CVodeGetLastOrder(m.mem, &q);
  m.closed.order_sum += q;
  ++m.closed.continued;
  CVodeSetStopTime(m.mem, t_stop);
}

bool CvodeIntegrator::advance(double t_out, double* y) {
  Impl& m = *impl_;
  realtype t = 0.0;
  int flag = CV_SUCCESS;
  if (m.first_advance && m.options.first_step == CvodeFirstStep::learnt) {
    // One step alone, to read the size it was taken with (after any error
    // test failures): the next interval starts with that step instead of
    // estimating its own. Growing it (e.g. taking CVODE's proposal for the
    // second step) caused more failures than it saved, measured.
    flag = CVode(m.mem, t_out, m.y, &t, CV_ONE_STEP);
    if (flag >= 0) {
      realtype h = 0.0;
      CVodeGetLastStep(m.mem, &h);
      m.learnt_h0 = h;
    }
  }
  m.first_advance = false;
  if (flag >= 0) flag = CVode(m.mem, t_out, m.y, &t, CV_NORMAL);
  const double* d = N_VGetArrayPointer(m.y);
  for (int i = 0; i < size_; ++i) y[i] = m.base[static_cast<std::size_t>(i)] + d[i];
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    error_ = std::string("CVODE failed: ") + (name ? name : "unknown flag");
    std::free(name);
    return false;
  }
  return true;
}

IntegratorStats CvodeIntegrator::stats() const {
  const Impl& m = *impl_;
  IntegratorStats s = m.closed;
  if (m.open) s += m.since_restart();
  return s;
}

}  // namespace sptune
