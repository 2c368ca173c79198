// One ALE time step: grid motion, predictor, projection, guard. See ale_solver.hpp.
#include "cosim/flow/ale_solver.hpp"

#include "cosim/common/reduction.hpp"
#include "cosim/common/state_fields.hpp"

#include "cosim/flow/divergence_guard.hpp"
#include "cosim/flow/gradients.hpp"
#include "cosim/flow/grid_motion.hpp"
#include "cosim/flow/projection.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cosim::flow {

AleFlowSolver::AleFlowSolver(const StructuredGrid& grid, Geometry geometry, const FlowProperties& props)
    : geometry_(geometry), props_(props), pressure_solver_(props.pressure) {
  state_.grid = grid;
  state_.mesh = build_mesh(grid, geometry);
  if (props.time_scheme == TimeScheme::Bdf2 && props.predictor != Predictor::Implicit)
    throw std::invalid_argument("AleFlowSolver: the BDF2 time scheme needs the implicit predictor");
  state_.bc.resize(state_.mesh);
  const int nc = state_.mesh.cells();
  state_.u.assign(nc, 0), state_.v.assign(nc, 0), state_.p.assign(nc, 0), state_.q.assign(nc, 0),
      state_.gpx.assign(nc, 0), state_.gpy.assign(nc, 0);
  state_.flux.assign(state_.mesh.faces(), 0), state_.grid_flux.assign(state_.mesh.faces(), 0);
  turbulence_ = SaTransport(props.turbulence);
}

void AleFlowSolver::initialise(const std::vector<double>& u, const std::vector<double>& v, double t0) {
  if (static_cast<int>(u.size()) != state_.mesh.cells() || static_cast<int>(v.size()) != state_.mesh.cells())
    throw std::invalid_argument("AleFlowSolver::initialise: field size differs from the cell count");
  state_.u = u, state_.v = v, state_.t = t0;
  state_.previous = PreviousTimeLevel{};  // BDF2 starts with one Euler step
  if (baffle_.active())
    baffle_.reset(state_.mesh, state_.bc, state_.porous);  // the initial projection treats the fabric as solid
  std::fill(state_.p.begin(), state_.p.end(), 0.0);
  std::fill(state_.gpx.begin(), state_.gpx.end(), 0.0), std::fill(state_.gpy.begin(), state_.gpy.end(), 0.0);
  std::fill(state_.grid_flux.begin(), state_.grid_flux.end(), 0.0);
  // Fluxes of the interpolated field, projected (q is a potential, not a pressure).
  // The walls carry the flux of their velocity at t0: a body that is already
  // moving starts in the potential flow of that motion, the flow an impulsive
  // start sets up at once (docs/fluid.md, "Starting states").
  predictor_fluxes(state_.mesh, state_.bc, state_.u, state_.v, state_.p, state_.gpx, state_.gpy, 0.0,
                   initial_wall_fluxes(), state_.flux);
  StepReport r;
  std::vector<double> q(state_.mesh.cells(), 0.0);
  project(0.0, q, r);
  if (props_.turbulence.active()) {  // the free stream's nu~ everywhere (docs/fluid.md, "Turbulence")
    state_.nu_tilde.assign(state_.mesh.cells(), turbulence_.freestream(props_.kinematic_viscosity));
    turbulence_.update_distance(state_.grid, state_.mesh, state_.bc);
    distance_step_ = state_.step;
    update_effective_viscosity();
  }
}

void AleFlowSolver::set_pressure(const std::vector<double>& p) {
  if (static_cast<int>(p.size()) != state_.mesh.cells())
    throw std::invalid_argument("AleFlowSolver::set_pressure: field size differs from the cell count");
  state_.p = p;
  pressure_gradient();
}

std::vector<double> AleFlowSolver::initial_wall_fluxes() const {
  std::vector<double> G(state_.mesh.faces(), 0.0);
  for (int s = 0; s < 4; ++s) {
    const Side side = static_cast<Side>(s);
    if (state_.bc[side].kind != BoundaryKind::Wall) continue;
    for (int k = 0; k < state_.mesh.side_faces(side); ++k) {
      const int f = state_.mesh.boundary_face(side, k);
      G[f] = state_.bc[side].u[k] * state_.mesh.sx[f] + state_.bc[side].v[k] * state_.mesh.sy[f];
    }
  }
  return G;
}

