// Benchmark: the half-scale C-9 MSD structure (25 canopy nodes, 15 line nodes,
// 160 first-order ODEs) driven as the implicit coupling of the C-9 case drives
// it, for each integrator: CVODE (tolerances 1e-8, restarted at every
// checkpoint) and the fixed-step DIRKs at several substep counts. The target
// is <= 50 us per coupling iteration, so that the structure is a small part
// of a coupled step.
//
// Each coupling step of dt = 1e-3 s (the C-9's mean step is 1.06e-3 s) is a
// checkpoint and two coupling iterations (the C-9 takes 2.06 per step): a first
// trial with the previous step's loads, a restore, and the converged loads, as
// MsdAdapter does it (the integrator restarted at the checkpoint, the bulge
// angles' warm start restored, the state diagnosed after each iteration). The
// loads are those of an inflation: dp ramps to 25 Pa over 0.1 s, falls off
// toward the skirt and carries a 40 Hz ripple. Printed per integrator: the
// median and 90th percentile of the time of one coupling iteration, the RHS
// evaluations and Jacobians per iteration, and the error at the end against a
// CVODE reference at tolerances 1e-12 on the same (piecewise constant) loads.
//   build/bin/bench/structure_step_bench [steps = 300]
#include "cosim/common/command_line.hpp"
#include "cosim/structure/cvode_integrator.hpp"
#include "cosim/structure/fixed_step_integrator.hpp"
#include "cosim/structure/msd_model.hpp"
#include "cosim/structure/parameters.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace cosim::structure;
using Clock = std::chrono::steady_clock;

