// The ALE incompressible Navier–Stokes solver on a moving structured grid:
// one time step is grid motion (swept volumes, GCL), momentum predictor
// (explicit Heun / SSP-RK2 stages of momentum.hpp, or backward Euler of
// implicit_momentum.hpp, with the pressure of the previous step), projection
// (projection.hpp) and the divergence guard.
//
//   AleFlowSolver s(grid, Geometry::Axisymmetric, {rho, nu});
//   s.boundaries()[Side::South].kind = BoundaryKind::Wall; ...
//   s.initialise(u0, v0);                 // projects the initial field
//   loop: set boundary values for t + dt; s.move_grid(next_grid); s.advance(dt);
//
// Time accuracy (time_scheme.hpp): with TimeScheme::Euler the convecting fluid
// flux is the last projection's and the pressure splitting is first order, so
// the scheme is first order in time (the Heun stages give the stability of RK2
// for the upwind-biased convection). TimeScheme::Bdf2 (implicit predictor
// only) is second order: variable-step BDF2 with its GCL, the convecting flux
// extrapolated to t^{n+1}, the pressure increment with the BDF2 weight.
#pragma once

#include "cosim/common/state_archive.hpp"
#include "cosim/flow/boundary_conditions.hpp"
#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/implicit_momentum.hpp"
#include "cosim/flow/momentum.hpp"
#include "cosim/flow/nonorthogonal_pressure.hpp"
#include "cosim/flow/porous_wall.hpp"
#include "cosim/flow/pressure_solver.hpp"
#include "cosim/flow/time_scheme.hpp"
#include "cosim/flow/turbulence_transport.hpp"

#include <functional>
#include <vector>

namespace cosim::flow {

// Momentum predictor: explicit Heun (SSP-RK2) stages, bounded for CFL <= 0.5,
// or backward Euler with the first-order implicit operator of
// implicit_momentum.hpp, for steps set by a few small cells.
enum class Predictor { Heun, Implicit };

struct FlowProperties {
  double density = 1.225;               // [kg/m^3]
  double kinematic_viscosity = 1.5e-5;  // [m^2/s]
  double max_speed = 1e3;               // divergence guard [m/s]
  PressureSolverSettings pressure;
  Predictor predictor = Predictor::Heun;
  double implicit_tolerance = 1e-6;  // Implicit: stop the sweeps at max |change| / max |du| below this
  int implicit_max_sweeps = 200;
  int implicit_max_corrections = 20;           // BDF2: at most this many deferred-correction passes per step
  TimeScheme time_scheme = TimeScheme::Euler;  // Bdf2 needs Predictor::Implicit
  TurbulenceSettings turbulence;               // none (laminar) or Spalart–Allmaras (turbulence_transport.hpp)
  bool nonorthogonal_pressure = false;  // the face gradient's non-orthogonal part implicit (nonorthogonal_pressure.hpp)
};

struct StepReport {
  int pressure_iterations = 0;
  double pressure_residual = 0.0;
  double max_divergence = 0.0;            // max |sum_f F_f| / V after the projection [1/s]
  int momentum_sweeps = 0;                // implicit predictor: Gauss–Seidel sweeps (0 for Heun)
  int turbulence_sweeps = 0;              // line sweeps of the nu~ step (0 when laminar)
  double max_eddy_viscosity_ratio = 0.0;  // max nu_t / nu over the cells after the step
};

template <class Field>
void visit_state(StepReport& r, Field&& field) {
  field("pressure_iterations", r.pressure_iterations), field("pressure_residual", r.pressure_residual);
  field("max_divergence", r.max_divergence), field("momentum_sweeps", r.momentum_sweeps);
  field("turbulence_sweeps", r.turbulence_sweeps), field("max_eddy_viscosity_ratio", r.max_eddy_viscosity_ratio);
}

struct WallForce {
  double pressure_x = 0, pressure_y = 0;  // force of the fluid on the body per radian (or per metre) [N]
  double viscous_x = 0, viscous_y = 0;
  // Rate of work of the fluid on the body's moving wall, per radian (or per metre) [W].
  double pressure_power = 0, viscous_power = 0;
};

// The flow between two steps: what a step reads and changes
// (state_fields.hpp: checkpoints and restart archives follow from it).
struct FlowState {
  StructuredGrid grid, next;  // the grid at t, and the one the next step moves to (when moved)
  bool moved = false;
  FvMesh mesh;                          // of grid
  Boundaries bc;                        // boundary values for the next step
  std::vector<double> u, v;             // cell velocities [m/s]
  std::vector<double> p;                // cell pressure [Pa]
  std::vector<double> flux, grid_flux;  // fluid and grid face volume fluxes [m^3/s per radian, or m^2/s]
  std::vector<double> q;                // the last projection's potential, the next solve's start [m^2/s]
  std::vector<double> gpx, gpy;         // cell gradient of p, lagged for the boundary extrapolation [Pa/m]
  double t = 0.0;                       // [s]
  long step = 0;
  PorousBaffle::State porous;    // the last through-flow: the next step's linearisation
  PreviousTimeLevel previous;    // BDF2: the level n-1 (empty with Euler)
  std::vector<double> nu_tilde;  // Spalart–Allmaras working variable by cell [m^2/s]; empty when laminar
};

template <class Field>
void visit_state(FlowState& s, Field&& field) {
  field("grid", s.grid), field("next", s.next), field("moved", s.moved), field("mesh", s.mesh), field("bc", s.bc);
  field("u", s.u), field("v", s.v), field("p", s.p), field("flux", s.flux), field("grid_flux", s.grid_flux);
  field("q", s.q), field("gpx", s.gpx), field("gpy", s.gpy), field("t_s", s.t), field("step", s.step);
  field("porous", s.porous), field("bdf2_previous_level", s.previous), field("nu_tilde", s.nu_tilde);
}

class AleFlowSolver {
 public:
  // Body force per unit mass f(x, y, t) [m/s^2] (manufactured solutions, channel driving).
  using Source = std::function<void(double x, double y, double t, double& fx, double& fy)>;

