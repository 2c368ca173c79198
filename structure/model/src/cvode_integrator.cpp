// RAII wrapper around CVODE (SUNDIALS 6.4); see cvode_integrator.hpp.
#include "cosim/structure/cvode_integrator.hpp"

#include "band_jacobian.hpp"
#include "guarded_rhs.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>

namespace cosim::structure {

namespace {

std::string flag_name(long flag) { return take_flag_name(CVodeGetReturnFlagName(flag), "CV_UNKNOWN"); }

}  // namespace

struct CvodeIntegrator::Impl {
  OdeSystem& system;
  CvodeSettings settings;
  int n;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr, ewt = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  GuardedRhs call_rhs;
  BandJacobian jacobian;
  long jacobian_rhs_offset = 0;  // Jacobian RHS calls of the run a restart continues

  Impl(OdeSystem& s, const CvodeSettings& st) : system(s), settings(st), n(s.size()), call_rhs(s), jacobian(s) {}
  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    for (N_Vector v : {y, atol, ewt})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }

  void check(int flag, const char* call) const { call_rhs.check(flag, call, flag_name); }

  static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* user) {
    return static_cast<Impl*>(user)->call_rhs(t, N_VGetArrayPointer(yv), N_VGetArrayPointer(ydot));
  }

  // The band Jacobian by differences (band_jacobian.hpp), CVODE's error weights and step.
  static int band_jacobian(realtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector,
                           N_Vector) {
    auto* self = static_cast<Impl*>(user);
    if (CVodeGetErrWeights(self->mem, self->ewt) < 0) return -1;
    realtype h = 0.0;
    CVodeGetCurrentStep(self->mem, &h);
    return self->jacobian.evaluate([&](const double* y, double* f) { return self->call_rhs(t, y, f); },
                                   N_VGetArrayPointer(yv), N_VGetArrayPointer(fy), N_VGetArrayPointer(self->ewt), h, J);
  }

  void create(double t0, const std::vector<double>& y0) {
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    y = N_VNew_Serial(n, ctx);
    atol = N_VNew_Serial(n, ctx);
    ewt = N_VNew_Serial(n, ctx);
    if (!y || !atol || !ewt) throw CvodeError("N_VNew_Serial failed", "CV_MEM_FAIL");
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y));
    std::copy(settings.absolute_tolerance.begin(), settings.absolute_tolerance.end(), N_VGetArrayPointer(atol));
    mem = CVodeCreate(CV_BDF, ctx);
    if (!mem) throw CvodeError("CVodeCreate failed", "CV_MEM_FAIL");
    check(CVodeSetErrHandlerFn(mem, &GuardedRhs::error_handler, &call_rhs), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, &Impl::rhs, t0, y), "CVodeInit");
    check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    check(CVodeSVtolerances(mem, settings.relative_tolerance, atol), "CVodeSVtolerances");
    check(CVodeSetMaxNumSteps(mem, settings.max_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetMaxOrd(mem, settings.max_order), "CVodeSetMaxOrd");
    if (settings.max_step > 0.0) check(CVodeSetMaxStep(mem, settings.max_step), "CVodeSetMaxStep");
    if (settings.linear_solver == CvodeSettings::LinearSolver::band) {
      const int mu = system.upper_bandwidth(), ml = system.lower_bandwidth();
      A = SUNBandMatrix(n, mu, ml, ctx);
      if (!A) throw CvodeError("SUNBandMatrix failed", "CV_MEM_FAIL");
      LS = SUNLinSol_Band(y, A, ctx);
      if (!LS) throw CvodeError("SUNLinSol_Band failed", "CV_MEM_FAIL");
      check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
      check(CVodeSetJacFn(mem, &Impl::band_jacobian), "CVodeSetJacFn");
    } else {
      A = SUNDenseMatrix(n, n, ctx);
      if (!A) throw CvodeError("SUNDenseMatrix failed", "CV_MEM_FAIL");
      LS = SUNLinSol_Dense(y, A, ctx);
      if (!LS) throw CvodeError("SUNLinSol_Dense failed", "CV_MEM_FAIL");
      check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");  // CVODE's own difference Jacobian
    }
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, double t0, const std::vector<double>& y0,
                                 const CvodeSettings& settings)
    : impl_(std::make_unique<Impl>(system, settings)), t_(t0) {
  check_start(system, y0, settings.absolute_tolerance, "CvodeIntegrator");
  impl_->create(t0, y0);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::advance_to(double t_end, long step) {
  auto& m = *impl_;
  check_end_time(t_, t_end, step, "CVODE", "CV_ILL_INPUT");
  m.call_rhs.clear();
  int flag = CVodeSetStopTime(m.mem, t_end);
  if (flag >= 0) {
    realtype t_reached = t_;
    flag = CVode(m.mem, t_end, m.y, &t_reached, CV_NORMAL);
    if (flag >= 0) {
      t_ = t_end;  // CV_TSTOP_RETURN: exactly at the stop time
      return;
    }
    CVodeGetCurrentTime(m.mem, &t_reached);
    std::ostringstream o;
    o.precision(10);
    o << "CVODE failed with " << flag_name(flag) << " at coupling step " << step << ", t = " << t_reached
      << " s (advancing to " << t_end << " s)" << m.call_rhs.reason();
    throw CvodeError(o.str(), flag_name(flag));
  }
  std::ostringstream o;
  o << "CVodeSetStopTime failed with " << flag_name(flag) << " at coupling step " << step << ", t = " << t_ << " s";
  throw CvodeError(o.str(), flag_name(flag));
}

void CvodeIntegrator::reinit(double t0, const std::vector<double>& y0) {
  auto& m = *impl_;
  if (static_cast<int>(y0.size()) != m.n) throw std::invalid_argument("CvodeIntegrator::reinit: wrong state size");
  before_reinit_ = stats();
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y));
  m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  t_ = t0;
}

