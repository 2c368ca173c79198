// FixedStepIntegrator: fixed-step Runge-Kutta with ARKODE's tables (SUNDIALS 6.4); see fixed_step_integrator.hpp.
#include "cosim/structure/fixed_step_integrator.hpp"

#include "band_jacobian.hpp"
#include "guarded_rhs.hpp"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>

namespace cosim::structure {

namespace {

std::string flag_name(long flag) { return take_flag_name(ARKStepGetReturnFlagName(flag), "ARK_UNKNOWN"); }

using Table = FixedStepSettings::Table;

ARKODE_DIRKTableID implicit_table(Table table) {
  return table == Table::esdirk3  ? ARKODE_ARK324L2SA_DIRK_4_2_3
         : table == Table::trbdf2 ? ARKODE_TRBDF2_3_3_2
                                  : ARKODE_DIRK_NONE;
}

ARKODE_ERKTableID explicit_table(Table table) {
  return table == Table::rk2 ? ARKODE_HEUN_EULER_2_1_2 : table == Table::rk3 ? ARKODE_KNOTH_WOLKE_3_3 : ARKODE_ERK_NONE;
}

}  // namespace

std::string table_name(Table table) {
  switch (table) {
    case Table::rk2:
      return "rk2";
    case Table::rk3:
      return "rk3";
    case Table::trbdf2:
      return "trbdf2";
    case Table::esdirk3:
      return "esdirk3";
  }
  return "?";
}

bool is_implicit(Table table) { return table == Table::trbdf2 || table == Table::esdirk3; }

struct FixedStepIntegrator::Impl {
  OdeSystem& system;
  FixedStepSettings settings;
  int n;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  SUNMatrix A = nullptr;
  SUNMatrix window_jacobian = nullptr;  // df/dy at the start of the windows from window_t, window_y
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  void* mem = nullptr;
  // Explicit tables: ARKODE's Butcher table, stepped here (explicit_substep).
  ARKodeButcherTable erk = nullptr;
  std::vector<double> stage_rates, stage_state;  // the stages' f (stages x n), a stage's y
  IntegratorStats explicit_counts;               // steps and RHS calls since the window's start
  GuardedRhs call_rhs;
  BandJacobian jacobian;
  bool jacobian_kept = false;  // window_jacobian belongs to (window_t, window_y)
  double window_t = 0.0, h = 0.0;
  std::vector<double> window_y, f0, weights;
  bool window_start = false;  // the next Jacobian request is the window's first
  long jacobians = 0, jacobian_f0_evals = 0;
  IntegratorStats before_reinit;  // ARKODE's counts before the last ARKStepReInit
  long jacobian_rhs_offset = 0;   // Jacobian RHS calls of the run a restart continues

  Impl(OdeSystem& s, const FixedStepSettings& st)
      : system(s), settings(st), n(s.size()), call_rhs(s), jacobian(s), f0(n), weights(n) {}
  ~Impl() {
    if (erk) ARKodeButcherTable_Free(erk);
    if (mem) ARKStepFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    for (SUNMatrix M : {A, window_jacobian})
      if (M) SUNMatDestroy(M);
    for (N_Vector v : {y, atol})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }

  void check(int flag, const char* call) const { call_rhs.check(flag, call, flag_name); }

  static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* user) {
    return static_cast<Impl*>(user)->call_rhs(t, N_VGetArrayPointer(yv), N_VGetArrayPointer(ydot));
  }

  // A fixed number of Newton iterations: "converged" after the K-th, whatever the correction.
  static int fixed_count_test(SUNNonlinearSolver nls, N_Vector, N_Vector, realtype, N_Vector, void* user) {
    int m = 0;
    if (SUNNonlinSolGetCurIter(nls, &m) != SUN_NLS_SUCCESS) return -1;
    return m + 1 >= static_cast<Impl*>(user)->settings.newton_iterations ? SUN_NLS_SUCCESS : SUN_NLS_CONTINUE;
  }

  // The error weights 1 / (rtol |y_i| + atol_i), ARKODE's, for the difference increments.
  void set_weights(const double* yv) {
    const double* a = N_VGetArrayPointer(atol);
    for (int i = 0; i < n; ++i) weights[i] = 1.0 / (settings.relative_tolerance * std::abs(yv[i]) + a[i]);
  }

