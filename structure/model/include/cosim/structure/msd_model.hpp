// The MSD model of the parachute on one meridian (paper, eqs (3)-(6)), in the
// per-radial convention: states, masses and forces are those of ONE radial (one
// gore's worth of cloth, one radial tape, one suspension line and 1/N of the
// payload). Whole-system quantities (payload force, apex reaction) are N times
// the per-radial ones and are reported as such.
//
// Nodes, in chain order (no node is shared between canopy and lines):
//   0            apex, on the axis: axial motion only (x = 0 by symmetry)
//   1 .. n-1     canopy nodes, radial and axial motion; n-1 is the skirt
//   n .. n+nl-1  line nodes strictly between skirt and confluence
//   n+nl         payload (= confluence), axial motion only
// Segments join consecutive nodes: n-1 canopy segments, nl+1 line segments.
// Degrees of freedom: 2(n-1) + 2 nl + 2 = 2(n+nl) second-order ODEs, i.e.
// 4(n+nl) first-order (the paper's 2n+2nl+1 counts the apex's trivial x'' = 0).
// State layout, node by node: apex [y, v], planar nodes [x, y, u, v], payload
// [y, v] — so the Jacobian is banded (half-bandwidth 7) except for the
// payload-velocity column (normal damping is relative to the payload).
#pragma once

#include "cosim/structure/cala_loads.hpp"
#include "cosim/structure/cvode_integrator.hpp"
#include "cosim/structure/fixed_step_integrator.hpp"
#include "cosim/structure/meridional_springs.hpp"
#include "cosim/structure/parameters.hpp"

#include <memory>
#include <vector>

namespace cosim::structure {

// The rates of work on the system by each kind of force [W].
struct MsdPower {
  double pressure = 0.0;            // CALA pressure loads on the canopy nodes
  double normal_damping = 0.0;      // the normal dampers (<= 0)
  double meridional_damping = 0.0;  // the meridional and line dampers (<= 0)
  double drag = 0.0;                // line and payload drag (<= 0 in still air)
  double support = 0.0;             // a held or towed support on its node
};

// Everything one evaluation of the model gives about a state.
struct MsdDiagnostics {
  std::vector<double> x, y, u, v;       // all nodes but the payload, chain order [m, m/s]
  std::vector<double> segment_tension;  // per radial, chain order [N]
  std::vector<double> segment_length;   // [m]
  std::vector<double> psi;              // bulge angle per canopy node [rad] (apex: 0)
  std::vector<double> hoop_tension;     // horizontal-member tension per canopy node [N/m]
  double payload_position = 0.0, payload_velocity = 0.0, payload_acceleration = 0.0;
  double payload_force = 0.0;         // whole system: N x the lines' axial pull on the payload [N]
  double support_reaction = 0.0;      // whole system: axial force of a fixed support [N] (0 if released)
  double canopy_volume = 0.0;         // volume of revolution of the canopy meridian, skirt plane closed [m^3]
  double pressure_axial_force = 0.0;  // whole system: axial resultant of the CALA loads [N]
  double kinetic_energy = 0.0, elastic_energy = 0.0, gravity_energy = 0.0;  // per radial [J]
  // Power budget, per radial [W]: d/dt (kinetic + elastic + gravity) equals the
  // sum of these five (the energy record's check, docs/structure.md §6).
  MsdPower power;
};

// The Newton start of the bulge-angle solve at each canopy node
// (solve_bulge_angle, bulge_angle.hpp): the roots of the evaluation before,
// negative for none. An evaluation reads it and leaves its own roots in it.
// The model keeps none of its own, so that f(t, y, warm start) depends on its
// arguments only; whoever evaluates owns it and decides which evaluation's
// roots start the next (MsdOdeSystem below, carried through the integrator's
// calls and the adapter's diagnostics). The roots converge to 1e-12
// (bulge_angle.cpp), so another start moves f in its last bits only; a
// repeated or restarted step is bit-identical only from the same start.
struct BulgeAngleWarmStart {
  std::vector<double> psi;  // per canopy node [rad] (apex unused)
};

class MsdModel {
 public:
  explicit MsdModel(const MsdParameters& parameters);

  // The ODE y' = f(t, y) of the layout above, with the bulge angles' Newton
  // start `warm` (in: the start, out: this evaluation's roots).
  int size() const { return state_size_; }
  void rhs(double t, const double* y, double* ydot, BulgeAngleWarmStart& warm);
  int upper_bandwidth() const { return 7; }
  int lower_bandwidth() const { return 7; }
  std::vector<int> out_of_band_columns() const { return {payload_offset_ + 1}; }
  // No start: each node's Newton solve begins from the small-angle estimate.
  BulgeAngleWarmStart cold_start() const { return {std::vector<double>(n_, -1.0)}; }