  AleFlowSolver(const StructuredGrid& grid, Geometry geometry, const FlowProperties& properties);

  Boundaries& boundaries() { return state_.bc; }
  const Boundaries& boundaries() const { return state_.bc; }
  void set_source(Source s) { source_ = std::move(s); }
  // A porous baffle between pairs of Wall faces (porous_wall.hpp); the sides'
  // kinds must be set. Its through-flow starts at zero (solid) and is implicit
  // in every step's pressure.
  void set_porous_baffle(PorousBaffle baffle);
  const PorousBaffle& porous_baffle() const { return baffle_; }

  // Sets the cell velocities, makes the face fluxes divergence-free with the
  // walls moving at their boundary velocities (set them first), p = 0.
  void initialise(const std::vector<double>& u, const std::vector<double>& v, double t0 = 0.0);
  // A known pressure at t0 after initialise() (exact and manufactured solutions) [Pa].
  void set_pressure(const std::vector<double>& p);
  // The grid at the end of the next step (same size); without it the grid stays.
  void move_grid(const StructuredGrid& next);
  StepReport advance(double dt);

  // Implicit coupling and restart: everything a step reads and changes, so
  // that restoring it and taking the same step repeats the step bit for bit,
  // and archiving it (docs/restart.md) continues the run bit for bit. The
  // in-memory checkpoint is a copy of it (its vectors reuse their storage);
  // the pressure operator is rebuilt after a restore, as after every grid motion.
  const FlowState& state() const { return state_; }
  FlowState checkpoint() {
    FlowState c;
    checkpoint_into(c);
    return c;
  }
  void checkpoint_into(FlowState& c);
  void restore(const FlowState& c);
  void archive_state(StateArchive& a);
  // Largest stable step for the given CFL number (convection + diffusion) [s],
  // from the last step's relative fluxes plus, on every face, `extra_speed`
  // (e.g. the body's speed before the flow has felt it) [m/s].
  double stable_dt(double cfl, double extra_speed = 0.0) const;