  // Difference Jacobian at yv (restored on return) with f(t, yv) = fy; the
  // warm start of the system is left as it was, so that the Newton solves
  // after it start alike whether or not the Jacobian was computed.
  int fresh_jacobian(double t, double* yv, const double* fy, SUNMatrix J) {
    const std::vector<double> warm = system.warm_start();
    set_weights(yv);
    const int r = jacobian.evaluate([&](const double* yy, double* f) { return call_rhs(t, yy, f); }, yv, fy,
                                    weights.data(), h, J);
    system.restore_warm_start(warm);
    ++jacobians;
    return r;
  }

  static int band_jacobian(realtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector,
                           N_Vector) {
    auto* self = static_cast<Impl*>(user);
    if (!self->window_start) return self->fresh_jacobian(t, N_VGetArrayPointer(yv), N_VGetArrayPointer(fy), J);
    // The window's first request: the Jacobian at the window's start state,
    // whatever the stage predictor ARKODE asks at, kept for the windows that
    // start from the same state.
    self->window_start = false;
    if (!self->jacobian_kept) {
      const std::vector<double> warm = self->system.warm_start();
      const int r = self->call_rhs(self->window_t, self->window_y.data(), self->f0.data());
      ++self->jacobian_f0_evals;
      self->system.restore_warm_start(warm);
      if (r != 0) return r;
      if (int rj = self->fresh_jacobian(self->window_t, self->window_y.data(), self->f0.data(), self->window_jacobian))
        return rj;
      self->jacobian_kept = true;
    }
    return SUNMatCopy(self->window_jacobian, J) == SUNMAT_SUCCESS ? 0 : -1;
  }

  void create(double t0, const std::vector<double>& y0) {
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    y = N_VNew_Serial(n, ctx);
    atol = N_VNew_Serial(n, ctx);
    if (!y || !atol) throw IntegratorError("N_VNew_Serial failed", "ARK_MEM_FAIL");
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y));
    std::copy(settings.absolute_tolerance.begin(), settings.absolute_tolerance.end(), N_VGetArrayPointer(atol));
    const bool implicit = is_implicit(settings.table);
    if (!implicit) {
      erk = ARKodeButcherTable_LoadERK(explicit_table(settings.table));
      if (!erk) throw IntegratorError("ARKodeButcherTable_LoadERK failed", "ARK_MEM_FAIL");
      stage_rates.assign(static_cast<std::size_t>(erk->stages) * n, 0.0);
      stage_state.assign(n, 0.0);
      return;
    }
    mem = implicit ? ARKStepCreate(nullptr, &Impl::rhs, t0, y, ctx) : ARKStepCreate(&Impl::rhs, nullptr, t0, y, ctx);
    if (!mem) throw IntegratorError("ARKStepCreate failed", "ARK_MEM_FAIL");
    check(ARKStepSetErrHandlerFn(mem, &GuardedRhs::error_handler, &call_rhs), "ARKStepSetErrHandlerFn");
    check(ARKStepSetUserData(mem, this), "ARKStepSetUserData");
    check(ARKStepSVtolerances(mem, settings.relative_tolerance, atol), "ARKStepSVtolerances");
    check(ARKStepSetTableNum(mem, implicit_table(settings.table), explicit_table(settings.table)),
          "ARKStepSetTableNum");
    if (!implicit) return;
    NLS = SUNNonlinSol_Newton(y, ctx);
    if (!NLS) throw IntegratorError("SUNNonlinSol_Newton failed", "ARK_MEM_FAIL");
    check(ARKStepSetNonlinearSolver(mem, NLS), "ARKStepSetNonlinearSolver");
    if (settings.newton_iterations > 0) {
      check(SUNNonlinSolSetConvTestFn(NLS, &Impl::fixed_count_test, this), "SUNNonlinSolSetConvTestFn");
      check(ARKStepSetMaxNonlinIters(mem, settings.newton_iterations), "ARKStepSetMaxNonlinIters");
    } else {
      check(ARKStepSetMaxNonlinIters(mem, settings.max_newton_iterations), "ARKStepSetMaxNonlinIters");
    }
    // A stage's f from its Newton solution, f = (z - z_pred) / gamma, instead of one more RHS call.
    check(ARKStepSetDeduceImplicitRhs(mem, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
    const int mu = system.upper_bandwidth(), ml = system.lower_bandwidth();
    A = SUNBandMatrix(n, mu, ml, ctx);
    window_jacobian = SUNBandMatrix(n, mu, ml, ctx);
    if (!A || !window_jacobian) throw IntegratorError("SUNBandMatrix failed", "ARK_MEM_FAIL");
    LS = SUNLinSol_Band(y, A, ctx);
    if (!LS) throw IntegratorError("SUNLinSol_Band failed", "ARK_MEM_FAIL");
    check(ARKStepSetLinearSolver(mem, LS, A), "ARKStepSetLinearSolver");
    check(ARKStepSetJacFn(mem, &Impl::band_jacobian), "ARKStepSetJacFn");
  }

  // One explicit Runge-Kutta step of length h from (t, y), in place:
  //   z_i = y + h sum_{j<i} A_ij k_j,  k_i = f(t + c_i h, z_i),  y += h sum_i b_i k_i,
  // ARKODE's table stepped without ARKODE's per-step work (error weights,
  // interpolation, step bookkeeping), which costs more than the two right-hand
  // sides of a Heun step on the C-9's 160 equations. Returns the RHS's flag.
  int explicit_substep(double t, double h) {
    double* yv = N_VGetArrayPointer(y);
    const int stages = erk->stages;
    for (int i = 0; i < stages; ++i) {
      const double* z = yv;
      if (i > 0) {
        double* zi = stage_state.data();
        std::copy(yv, yv + n, zi);
        for (int j = 0; j < i; ++j) {
          const double a = h * erk->A[i][j];
          if (a == 0.0) continue;
          const double* kj = &stage_rates[static_cast<std::size_t>(j) * n];
          for (int m = 0; m < n; ++m) zi[m] += a * kj[m];
        }
        z = zi;
      }
      ++explicit_counts.rhs_evals;
      if (int r = call_rhs(t + erk->c[i] * h, z, &stage_rates[static_cast<std::size_t>(i) * n])) return r;
    }
    for (int i = 0; i < stages; ++i) {
      const double w = h * erk->b[i];
      const double* ki = &stage_rates[static_cast<std::size_t>(i) * n];
      for (int m = 0; m < n; ++m) yv[m] += w * ki[m];
    }
    ++explicit_counts.steps;
    return 0;
  }

  IntegratorStats counters_since_reinit() const {
    if (erk) return explicit_counts;
    IntegratorStats s;
    long fe = 0, fi = 0;
    check(ARKStepGetNumSteps(mem, &s.steps), "ARKStepGetNumSteps");
    check(ARKStepGetNumRhsEvals(mem, &fe, &fi), "ARKStepGetNumRhsEvals");
    s.rhs_evals = fe + fi;
    check(ARKStepGetNumNonlinSolvIters(mem, &s.newton_iters), "ARKStepGetNumNonlinSolvIters");
    check(ARKStepGetNumNonlinSolvConvFails(mem, &s.newton_fails), "ARKStepGetNumNonlinSolvConvFails");
    check(ARKStepGetNumErrTestFails(mem, &s.error_test_fails), "ARKStepGetNumErrTestFails");
    return s;
  }
};