void AleFlowSolver::set_porous_baffle(PorousBaffle baffle) {
  baffle.check(state_.mesh, state_.bc);
  baffle_ = std::move(baffle);
  if (baffle_.active()) baffle_.reset(state_.mesh, state_.bc, state_.porous);
  operator_current_ = false;
}

void AleFlowSolver::move_grid(const StructuredGrid& next) {
  if (next.ni != state_.grid.ni || next.nj != state_.grid.nj)
    throw std::invalid_argument("move_grid: grid size changed");
  state_.next = next;
  state_.moved = true;
}

void AleFlowSolver::checkpoint_into(FlowState& c) {
  operator_current_ = false;  // the first attempt rebuilds the operator as a repeat will
  c = state_;
}

void AleFlowSolver::restore(const FlowState& c) {
  state_ = c;
  operator_current_ = false;
  update_effective_viscosity();
}

void AleFlowSolver::archive_state(StateArchive& a) {
  auto s = a.scope("flow");
  archive_fields(a, state_);
  distance_step_ = -1;        // a loaded grid: the wall distance is computed afresh
  operator_current_ = false;  // as after a checkpoint: the pressure operator is rebuilt
  update_effective_viscosity();
}

void AleFlowSolver::project(double dt_over_rho, std::vector<double>& q, StepReport& report) {
  // The baffle's links depend on dt and on the last through-flow: a new operator every step.
  const bool porous = baffle_.active() && dt_over_rho > 0;
  std::vector<PressureLink> links;
  if (porous)
    links = baffle_.prepare(state_.mesh, state_.p, state_.gpx, state_.gpy, dt_over_rho, state_.porous, state_.flux);
  divergence(state_.mesh, state_.flux, div_);
  const int nc = state_.mesh.cells();
  rhs_.resize(nc);
  for (int c = 0; c < nc; ++c) rhs_[c] = -div_[c];
  const double reference = std::sqrt(dot_product(state_.flux.data(), state_.flux.data(), state_.flux.size()));
  if (!operator_current_ || porous) {
    pressure_solver_.set_operator(state_.mesh, links);
    operator_current_ = !porous;
  }
  PressureSolveReport pr = props_.nonorthogonal_pressure
                               ? nonorthogonal_.solve(state_.mesh, links, pressure_solver_, rhs_, q, reference)
                               : pressure_solver_.solve(rhs_, q, reference);
  report.pressure_iterations = pr.iterations;
  report.pressure_residual = pr.residual;
  if (!pr.converged) {
    std::ostringstream s;
    s << "pressure solve did not converge at step " << state_.step + 1 << ", t = " << state_.t
      << " s: relative residual " << pr.residual << " after " << pr.iterations << " iterations (tolerance "
      << props_.pressure.tolerance << ")";
    throw DivergenceError(s.str(), state_.step + 1, state_.t, -1, -1);
  }
  correct_fluxes(state_.mesh, q, state_.flux);
  if (props_.nonorthogonal_pressure) nonorthogonal_.add_to_fluxes(state_.mesh, q, -1.0, state_.flux);
  if (porous) baffle_.correct(state_.mesh, q, state_.flux, state_.bc, state_.porous);
  correct_velocity(state_.mesh, q, state_.u, state_.v, faces_, gx_, gy_);
  divergence(state_.mesh, state_.flux, div_);
  double worst = 0;
  for (int c = 0; c < nc; ++c) worst = std::max(worst, std::abs(div_[c]) / state_.mesh.volume[c]);
  report.max_divergence = worst;
}

void AleFlowSolver::pressure_gradient() {
  pressure_boundary_values(state_.mesh, state_.p, state_.gpx, state_.gpy, faces_);
  gauss_gradient(state_.mesh, state_.p, faces_, state_.gpx, state_.gpy);
}