  // Pressure difference lower minus upper at the canopy nodes [Pa], held until
  // changed. Throws std::invalid_argument for a wrong size or a non-finite value.
  void set_pressure(const std::vector<double>& dp);
  // The pressure over the window [t0, t0 + dt], linear in time from dp_start at
  // t0 to dp_end at t0 + dt (the trapezoidal coupling, docs/coupling.md): rhs(t)
  // evaluates it at its t. pressure() and diagnose() are then dp_end's. Same
  // checks as set_pressure, and dt > 0.
  void set_pressure_ramp(double t0, double dt, const std::vector<double>& dp_start, const std::vector<double>& dp_end);
  const std::vector<double>& pressure() const { return dp_; }  // held, or the ramp's end
  // Added-mass stabilisation (docs/coupling.md): mu [kg/m^2] of fluid at each
  // canopy node moves with it along its normal n; over the node's gore band,
  // of area chord x tributary length per radial, it adds the mass c = mu A n n^T,
  // solved in closed form: a = (F - c/(m + c) n (n.F)) / m.
  void set_interface_added_mass(const std::vector<double>& mass_per_area);
  // The added mass c of each canopy node at the last evaluation, per radial [kg].
  const std::vector<double>& interface_added_mass() const { return added_mass_; }

  // State from positions (canopy + line nodes, chain order), zero velocities.
  std::vector<double> state_from_shape(const std::vector<double>& x, const std::vector<double>& y,
                                       double payload_y) const;
  std::vector<double> initial_state() const;
  std::vector<double> absolute_tolerances() const;
  // Everything about state y at pressure(): one evaluation, from and into `warm` as rhs().
  MsdDiagnostics diagnose(const double* y, BulgeAngleWarmStart& warm);

  const MsdParameters& parameters() const { return p_; }
  int canopy_nodes() const { return n_; }
  int line_nodes() const { return nl_; }
  int nodes() const { return nodes_; }                            // including the payload
  const std::vector<double>& node_mass() const { return mass_; }  // per radial [kg]
  const std::vector<Segment>& segments() const { return seg_; }
  const std::vector<double>& normal_damping_constant() const { return cn_; }  // per canopy node [N s/m]
  const std::vector<double>& constructed_arc_length() const { return s0_; }   // canopy nodes [m]
  const std::vector<double>& gore_width() const { return w_; }                // canopy nodes [m]
  double total_mass_per_radial() const;
  int payload_offset() const { return payload_offset_; }
  int offset(int node) const { return offset_[node]; }
  bool planar(int node) const { return node != 0 && node != nodes_ - 1; }

 private:
  // Fill the work arrays below from state y at pressure dp.
  void evaluate(const double* y, const std::vector<double>& dp, BulgeAngleWarmStart& warm);
  void check_pressure(const std::vector<double>& dp) const;
  // ydot at state y, pressure dp.
  void rates(const double* y, const std::vector<double>& dp, double* ydot, BulgeAngleWarmStart& warm);

  MsdParameters p_;
  HalfGoreAngle half_gore_;  // pi / gores, for every station's CALA load and added mass
  int n_, nl_, nodes_, state_size_, payload_offset_;
  std::vector<int> offset_;
  std::vector<double> mass_, cn_, s0_, w_, dp_;
  // The pressure ramp of set_pressure_ramp (dp_ its end): start values, rate
  // (dp_ - start)/dt, start time; empty: dp_ held.
  std::vector<double> ramp_start_, ramp_rate_, dp_at_t_;
  double ramp_t0_ = 0.0;
  std::vector<Segment> seg_;
  // work arrays of the last evaluation, each overwritten by the next
  std::vector<double> px_, py_, vx_, vy_, fx_, fy_, len_, ex_, ey_, ten_, hoop_;
  std::vector<double> mass_per_area_;         // interface added mass per unit area, canopy nodes [kg/m^2]
  std::vector<double> nx_, ny_, added_mass_;  // canopy node normals and added masses of the last evaluation
  double pressure_axial_ = 0.0;
  MsdPower power_;             // of the last diagnose(), per radial
  bool power_wanted_ = false;  // evaluate() sums power_ only for diagnose()
};

// The model as the integrators' y' = f(t, y): the RHS wrapper that owns the
// bulge angles' warm start and carries it from each call to the next (the
// integrator's stage evaluations, and the caller's diagnose(y, warm) in
// between). Its warm_start()/restore_warm_start() let the DIRK's difference
// Jacobian leave it as it found it (fixed_step_integrator.cpp); CVODE's
// Jacobian evaluations move it like any other call.
class MsdOdeSystem : public OdeSystem {
 public:
  explicit MsdOdeSystem(MsdModel& model) : warm(model.cold_start()), model_(model) {}
  BulgeAngleWarmStart warm;  // the start of the next evaluation

  int size() const override { return model_.size(); }
  void rhs(double t, const double* y, double* ydot) override { model_.rhs(t, y, ydot, warm); }
  int upper_bandwidth() const override { return model_.upper_bandwidth(); }
  int lower_bandwidth() const override { return model_.lower_bandwidth(); }
  std::vector<int> out_of_band_columns() const override { return model_.out_of_band_columns(); }
  std::vector<double> warm_start() const override { return warm.psi; }
  void restore_warm_start(const std::vector<double>& psi) override { warm.psi = psi; }
  MsdModel& model() { return model_; }

 private:
  MsdModel& model_;
};

// The model's integrator settings in CVODE and DIRK form (tolerances per component).
CvodeSettings cvode_settings(const MsdModel& model);
FixedStepSettings fixed_step_settings(const MsdModel& model);
// The integrator the parameters choose (integrator.method) on `system`, started at (t0, y0).
std::unique_ptr<OdeIntegrator> make_integrator(MsdOdeSystem& system, double t0, const std::vector<double>& y0);

}  // namespace cosim::structure