FixedStepIntegrator::FixedStepIntegrator(OdeSystem& system, double t0, const std::vector<double>& y0,
                                         const FixedStepSettings& settings)
    : impl_(std::make_unique<Impl>(system, settings)), t_(t0) {
  check_start(system, y0, settings.absolute_tolerance, "FixedStepIntegrator");
  if (settings.substeps < 1 || settings.max_substep < 0.0)
    throw std::invalid_argument("FixedStepIntegrator: substeps must be >= 1 and max_substep >= 0");
  impl_->create(t0, y0);
}

FixedStepIntegrator::~FixedStepIntegrator() = default;

void FixedStepIntegrator::advance_to(double t_end, long step) {
  auto& m = *impl_;
  check_end_time(t_, t_end, step, name(), "ARK_ILL_INPUT");
  m.call_rhs.clear();
  const double* y = N_VGetArrayPointer(m.y);
  if (m.jacobian_kept && !(m.window_t == t_ && std::equal(m.window_y.begin(), m.window_y.end(), y)))
    m.jacobian_kept = false;
  if (!m.jacobian_kept) m.window_t = t_, m.window_y.assign(y, y + m.n);
  m.window_start = true;
  const IntegratorStats before = m.counters_since_reinit();
  m.before_reinit.steps += before.steps, m.before_reinit.rhs_evals += before.rhs_evals;
  m.before_reinit.newton_iters += before.newton_iters, m.before_reinit.newton_fails += before.newton_fails;
  m.before_reinit.error_test_fails += before.error_test_fails;
  // A fresh start: no stage predictor, step counter or Jacobian age carried from the last window.
  if (m.erk) m.explicit_counts = IntegratorStats{};
  else
    m.check(ARKStepReInit(m.mem, nullptr, &Impl::rhs, t_, m.y), "ARKStepReInit");
  const double max_h = m.settings.max_substep;
  const int substeps = max_h > 0.0 ? std::max(1, static_cast<int>(std::ceil((t_end - t_) / max_h * (1.0 - 1e-12))))
                                   : m.settings.substeps;
  m.h = (t_end - t_) / substeps;
  double t = t_;
  for (int i = 0; i < substeps; ++i) {
    // The last substep ends exactly at t_end (the sum of the others may miss it by round-off).
    const double h = i + 1 < substeps ? m.h : t_end - t;
    if (m.erk) {
      if (const int r = m.explicit_substep(t, h)) {
        // As ARKODE reports them with a fixed step: a non-finite value cannot be
        // retried with a smaller step, and a model error stops the integration.
        const std::string flag = r > 0 ? "ARK_UNREC_RHSFUNC_ERR" : "ARK_RHSFUNC_FAIL";
        std::ostringstream o;
        o.precision(10);
        o << name() << " (" << substeps << " substeps) failed with " << flag << " at coupling step " << step
          << ", t = " << t << " s (advancing to " << t_end << " s)"
          << (r > 0 ? ": the right-hand side gave a non-finite value, and a fixed substep cannot shrink "
                      "(a substep beyond the method's stability limit, or a diverging model)"
                    : m.call_rhs.reason());
        throw IntegratorError(o.str(), flag);
      }
      t = i + 1 < substeps ? t + h : t_end;
      continue;
    }
    int flag = ARKStepSetFixedStep(m.mem, h);
    if (flag >= 0) flag = ARKStepEvolve(m.mem, t_end, m.y, &t, ARK_ONE_STEP);
    if (flag >= 0) continue;
    ARKStepGetCurrentTime(m.mem, &t);
    std::ostringstream o;
    o.precision(10);
    o << name() << " (" << substeps << " substeps) failed with " << flag_name(flag) << " at coupling step " << step
      << ", t = " << t << " s (advancing to " << t_end << " s)";
    o << m.call_rhs.reason();
    throw IntegratorError(o.str(), flag_name(flag));
  }
  t_ = t_end;
}

