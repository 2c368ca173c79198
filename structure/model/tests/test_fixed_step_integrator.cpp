// FixedStepIntegrator (ARKODE's fixed-step Heun, Knoth-Wolke RK3, TR-BDF2 and
// ESDIRK3) against exact solutions: the observed order of convergence in the
// substep, asserted; the L-stable damping of a stiff mode; a repeated window
// bit for bit alike; and errors that name the flag, the coupling step and the time.
#include "cosim/structure/fixed_step_integrator.hpp"
#include "cosim/structure/meridional_springs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

using namespace cosim::structure;

namespace {
using Table = FixedStepSettings::Table;

FixedStepSettings settings(Table table, int substeps, int n) {
  FixedStepSettings s;
  s.table = table;
  s.substeps = substeps;
  s.relative_tolerance = 1e-10;  // the Newton solves converged far below the truncation error
  s.absolute_tolerance.assign(n, 1e-12);
  return s;
}

// Two point masses joined by one of the structure's spring-damper segments,
// pulled apart by opposite forces F (no gravity): the stretch x of the reduced
// mass mu = m1 m2 / (m1 + m2) is the damped oscillator
// mu x'' + c x' + k (x - F/k) = 0, x(0) = x0, x'(0) = 0, and with x0 - F/k
// below F/k the segment stays taut: the solution is smooth.
class TwoMasses : public OdeSystem {
 public:
  TwoMasses(double m1, double m2, double force, Segment s) : m1_(m1), m2_(m2), force_(force), s_(s) {}
  int size() const override { return 4; }  // x1, x2, v1, v2
  void rhs(double, const double* y, double* f) override {
    const double T = segment_tension(s_, y[1] - y[0], y[3] - y[2], 0.0);
    f[0] = y[2], f[1] = y[3], f[2] = (T - force_) / m1_, f[3] = (force_ - T) / m2_;
  }

 private:
  double m1_, m2_, force_;
  Segment s_;
};

constexpr double m1 = 0.3, m2 = 0.7, k = 400.0, c = 1.2, l0 = 1.0, x0 = 0.15, force = 40.0;  // F/k = 0.1 m
const double mu = m1 * m2 / (m1 + m2), wn = std::sqrt(k / mu), zeta = c / (2.0 * std::sqrt(k * mu));
const double wd = wn * std::sqrt(1.0 - zeta * zeta), period = 2.0 * 3.14159265358979323846 / wd;  // 0.144 s

double exact_stretch(double t) {
  const double a = zeta * wn, xs = force / k;
  return xs + (x0 - xs) * std::exp(-a * t) * (std::cos(wd * t) + a / wd * std::sin(wd * t));
}

// Worst stretch error over one period in 10 coupling windows.
double two_masses_error(Table table, int substeps) {
  TwoMasses sys(m1, m2, force, Segment{l0, k, c});
  const double L0 = l0 + x0;
  FixedStepIntegrator integ(sys, 0.0, {-m2 / (m1 + m2) * L0, m1 / (m1 + m2) * L0, 0.0, 0.0},
                            settings(table, substeps, 4));
  double worst = 0.0;
  for (int i = 1; i <= 10; ++i) {
    const double t = 0.1 * period * i;
    integ.advance_to(t, i);
    const double* y = integ.state();
    worst = std::max(worst, std::abs(y[1] - y[0] - l0 - exact_stretch(t)));
  }
  return worst;
}

// y' = -y^2, y(0) = 1: y = 1 / (1 + t), nonlinear, over 4 windows of 0.5.
struct Riccati : OdeSystem {
  int size() const override { return 1; }
  void rhs(double, const double* y, double* f) override { f[0] = -y[0] * y[0]; }
};

double riccati_error(Table table, int substeps) {
  Riccati sys;
  FixedStepIntegrator integ(sys, 0.0, {1.0}, settings(table, substeps, 1));
  for (int i = 1; i <= 4; ++i) integ.advance_to(0.5 * i, i);
  return std::abs(integ.state()[0] - 1.0 / 3.0);
}

// Observed orders log2(e(N) / e(2N)) for N = 4, 8, 16 substeps per window.
template <class F>
std::vector<double> observed_orders(F error) {
  std::vector<double> e, p;
  for (int n : {4, 8, 16, 32}) e.push_back(error(n));
  for (std::size_t i = 0; i + 1 < e.size(); ++i) p.push_back(std::log2(e[i] / e[i + 1]));
  std::printf("errors %.3e %.3e %.3e %.3e, orders %.3f %.3f %.3f\n", e[0], e[1], e[2], e[3], p[0], p[1], p[2]);
  return p;
}
}  // namespace

TEST(FixedStepIntegrator, Rk2IsSecondOrderAndRk3ThirdOrderOnTheDampedSpring) {
  for (double p : observed_orders([](int n) { return two_masses_error(Table::rk2, n); })) EXPECT_NEAR(p, 2.0, 0.15);
  for (double p : observed_orders([](int n) { return two_masses_error(Table::rk3, n); })) EXPECT_NEAR(p, 3.0, 0.25);
}

TEST(FixedStepIntegrator, ExplicitOrdersHoldOnANonlinearEquation) {
  for (double p : observed_orders([](int n) { return riccati_error(Table::rk2, n); })) EXPECT_NEAR(p, 2.0, 0.15);
  for (double p : observed_orders([](int n) { return riccati_error(Table::rk3, n); })) EXPECT_NEAR(p, 3.0, 0.25);
}