  double time() const { return state_.t; }
  long steps() const { return state_.step; }
  const FvMesh& mesh() const { return state_.mesh; }
  const StructuredGrid& grid() const { return state_.grid; }
  const std::vector<double>& u() const { return state_.u; }
  const std::vector<double>& v() const { return state_.v; }
  const std::vector<double>& p() const { return state_.p; }
  const std::vector<double>& flux() const { return state_.flux; }
  const std::vector<double>& grid_flux() const { return state_.grid_flux; }
  const PorousBaffle::State& porous_state() const { return state_.porous; }
  // The Spalart–Allmaras variable and the eddy viscosity nu_t by cell [m^2/s]
  // (empty when laminar).
  const std::vector<double>& nu_tilde() const { return state_.nu_tilde; }
  std::vector<double> eddy_viscosity() const;
  const FlowProperties& properties() const { return props_; }
  // Pressure at the faces of a boundary side, extrapolated linearly from the cells [Pa].
  std::vector<double> boundary_pressure(Side side) const;
  // Force of the fluid on the body bounded by a Wall side.
  WallForce wall_force(Side side) const;
  // Kinetic energy of the fluid, sum of rho V |u|^2 / 2, per radian (or per metre) [J].
  double kinetic_energy() const;
  // Vertex values by area-weighted averaging of the cells around each vertex (output).
  std::vector<double> vertex_field(const std::vector<double>& cell_values) const;

 private:
  void project(double dt_over_rho, std::vector<double>& q, StepReport& report);
  // Wall face fluxes u_wall . S of the boundary velocities (zero elsewhere).
  std::vector<double> initial_wall_fluxes() const;
  void pressure_gradient();
  void heun_predictor(double dt, const std::vector<double>& relative_flux, const std::vector<double>& fu,
                      const std::vector<double>& fv);
  void implicit_predictor(double dt, const std::vector<double>& relative_flux, const std::vector<double>& fu,
                          const std::vector<double>& fv, StepReport& report);
  // BDF2 in delta form about the extrapolated velocity (time_scheme.hpp).
  void bdf2_predictor(double dt, const TimeWeights& w, const std::vector<double>& relative_flux,
                      const std::vector<double>& fu, const std::vector<double>& fv, StepReport& report);

  Geometry geometry_;
  FlowProperties props_;
  Source source_;
  PorousBaffle baffle_;
  PressureSolver pressure_solver_;
  bool operator_current_ = false;
  FlowState state_;
  SaTransport turbulence_;
  std::vector<double> nu_faces_, nu_cells_;  // nu + nu_t of the state's nu~ (turbulent runs)
  std::vector<double> swept_rate_;           // this step's swept volumes / dt (the nu~ step's grid flux)
  std::vector<double> turbulence_flux_;      // the nu~ step's relative flux F - swept_rate
  std::vector<double> vorticity_;            // the nu~ step's vorticity magnitude by cell [1/s]
  long distance_step_ = -1;                  // the step whose starting grid the wall distance is of
  // The viscosity the momentum sees this step: molecular, or nu + nu_t.
  Viscosity viscosity() const {
    if (!props_.turbulence.active()) return Viscosity(props_.kinematic_viscosity);
    return Viscosity(props_.kinematic_viscosity, nu_faces_, nu_cells_);
  }
  void turbulence_step(double dt, StepReport& report);
  // nu + nu_t by face and cell from the state's nu~: after each step, restore and load.
  void update_effective_viscosity();
  // Work arrays.
  MomentumWorkspace work_;
  ImplicitMomentum implicit_;
  NonorthogonalPressure nonorthogonal_;
  std::vector<double> v_old_, ru1_, rv1_, ru2_, rv2_, u1_, v1_, ue_, ve_, faces_, div_, rhs_, gx_, gy_;
};

}  // namespace cosim::flow