void FixedStepIntegrator::reinit(double t0, const std::vector<double>& y0) {
  auto& m = *impl_;
  if (static_cast<int>(y0.size()) != m.n) throw std::invalid_argument("FixedStepIntegrator::reinit: wrong state size");
  // Nothing else to reset: every window starts afresh (advance_to).
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y));
  t_ = t0;
}

const double* FixedStepIntegrator::state() const { return N_VGetArrayPointer(impl_->y); }

int FixedStepIntegrator::size() const { return impl_->n; }

std::string FixedStepIntegrator::name() const {
  return (impl_->erk ? "explicit " : "ARKODE ") + table_name(impl_->settings.table);
}

void FixedStepIntegrator::continue_counts(const IntegratorStats& before) {
  auto& m = *impl_;
  // ARKODE's own counts restart at the next window's ARKStepReInit, which adds
  // those since the last one (none after reinit()) to before_reinit.
  m.before_reinit = before;
  m.before_reinit.steps -= m.counters_since_reinit().steps;
  m.before_reinit.rhs_evals -= m.counters_since_reinit().rhs_evals;
  m.jacobians = before.jac_evals;
  m.jacobian_rhs_offset = before.jac_rhs_evals - (m.jacobian.rhs_evals() + m.jacobian_f0_evals);
}

IntegratorStats FixedStepIntegrator::stats() const {
  const auto& m = *impl_;
  IntegratorStats s = m.counters_since_reinit();
  const IntegratorStats& b = m.before_reinit;
  s.steps += b.steps, s.rhs_evals += b.rhs_evals, s.newton_iters += b.newton_iters;
  s.newton_fails += b.newton_fails, s.error_test_fails += b.error_test_fails;
  s.jac_evals = m.jacobians;
  s.jac_rhs_evals = m.jacobian.rhs_evals() + m.jacobian_f0_evals + m.jacobian_rhs_offset;
  s.last_order = m.settings.table == Table::esdirk3 || m.settings.table == Table::rk3 ? 3 : 2;
  s.last_step = m.h;
  return s;
}

}  // namespace cosim::structure