StepReport AleFlowSolver::advance(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("AleFlowSolver::advance: dt must be positive");
  const int nc = state_.mesh.cells(), nf = state_.mesh.faces();
  // BDF2 (time_scheme.hpp): this step's weights, and level n kept as the next step's n-1.
  const bool bdf2 = props_.time_scheme == TimeScheme::Bdf2;
  const TimeWeights w = time_weights(props_.time_scheme, state_.previous, dt, state_.mesh.volume);
  PreviousTimeLevel level;
  if (bdf2) level = PreviousTimeLevel{true, dt, state_.u, state_.v, state_.mesh.volume, {}, state_.flux};
  v_old_ = state_.mesh.volume;
  // The wall distance of the step's starting grid, the same for every
  // iteration of a coupling window (and for its repeats): computed once a step.
  if (props_.turbulence.active() && distance_step_ != state_.step) {
    turbulence_.update_distance(state_.grid, state_.mesh, state_.bc);
    distance_step_ = state_.step;
  }
  if (state_.moved) {
    state_.grid_flux = swept_face_volumes(state_.grid, state_.next, geometry_);
    if (bdf2) level.swept = state_.grid_flux;
    for (double& g : state_.grid_flux) g /= dt;
    state_.grid = state_.next;
    update_mesh(state_.grid, state_.mesh);
    operator_current_ = false;
    state_.moved = false;
  } else {
    std::fill(state_.grid_flux.begin(), state_.grid_flux.end(), 0.0);
  }
  if (props_.turbulence.active()) {
    // nu~ takes a backward-Euler step: this step's swept volumes, before BDF2 combines them.
    swept_rate_ = state_.grid_flux;
  }
  if (bdf2) step_grid_flux(w, level.swept, state_.previous.swept, dt, state_.grid_flux);
  const FvMesh& m = state_.mesh;
  // Relative flux: the last projection's fluid flux (BDF2: extrapolated to t^{n+1}) minus the grid's.
  std::vector<double> rel(nf);
  if (bdf2) extrapolate(w, state_.flux, state_.previous.flux, rel);
  else
    rel = state_.flux;
  for (int f = 0; f < nf; ++f) rel[f] -= state_.grid_flux[f];
  // Pressure force of p^n on the new grid, and the body force at mid-step (BDF2: at t^{n+1}).
  pressure_gradient();
  std::vector<double> fu(nc), fv(nc);
  const double rho = props_.density;
  for (int c = 0; c < nc; ++c) {
    double ax = 0, ay = 0;
    if (source_) source_(m.xc[c], m.yc[c], state_.t + (bdf2 ? dt : 0.5 * dt), ax, ay);
    fu[c] = m.volume[c] * (ax - state_.gpx[c] / rho);
    fv[c] = m.volume[c] * (ay - state_.gpy[c] / rho);
  }
  StepReport report;
  if (bdf2) bdf2_predictor(dt, w, rel, fu, fv, report);
  else if (props_.predictor == Predictor::Implicit)
    implicit_predictor(dt, rel, fu, fv, report);
  else
    heun_predictor(dt, rel, fu, fv);
  // Projection: the increment's time scale is dt / a0 (BDF2's weight of u^{n+1}; Euler: dt).
  const double dt_projection = dt / w.a0;
  predictor_fluxes(m, state_.bc, state_.u, state_.v, state_.p, state_.gpx, state_.gpy, dt_projection / rho,
                   state_.grid_flux, state_.flux);
  if (props_.nonorthogonal_pressure) nonorthogonal_.add_to_fluxes(m, state_.p, -dt_projection / rho, state_.flux);
  project(dt_projection / rho, state_.q, report);
  for (int c = 0; c < nc; ++c) state_.p[c] += rho * state_.q[c] / dt_projection;
  // Pressure level: zero mean over the far-field cells, when there is a far field.
  double sum = 0, area = 0;
  for (int s = 0; s < 4; ++s) {
    Side side = static_cast<Side>(s);
    if (state_.bc[side].kind != BoundaryKind::FarField) continue;
    for (int k = 0; k < m.side_faces(side); ++k) {
      int f = m.boundary_face(side, k), c = m.inner_cell(f);
      double a = m.area[f];
      sum += a * state_.p[c], area += a;
    }
  }
  if (area > 0)
    for (double& p : state_.p) p -= sum / area;
  pressure_gradient();
  if (bdf2) state_.previous = std::move(level);
  state_.t += dt;
  ++state_.step;
  check_divergence(m, state_.u, state_.v, state_.p, props_.max_speed, state_.step, state_.t);
  if (props_.turbulence.active()) turbulence_step(dt, report);
  return report;
}

