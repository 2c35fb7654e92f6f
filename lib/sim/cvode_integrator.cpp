#include "lib/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "lib/config/input_error.hpp"

namespace sptune {

void CvodeOptions::validate() const {
  if (!(rtol > 0.0) || !std::isfinite(rtol)) throw InputError("cvode options: rtol", "must be > 0");
  if (!(atol > 0.0) || !std::isfinite(atol)) throw InputError("cvode options: atol", "must be > 0");
  if (max_steps < 1) throw InputError("cvode options: max_steps", "must be >= 1");
  if (!(max_step >= 0.0) || !std::isfinite(max_step)) throw InputError("cvode options: max_step", "must be >= 0");
}

struct CvodeIntegrator::Impl {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  SUNNonlinearSolver nls = nullptr;
  OdeSystem* system = nullptr;
  long resets = 0;
  long steps_before = 0;  // CVodeReInit zeroes CVODE's counters: keep the totals
  long rhs_before = 0;
  CvodeOptions options;

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    return self->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  }

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CvodeIntegrator::CvodeIntegrator(int size, const CvodeOptions& options) : impl_(std::make_unique<Impl>()), size_(size) {
  options.validate();
  if (size < 1) throw std::invalid_argument("CvodeIntegrator: size must be >= 1");
  Impl& m = *impl_;
  m.options = options;
#if SUNDIALS_VERSION_MAJOR >= 7
  if (SUNContext_Create(SUN_COMM_NULL, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
#else
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
#endif
  m.y = N_VNew_Serial(size, m.ctx);
  N_VConst(0.0, m.y);
  m.mem = CVodeCreate(options.method == CvodeMethod::adams ? CV_ADAMS : CV_BDF, m.ctx);
  if (!m.y || !m.mem) throw std::runtime_error("CVODE allocation failed");
  if (CVodeInit(m.mem, &Impl::rhs, 0.0, m.y) != CV_SUCCESS) throw std::runtime_error("CVodeInit failed");
  CVodeSetUserData(m.mem, &m);
  CVodeSStolerances(m.mem, options.rtol, options.atol);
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
  // Failures are reported through advance()'s return value, not printed.
  CVodeSetErrFile(m.mem, nullptr);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(OdeSystem& system, double t0, const double* y0) {
  Impl& m = *impl_;
  m.system = &system;
  long steps = 0, rhs = 0;
  CVodeGetNumSteps(m.mem, &steps);
  CVodeGetNumRhsEvals(m.mem, &rhs);
  m.steps_before += steps;
  m.rhs_before += rhs;
  std::memcpy(N_VGetArrayPointer(m.y), y0, sizeof(double) * static_cast<std::size_t>(size_));
  CVodeReInit(m.mem, t0, m.y);
  ++m.resets;
  error_.clear();
}

bool CvodeIntegrator::advance(double t_out, double* y) {
  Impl& m = *impl_;
  CVodeSetStopTime(m.mem, t_out);
  realtype t = 0.0;
  const int flag = CVode(m.mem, t_out, m.y, &t, CV_NORMAL);
  std::memcpy(y, N_VGetArrayPointer(m.y), sizeof(double) * static_cast<std::size_t>(size_));
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    error_ = std::string("CVODE failed: ") + (name ? name : "unknown flag");
    std::free(name);
    return false;
  }
  return true;
}

CvodeStats CvodeIntegrator::stats() const {
  CvodeStats s;
  CVodeGetNumSteps(impl_->mem, &s.steps);
  CVodeGetNumRhsEvals(impl_->mem, &s.rhs_evals);
  s.steps += impl_->steps_before;
  s.rhs_evals += impl_->rhs_before;
  s.resets = impl_->resets;
  return s;
}

}  // namespace sptune