// max_substep: the fewest equal substeps no longer than it.
TEST(FixedStepIntegrator, MaxSubstepSetsTheSubstepCount) {
  Riccati sys;
  FixedStepSettings st = settings(Table::rk2, 1, 1);
  st.max_substep = 0.1;
  FixedStepIntegrator integ(sys, 0.0, {1.0}, st);
  integ.advance_to(0.25, 0);  // 3 substeps of 0.0833 s
  EXPECT_EQ(integ.stats().steps, 3);
  integ.advance_to(0.45, 1);  // exactly 2 of 0.1 s
  EXPECT_EQ(integ.stats().steps, 5);
}

TEST(FixedStepIntegrator, TrBdf2IsSecondOrderOnTheDampedSpring) {
  for (double p : observed_orders([](int n) { return two_masses_error(Table::trbdf2, n); })) EXPECT_NEAR(p, 2.0, 0.15);
  EXPECT_LT(two_masses_error(Table::trbdf2, 32), 1e-4 * x0);
}

TEST(FixedStepIntegrator, Esdirk3IsThirdOrderOnTheDampedSpring) {
  for (double p : observed_orders([](int n) { return two_masses_error(Table::esdirk3, n); })) EXPECT_NEAR(p, 3.0, 0.25);
  EXPECT_LT(two_masses_error(Table::esdirk3, 32), 1e-6 * x0);
}

TEST(FixedStepIntegrator, OrdersHoldOnANonlinearEquation) {
  for (double p : observed_orders([](int n) { return riccati_error(Table::trbdf2, n); })) EXPECT_NEAR(p, 2.0, 0.15);
  for (double p : observed_orders([](int n) { return riccati_error(Table::esdirk3, n); })) EXPECT_NEAR(p, 3.0, 0.25);
}

// L-stability: a mode far stiffer than the step (lambda h = -1e4) is damped in
// one step, where the trapezoidal rule would keep it (R(-inf) = -1).
TEST(FixedStepIntegrator, DampsAStiffModeInOneStep) {
  struct Stiff : OdeSystem {
    int size() const override { return 1; }
    void rhs(double, const double* y, double* f) override { f[0] = -1e7 * y[0]; }
  } sys;
  for (Table table : {Table::trbdf2, Table::esdirk3}) {
    FixedStepIntegrator integ(sys, 0.0, {1.0}, settings(table, 1, 1));
    integ.advance_to(1e-3, 0);
    EXPECT_LT(std::abs(integ.state()[0]), 1e-3) << table_name(table);
  }
}

// A window started again from the same state gives the same state bit for
// bit, also after a window under other loads in between (a coupling
// iterate), and all of them share one Jacobian (implicit tables).
TEST(FixedStepIntegrator, RepeatedWindowIsBitIdenticalAndSharesItsJacobian) {
  struct Forced : OdeSystem {
    double load = 1.0;
    int size() const override { return 4; }
    void rhs(double, const double* y, double* f) override {
      const double T = 300.0 * (y[1] - y[0] - 1.0) + std::pow(y[1] - y[0] - 1.0, 3) * 1e4;
      f[0] = y[2], f[1] = y[3], f[2] = T / 0.3, f[3] = (load - T) / 0.7;
    }
  } sys;
  FixedStepIntegrator integ(sys, 0.0, {0.0, 1.05, 0.0, 0.0}, settings(Table::trbdf2, 4, 4));
  const std::vector<double> start = integ.state_vector();
  integ.advance_to(1e-3, 0);
  const std::vector<double> first = integ.state_vector();
  const long jacobians = integ.stats().jac_evals;
  EXPECT_EQ(jacobians, 1);
  for (double load : {5.0, 1.0}) {
    sys.load = load;
    integ.reinit(0.0, start);
    integ.advance_to(1e-3, 0);
    if (load == 1.0) EXPECT_EQ(integ.state_vector(), first);
    else
      EXPECT_NE(integ.state_vector(), first);
  }
  EXPECT_EQ(integ.stats().jac_evals, jacobians);
  // The next window starts from a new state: a new Jacobian.
  integ.advance_to(2e-3, 1);
  EXPECT_EQ(integ.stats().jac_evals, jacobians + 1);
  EXPECT_EQ(integ.stats().steps, 4 * 4);
  // The explicit tables: alike, bit for bit.
  sys.load = 1.0;
  FixedStepIntegrator rk(sys, 0.0, start, settings(Table::rk2, 4, 4));
  rk.advance_to(1e-3, 0);
  const std::vector<double> rk_first = rk.state_vector();
  sys.load = 5.0;
  rk.reinit(0.0, start);
  rk.advance_to(1e-3, 0);
  sys.load = 1.0;
  rk.reinit(0.0, start);
  rk.advance_to(1e-3, 0);
  EXPECT_EQ(rk.state_vector(), rk_first);
}

TEST(FixedStepIntegrator, FailuresNameTheFlagTheStepAndTheTime) {
  struct Throws : OdeSystem {
    int size() const override { return 1; }
    void rhs(double t, const double* y, double* f) override {
      if (t > 0.25) throw std::runtime_error("the model gave up");
      f[0] = -y[0];
    }
  } sys;
  FixedStepIntegrator integ(sys, 0.0, {1.0}, settings(Table::trbdf2, 2, 1));
  integ.advance_to(0.2, 6);
  try {
    integ.advance_to(0.4, 7);
    FAIL() << "no error";
  } catch (const IntegratorError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ARK_"), std::string::npos) << what;
    EXPECT_EQ(e.flag().rfind("ARK_", 0), 0u) << e.flag();
    EXPECT_NE(what.find("coupling step 7"), std::string::npos) << what;
    EXPECT_NE(what.find("t = 0.25"), std::string::npos) << what;  // the failing stage
    EXPECT_NE(what.find("the model gave up"), std::string::npos) << what;
  }
  EXPECT_THROW(integ.advance_to(0.1, 8), IntegratorError);  // backwards
}