void AleFlowSolver::turbulence_step(double dt, StepReport& report) {
  const FvMesh& m = state_.mesh;
  std::vector<double>& rel = turbulence_flux_;
  rel.resize(m.faces());
  for (int f = 0; f < m.faces(); ++f) rel[f] = state_.flux[f] - swept_rate_[f];
  // Production sees the meridian-plane vorticity |du_r/dy - du_y/dr| (no swirl) of the
  // velocity gradient the step's momentum rate took last, on this grid.
  vorticity_.resize(m.cells());
  for (int c = 0; c < m.cells(); ++c) vorticity_[c] = std::abs(work_.guy[c] - work_.gvx[c]);
  const TurbulenceReport t = turbulence_.advance(m, state_.bc, props_.kinematic_viscosity, dt, v_old_, rel, vorticity_,
                                                 state_.nu_tilde, state_.step, state_.t);
  report.turbulence_sweeps = t.sweeps;
  report.max_eddy_viscosity_ratio = t.max_eddy_viscosity_ratio;
  update_effective_viscosity();
}

void AleFlowSolver::update_effective_viscosity() {
  if (!props_.turbulence.active()) return;
  turbulence_.effective_viscosity(state_.mesh, state_.bc, props_.kinematic_viscosity, state_.nu_tilde, nu_faces_,
                                  nu_cells_);
}

std::vector<double> AleFlowSolver::eddy_viscosity() const {
  std::vector<double> nu_t(state_.nu_tilde.size());
  const physics::SpalartAllmaras closure;
  for (std::size_t c = 0; c < nu_t.size(); ++c)
    nu_t[c] = closure.eddy_viscosity(state_.nu_tilde[c], props_.kinematic_viscosity);
  return nu_t;
}

// Heun (SSP-RK2) stages on V u: the GCL holds at each stage because the
// fluid fluxes are divergence-free and sum G = (V_new - V_old) / dt.
void AleFlowSolver::heun_predictor(double dt, const std::vector<double>& rel, const std::vector<double>& fu,
                                   const std::vector<double>& fv) {
  const FvMesh& m = state_.mesh;
  const int nc = m.cells();
  const std::vector<double>& v_old = v_old_;
  const Viscosity nu = viscosity();
  momentum_rate(m, state_.bc, nu, rel, state_.u, state_.v, work_, ru1_, rv1_);
  u1_.resize(nc), v1_.resize(nc);
  for (int c = 0; c < nc; ++c) {
    u1_[c] = (v_old[c] * state_.u[c] + dt * (ru1_[c] + fu[c])) / m.volume[c];
    v1_[c] = (v_old[c] * state_.v[c] + dt * (rv1_[c] + fv[c])) / m.volume[c];
  }
  momentum_rate(m, state_.bc, nu, rel, u1_, v1_, work_, ru2_, rv2_);
  for (int c = 0; c < nc; ++c) {
    state_.u[c] = (v_old[c] * state_.u[c] + dt * (0.5 * (ru1_[c] + ru2_[c]) + fu[c])) / m.volume[c];
    state_.v[c] = (v_old[c] * state_.v[c] + dt * (0.5 * (rv1_[c] + rv2_[c]) + fv[c])) / m.volume[c];
  }
}

// Backward Euler in delta form (implicit_momentum.hpp): the right-hand side
// is the explicit Euler change of V u.
void AleFlowSolver::implicit_predictor(double dt, const std::vector<double>& rel, const std::vector<double>& fu,
                                       const std::vector<double>& fv, StepReport& report) {
  const FvMesh& m = state_.mesh;
  const int nc = m.cells();
  const Viscosity nu = viscosity();
  momentum_rate(m, state_.bc, nu, rel, state_.u, state_.v, work_, ru1_, rv1_);
  for (int c = 0; c < nc; ++c) {
    ru1_[c] = (v_old_[c] - m.volume[c]) * state_.u[c] + dt * (ru1_[c] + fu[c]);
    rv1_[c] = (v_old_[c] - m.volume[c]) * state_.v[c] + dt * (rv1_[c] + fv[c]);
  }
  implicit_.assemble(m, nu, dt, rel);
  ImplicitSolveReport r = implicit_.solve(ru1_, rv1_, u1_, v1_, props_.implicit_tolerance, props_.implicit_max_sweeps);
  report.momentum_sweeps = r.sweeps;
  for (int c = 0; c < nc; ++c) state_.u[c] += u1_[c], state_.v[c] += v1_[c];
}