void CvodeIntegrator::continue_counts(const CvodeStats& before) {
  before_reinit_ = before;
  impl_->jacobian_rhs_offset = before.jac_rhs_evals - impl_->jacobian.rhs_evals();
}

const double* CvodeIntegrator::state() const { return N_VGetArrayPointer(impl_->y); }

int CvodeIntegrator::size() const { return impl_->n; }

CvodeStats CvodeIntegrator::stats() const {
  CvodeStats s = counters_since_reinit();
  const CvodeStats& b = before_reinit_;
  s.steps += b.steps, s.rhs_evals += b.rhs_evals, s.jac_evals += b.jac_evals, s.newton_iters += b.newton_iters;
  s.newton_fails += b.newton_fails, s.error_test_fails += b.error_test_fails;
  // counted by the Jacobian routine itself, never reset
  s.jac_rhs_evals = impl_->jacobian.rhs_evals() + impl_->jacobian_rhs_offset;
  return s;
}

CvodeStats CvodeIntegrator::counters_since_reinit() const {
  auto& m = *impl_;
  CvodeStats s;
  m.check(CVodeGetNumSteps(m.mem, &s.steps), "CVodeGetNumSteps");
  m.check(CVodeGetNumRhsEvals(m.mem, &s.rhs_evals), "CVodeGetNumRhsEvals");
  m.check(CVodeGetNumJacEvals(m.mem, &s.jac_evals), "CVodeGetNumJacEvals");
  m.check(CVodeGetNumNonlinSolvIters(m.mem, &s.newton_iters), "CVodeGetNumNonlinSolvIters");
  m.check(CVodeGetNumNonlinSolvConvFails(m.mem, &s.newton_fails), "CVodeGetNumNonlinSolvConvFails");
  m.check(CVodeGetNumErrTestFails(m.mem, &s.error_test_fails), "CVodeGetNumErrTestFails");
  m.check(CVodeGetLastOrder(m.mem, &s.last_order), "CVodeGetLastOrder");
  m.check(CVodeGetLastStep(m.mem, &s.last_step), "CVodeGetLastStep");
  s.jac_rhs_evals = m.jacobian.rhs_evals();
  return s;
}

}  // namespace cosim::structure