namespace {

MsdParameters c9() {  // configs/c9_half_scale.json, structure section
  MsdParameters p;
  p.gores = 28;
  p.constructed_diameter = 4.2672;
  p.canopy_nodes = 25;
  p.line_nodes = 15;
  p.line_length = 3.6576;
  p.payload_mass = 19.2777;
  p.fabric_areal_density = 0.0373;
  p.fabric_stiffness = 3.0e4;
  p.radial_linear_density = p.line_linear_density = 1.6e-3;
  p.radial_stiffness = p.line_stiffness = 1400.0;
  p.meridional_damping_time = p.line_damping_time = 2e-4;
  p.damper_onset_strain = 1e-4;
  p.normal_damping = 0.0;
  p.line_diameter = 1.6e-3;
  p.line_drag_coefficient = 1.2;
  p.initial_shape.line_angle = p.initial_shape.cone_angle = 15.0 * M_PI / 180.0;
  p.integrator.relative_tolerance = 1e-8;
  p.integrator.position_tolerance = 1e-10;
  p.integrator.velocity_tolerance = 1e-8;
  return p;
}

void load(double t, int n, std::vector<double>& dp) {
  const double ramp = std::min(1.0, t / 0.1);
  for (int k = 0; k < n; ++k) {
    const double sigma = static_cast<double>(k) / (n - 1);
    dp[k] = ramp * 25.0 * (1.0 - 0.4 * sigma) + 2.0 * std::sin(2 * M_PI * 40.0 * t + 3.0 * sigma);
  }
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

struct Result {
  std::vector<double> us;  // per coupling iteration
  IntegratorStats stats;
  std::vector<double> y;
  MsdDiagnostics end;
  int iterations = 0;
};

// The implicit coupling's pattern; iterations = 1: one advance per step (the reference).
Result run(const MsdParameters& p, int steps, double dt, int iterations) {
  MsdModel model(p);
  MsdOdeSystem system(model);
  auto integ = make_integrator(system, 0.0, model.initial_state());
  std::vector<double> dp(p.canopy_nodes), previous(p.canopy_nodes, 0.0);
  Result r;
  r.us.reserve(steps * iterations);
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    load(t + dt, p.canopy_nodes, dp);
    const std::vector<double> y0 = integ->state_vector(), psi0 = system.warm.psi;
    for (int it = 0; it < iterations; ++it) {
      auto c0 = Clock::now();
      integ->reinit(t, y0);
      system.warm.psi = psi0;
      model.set_pressure(it + 1 < iterations ? previous : dp);
      integ->advance_to(t + dt, i);
      r.end = model.diagnose(integ->state(), system.warm);
      r.us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - c0).count());
    }
    previous = dp;
  }
  r.stats = integ->stats();
  r.y = integ->state_vector();
  r.iterations = steps * iterations;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 300;
  CLI::App app{"The C-9 structure as the implicit coupling drives it, each integrator: time per coupling iteration",
               "structure_step_bench"};
  app.add_option("STEPS", steps, "coupling steps of 1e-3 s")->check(CLI::Range(20, 100000000))->capture_default_str();
  if (const int status = cosim::parse_command_line(app, argc, argv); status >= 0) return status;
  const double dt = 1e-3;
  const MsdParameters base = c9();

  // Reference: one RHS evaluation at the initial state under load.
  {
    MsdModel model(base);
    std::vector<double> y0 = model.initial_state(), f(model.size()), dp(base.canopy_nodes);
    load(0.1, base.canopy_nodes, dp);
    model.set_pressure(dp);
    const int reps = 20000;
    auto r0 = Clock::now();
    BulgeAngleWarmStart warm = model.cold_start();
    for (int i = 0; i < reps; ++i) model.rhs(0.0, y0.data(), f.data(), warm);
    std::printf(
        "structure_step: C-9 MSD, %d ODEs, dt = %.0e s, %d coupling steps (t = 0 .. %.2f s), "
        "2 coupling iterations per step; one RHS evaluation %.2f us\n",
        model.size(), dt, steps, steps * dt,
        std::chrono::duration<double, std::micro>(Clock::now() - r0).count() / reps);
  }
  MsdParameters ref_p = base;
  ref_p.integrator.relative_tolerance = 1e-12;
  ref_p.integrator.position_tolerance = 1e-14;
  ref_p.integrator.velocity_tolerance = 1e-12;
  const Result ref = run(ref_p, steps, dt, 1);
  const double ref_scale = 1.0;  // [m]: positions are O(1 m)

  struct Case {
    std::string label;
    IntegratorSettings::Method method;
    double max_substep;  // [s]
    int newton_iterations;
  };
  using M = IntegratorSettings::Method;
  const std::vector<Case> cases = {{"cvode (before)", M::cvode, 0, 0},    {"rk2, h 5e-5", M::rk2, 5e-5, 0},
                                   {"rk2, h 2.5e-5", M::rk2, 2.5e-5, 0},  {"rk3, h 1e-4", M::rk3, 1e-4, 0},
                                   {"rk3, h 5e-5", M::rk3, 5e-5, 0},      {"rk3, h 2.5e-5", M::rk3, 2.5e-5, 0},
                                   {"trbdf2, h 1e-4", M::trbdf2, 1e-4, 0}};
  std::printf("  %-16s %9s %9s %9s %9s %8s %9s %11s %10s %10s\n", "integrator", "median", "p90", "mean", "RHS/it",
              "jac/step", "steps/it", "pos. error", "payload v", "force");
  std::printf("  %-16s %9s %9s %9s %9s %8s %9s %11s %10s %10s\n", "", "[us/it]", "[us/it]", "[us/it]", "", "", "",
              "[m]", "[m/s]", "[N]");
  for (const Case& c : cases) {
    MsdParameters p = base;
    p.integrator.method = c.method;
    p.integrator.max_substep = c.max_substep;
    p.integrator.newton_iterations = c.newton_iterations;
    Result r;
    try {
      r = run(p, steps, dt, 2);
    } catch (const IntegratorError& e) {
      std::printf("  %-16s fails: %s\n", c.label.c_str(), e.what());
      continue;
    }
    double mean = 0.0, err = 0.0;
    for (double v : r.us) mean += v;
    mean /= r.us.size();
    MsdModel layout(p);
    for (int k = 0; k < layout.nodes(); ++k) {
      const int o = layout.offset(k), dof = layout.planar(k) ? 2 : 1;
      for (int d = 0; d < dof; ++d) err = std::max(err, std::abs(r.y[o + d] - ref.y[o + d]) / ref_scale);
    }
    const IntegratorStats& s = r.stats;
    std::printf("  %-16s %9.1f %9.1f %9.1f %9.1f %8.2f %9.2f %11.2e %10.4f %10.3f\n", c.label.c_str(),
                percentile(r.us, 0.5), percentile(r.us, 0.9), mean,
                double(s.rhs_evals + s.jac_rhs_evals) / r.iterations, double(s.jac_evals) / steps,
                double(s.steps) / r.iterations, err, r.end.payload_velocity, r.end.payload_force);
  }
  std::printf("  reference (CVODE, tolerances 1e-12): payload v = %.4f m/s, force = %.3f N\n", ref.end.payload_velocity,
              ref.end.payload_force);
  return 0;
}