double AleFlowSolver::stable_dt(double cfl, double extra_speed) const {
  const FvMesh& m = state_.mesh;
  std::vector<double> rate(m.cells(), 0.0);
  const Viscosity nu = viscosity();
  for (int f = 0; f < m.faces(); ++f) {
    double r = 0.5 * (std::abs(state_.flux[f] - state_.grid_flux[f]) + extra_speed * m.area[f]) +
               nu.at_face(f) * m.normal_coeff[f];
    if (m.minus[f] >= 0) rate[m.minus[f]] += r;
    if (m.plus[f] >= 0) rate[m.plus[f]] += r;
  }
  double worst = 0;
  for (int c = 0; c < m.cells(); ++c) worst = std::max(worst, rate[c] / m.volume[c]);
  return worst > 0 ? cfl / worst : 1e300;
}

std::vector<double> AleFlowSolver::boundary_pressure(Side side) const {
  const FvMesh& m = state_.mesh;
  std::vector<double> out(m.side_faces(side));
  for (int k = 0; k < m.side_faces(side); ++k) {
    out[k] = extrapolated_face_pressure(m, m.boundary_face(side, k), state_.p, state_.gpx, state_.gpy);
  }
  return out;
}

WallForce AleFlowSolver::wall_force(Side side) const {
  const FvMesh& m = state_.mesh;
  WallForce w;
  std::vector<double> pw = boundary_pressure(side);
  const double mu = props_.density * props_.kinematic_viscosity;
  const BoundarySide& b = state_.bc[side];
  for (int k = 0; k < m.side_faces(side); ++k) {
    int f = m.boundary_face(side, k), c = m.inner_cell(f);
    // Outward normal of the fluid domain is into the body; the fluid pushes with
    // -p n_fluid_out... i.e. the body feels p along the normal pointing out of the fluid.
    double out = m.minus[f] >= 0 ? 1.0 : -1.0;  // S relative to the fluid's outward normal
    const double fpx = pw[k] * out * m.sx[f], fpy = pw[k] * out * m.sy[f];
    w.pressure_x += fpx, w.pressure_y += fpy;
    // Wall shear: mu (u_c - u_wall) |S| / d_n drags the body along with the fluid. At a porous
    // face u_wall includes the through-flow (the fabric's velocity plus w n), whose normal part
    // is the flow through the fabric, not a shear.
    double ub = b.u[k], vb = b.v[k];
    if (!b.through.empty()) boundary_velocity(m, state_.bc, f, state_.u[c], state_.v[c], ub, vb);
    const double fvx = mu * m.normal_coeff[f] * (state_.u[c] - ub), fvy = mu * m.normal_coeff[f] * (state_.v[c] - vb);
    w.viscous_x += fvx, w.viscous_y += fvy;
    // The work on the fabric: its own velocity, not the air's through it.
    w.pressure_power += fpx * b.u[k] + fpy * b.v[k];
    w.viscous_power += fvx * b.u[k] + fvy * b.v[k];
  }
  return w;
}

double AleFlowSolver::kinetic_energy() const {
  double e = 0.0;
  for (int c = 0; c < state_.mesh.cells(); ++c)
    e += state_.mesh.volume[c] * (state_.u[c] * state_.u[c] + state_.v[c] * state_.v[c]);
  return 0.5 * props_.density * e;
}

std::vector<double> AleFlowSolver::vertex_field(const std::vector<double>& cell) const {
  const FvMesh& m = state_.mesh;
  std::vector<double> sum(state_.grid.vertices(), 0.0), weight(state_.grid.vertices(), 0.0);
  for (int i = 0; i < m.ni; ++i)
    for (int j = 0; j < m.nj; ++j) {
      int c = m.cell(i, j);
      double w = m.volume[c];
      for (int di = 0; di < 2; ++di)
        for (int dj = 0; dj < 2; ++dj) {
          std::size_t k = state_.grid.at(i + di, j + dj);
          sum[k] += w * cell[c], weight[k] += w;
        }
    }
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = weight[k] > 0 ? sum[k] / weight[k] : 0.0;
  return sum;
}

}  // namespace cosim::flow
