// One ALE time step: grid motion, predictor, projection, guard. See ale_solver.hpp.
#include "cosim/flow/ale_solver.hpp"

#include "cosim/common/reduction.hpp"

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
    : geometry_(geometry),
      props_(props),
      grid_(grid),
      mesh_(build_mesh(grid, geometry)),
      pressure_solver_(props.pressure) {
  if (props.time_scheme == TimeScheme::Bdf2 && props.predictor != Predictor::Implicit)
    throw std::invalid_argument("AleFlowSolver: the BDF2 time scheme needs the implicit predictor");
  bc_.resize(mesh_);
  const int nc = mesh_.cells();
  u_.assign(nc, 0), v_.assign(nc, 0), p_.assign(nc, 0), q_.assign(nc, 0), gpx_.assign(nc, 0), gpy_.assign(nc, 0);
  flux_.assign(mesh_.faces(), 0), grid_flux_.assign(mesh_.faces(), 0);
}

void AleFlowSolver::initialise(const std::vector<double>& u, const std::vector<double>& v, double t0) {
  if (static_cast<int>(u.size()) != mesh_.cells() || static_cast<int>(v.size()) != mesh_.cells())
    throw std::invalid_argument("AleFlowSolver::initialise: field size differs from the cell count");
  u_ = u, v_ = v, t_ = t0;
  previous_ = PreviousTimeLevel{};                  // BDF2 starts with one Euler step
  if (baffle_.active()) baffle_.reset(mesh_, bc_);  // the initial projection treats the fabric as solid
  std::fill(p_.begin(), p_.end(), 0.0);
  std::fill(gpx_.begin(), gpx_.end(), 0.0), std::fill(gpy_.begin(), gpy_.end(), 0.0);
  std::fill(grid_flux_.begin(), grid_flux_.end(), 0.0);
  // Fluxes of the interpolated field, projected (q is a potential, not a pressure).
  // The walls carry the flux of their velocity at t0: a body that is already
  // moving starts in the potential flow of that motion, the flow an impulsive
  // start sets up at once (docs/fluid.md, "Starting states").
  predictor_fluxes(mesh_, bc_, u_, v_, p_, gpx_, gpy_, 0.0, initial_wall_fluxes(), flux_);
  StepReport r;
  std::vector<double> q(mesh_.cells(), 0.0);
  project(0.0, q, r);
}

void AleFlowSolver::set_pressure(const std::vector<double>& p) {
  if (static_cast<int>(p.size()) != mesh_.cells())
    throw std::invalid_argument("AleFlowSolver::set_pressure: field size differs from the cell count");
  p_ = p;
  pressure_gradient();
}

std::vector<double> AleFlowSolver::initial_wall_fluxes() const {
  std::vector<double> G(mesh_.faces(), 0.0);
  for (int s = 0; s < 4; ++s) {
    const Side side = static_cast<Side>(s);
    if (bc_[side].kind != BoundaryKind::Wall) continue;
    for (int k = 0; k < mesh_.side_faces(side); ++k) {
      const int f = mesh_.boundary_face(side, k);
      G[f] = bc_[side].u[k] * mesh_.sx[f] + bc_[side].v[k] * mesh_.sy[f];
    }
  }
  return G;
}

void AleFlowSolver::set_porous_baffle(PorousBaffle baffle) {
  baffle.check(mesh_, bc_);
  baffle_ = std::move(baffle);
  if (baffle_.active()) baffle_.reset(mesh_, bc_);
  operator_current_ = false;
}

void AleFlowSolver::move_grid(const StructuredGrid& next) {
  if (next.ni != grid_.ni || next.nj != grid_.nj) throw std::invalid_argument("move_grid: grid size changed");
  next_ = next;
  moved_ = true;
}

AleFlowSolver::Checkpoint AleFlowSolver::checkpoint() {
  Checkpoint c;
  checkpoint_into(c);
  return c;
}

void AleFlowSolver::checkpoint_into(Checkpoint& c) {
  operator_current_ = false;
  c.grid = grid_, c.next = next_, c.moved = moved_, c.mesh = mesh_, c.bc = bc_;
  c.u = u_, c.v = v_, c.p = p_, c.flux = flux_, c.grid_flux = grid_flux_, c.q = q_, c.gpx = gpx_, c.gpy = gpy_;
  c.t = t_, c.step = step_;
  c.porous = baffle_.state();
  c.previous = previous_;
}

void AleFlowSolver::restore(const Checkpoint& c) {
  grid_ = c.grid, next_ = c.next, moved_ = c.moved, mesh_ = c.mesh, bc_ = c.bc;
  u_ = c.u, v_ = c.v, p_ = c.p, flux_ = c.flux, grid_flux_ = c.grid_flux, q_ = c.q, gpx_ = c.gpx, gpy_ = c.gpy;
  t_ = c.t, step_ = c.step;
  previous_ = c.previous;
  if (baffle_.active()) baffle_.restore(c.porous);
  operator_current_ = false;
}

void AleFlowSolver::archive_state(StateArchive& a) {
  auto s = a.scope("flow");
  grid::archive_grid(a, "grid", grid_), grid::archive_grid(a, "next", next_);
  a.field("moved", moved_);
  {
    auto m = a.scope("mesh");
    a.field("ni", mesh_.ni), a.field("nj", mesh_.nj);
    a.field("volume", mesh_.volume), a.field("xc", mesh_.xc), a.field("yc", mesh_.yc), a.field("wedge", mesh_.wedge);
    a.field("sx", mesh_.sx), a.field("sy", mesh_.sy), a.field("fx", mesh_.fx), a.field("fy", mesh_.fy);
    a.field("area", mesh_.area), a.field("minus", mesh_.minus), a.field("plus", mesh_.plus);
    a.field("plus_weight", mesh_.plus_weight), a.field("normal_coeff", mesh_.normal_coeff);
  }
  for (int k = 0; k < 4; ++k) {
    auto side = a.scope("bc" + std::to_string(k));
    a.field("u", bc_.sides[k].u), a.field("v", bc_.sides[k].v), a.field("through", bc_.sides[k].through);
  }
  a.field("u", u_), a.field("v", v_), a.field("p", p_), a.field("flux", flux_), a.field("grid_flux", grid_flux_);
  a.field("q", q_), a.field("gpx", gpx_), a.field("gpy", gpy_);
  a.field("t_s", t_), a.field("step", step_);
  PorousBaffle::State porous = baffle_.state();
  a.field("porous_velocity", porous.velocity), a.field("porous_flow", porous.flow);
  {
    auto b = a.scope("bdf2_previous_level");  // time_scheme.hpp; empty with Euler
    a.field("valid", previous_.valid), a.field("dt_s", previous_.dt);
    a.field("u", previous_.u), a.field("v", previous_.v), a.field("volume", previous_.volume);
    a.field("swept", previous_.swept), a.field("flux", previous_.flux);
  }
  if (a.saving()) return;
  if (baffle_.active()) baffle_.restore(porous);
  operator_current_ = false;  // as after a checkpoint: the pressure operator is rebuilt
}

void AleFlowSolver::project(double dt_over_rho, std::vector<double>& q, StepReport& report) {
  // The baffle's links depend on dt and on the last through-flow: a new operator every step.
  const bool porous = baffle_.active() && dt_over_rho > 0;
  std::vector<PressureLink> links;
  if (porous) links = baffle_.prepare(mesh_, p_, gpx_, gpy_, dt_over_rho, flux_);
  divergence(mesh_, flux_, div_);
  const int nc = mesh_.cells();
  rhs_.resize(nc);
  for (int c = 0; c < nc; ++c) rhs_[c] = -div_[c];
  const double reference = std::sqrt(dot_product(flux_.data(), flux_.data(), flux_.size()));
  if (!operator_current_ || porous) {
    pressure_solver_.set_operator(mesh_, links);
    operator_current_ = !porous;
  }
  PressureSolveReport pr = props_.nonorthogonal_pressure
                               ? nonorthogonal_.solve(mesh_, links, pressure_solver_, rhs_, q, reference)
                               : pressure_solver_.solve(rhs_, q, reference);
  report.pressure_iterations = pr.iterations;
  report.pressure_residual = pr.residual;
  if (!pr.converged) {
    std::ostringstream s;
    s << "pressure solve did not converge at step " << step_ + 1 << ", t = " << t_ << " s: relative residual "
      << pr.residual << " after " << pr.iterations << " iterations (tolerance " << props_.pressure.tolerance << ")";
    throw DivergenceError(s.str(), step_ + 1, t_, -1, -1);
  }
  correct_fluxes(mesh_, q, flux_);
  if (props_.nonorthogonal_pressure) nonorthogonal_.add_to_fluxes(mesh_, q, -1.0, flux_);
  if (porous) baffle_.correct(mesh_, q, flux_, bc_);
  correct_velocity(mesh_, q, u_, v_, faces_, gx_, gy_);
  divergence(mesh_, flux_, div_);
  double worst = 0;
  for (int c = 0; c < nc; ++c) worst = std::max(worst, std::abs(div_[c]) / mesh_.volume[c]);
  report.max_divergence = worst;
}

void AleFlowSolver::pressure_gradient() {
  pressure_boundary_values(mesh_, p_, gpx_, gpy_, faces_);
  gauss_gradient(mesh_, p_, faces_, gpx_, gpy_);
}

StepReport AleFlowSolver::advance(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("AleFlowSolver::advance: dt must be positive");
  const int nc = mesh_.cells(), nf = mesh_.faces();
  // BDF2 (time_scheme.hpp): this step's weights, and level n kept as the next step's n-1.
  const bool bdf2 = props_.time_scheme == TimeScheme::Bdf2;
  const TimeWeights w = time_weights(props_.time_scheme, previous_, dt, mesh_.volume);
  PreviousTimeLevel level;
  if (bdf2) level = PreviousTimeLevel{true, dt, u_, v_, mesh_.volume, {}, flux_};
  v_old_ = mesh_.volume;
  if (moved_) {
    grid_flux_ = swept_face_volumes(grid_, next_, geometry_);
    if (bdf2) level.swept = grid_flux_;
    for (double& g : grid_flux_) g /= dt;
    grid_ = next_;
    update_mesh(grid_, mesh_);
    operator_current_ = false;
    moved_ = false;
  } else {
    std::fill(grid_flux_.begin(), grid_flux_.end(), 0.0);
  }
  if (bdf2) step_grid_flux(w, level.swept, previous_.swept, dt, grid_flux_);
  const FvMesh& m = mesh_;
  // Relative flux: the last projection's fluid flux (BDF2: extrapolated to t^{n+1}) minus the grid's.
  std::vector<double> rel(nf);
  if (bdf2) extrapolate(w, flux_, previous_.flux, rel);
  else
    rel = flux_;
  for (int f = 0; f < nf; ++f) rel[f] -= grid_flux_[f];
  // Pressure force of p^n on the new grid, and the body force at mid-step (BDF2: at t^{n+1}).
  pressure_gradient();
  std::vector<double> fu(nc), fv(nc);
  const double rho = props_.density;
  for (int c = 0; c < nc; ++c) {
    double ax = 0, ay = 0;
    if (source_) source_(m.xc[c], m.yc[c], t_ + (bdf2 ? dt : 0.5 * dt), ax, ay);
    fu[c] = m.volume[c] * (ax - gpx_[c] / rho);
    fv[c] = m.volume[c] * (ay - gpy_[c] / rho);
  }
  StepReport report;
  if (bdf2) bdf2_predictor(dt, w, rel, fu, fv, report);
  else if (props_.predictor == Predictor::Implicit)
    implicit_predictor(dt, rel, fu, fv, report);
  else
    heun_predictor(dt, rel, fu, fv);
  // Projection: the increment's time scale is dt / a0 (BDF2's weight of u^{n+1}; Euler: dt).
  const double dt_projection = dt / w.a0;
  predictor_fluxes(m, bc_, u_, v_, p_, gpx_, gpy_, dt_projection / rho, grid_flux_, flux_);
  if (props_.nonorthogonal_pressure) nonorthogonal_.add_to_fluxes(m, p_, -dt_projection / rho, flux_);
  project(dt_projection / rho, q_, report);
  for (int c = 0; c < nc; ++c) p_[c] += rho * q_[c] / dt_projection;
  // Pressure level: zero mean over the far-field cells, when there is a far field.
  double sum = 0, area = 0;
  for (int s = 0; s < 4; ++s) {
    Side side = static_cast<Side>(s);
    if (bc_[side].kind != BoundaryKind::FarField) continue;
    for (int k = 0; k < m.side_faces(side); ++k) {
      int f = m.boundary_face(side, k), c = m.inner_cell(f);
      double a = m.area[f];
      sum += a * p_[c], area += a;
    }
  }
  if (area > 0)
    for (double& p : p_) p -= sum / area;
  pressure_gradient();
  if (bdf2) previous_ = std::move(level);
  t_ += dt;
  ++step_;
  check_divergence(m, u_, v_, p_, props_.max_speed, step_, t_);
  return report;
}

// Heun (SSP-RK2) stages on V u: the GCL holds at each stage because the
// fluid fluxes are divergence-free and sum G = (V_new - V_old) / dt.
void AleFlowSolver::heun_predictor(double dt, const std::vector<double>& rel, const std::vector<double>& fu,
                                   const std::vector<double>& fv) {
  const FvMesh& m = mesh_;
  const int nc = m.cells();
  const std::vector<double>& v_old = v_old_;
  const double nu = props_.kinematic_viscosity;
  momentum_rate(m, bc_, nu, rel, u_, v_, work_, ru1_, rv1_);
  u1_.resize(nc), v1_.resize(nc);
  for (int c = 0; c < nc; ++c) {
    u1_[c] = (v_old[c] * u_[c] + dt * (ru1_[c] + fu[c])) / m.volume[c];
    v1_[c] = (v_old[c] * v_[c] + dt * (rv1_[c] + fv[c])) / m.volume[c];
  }
  momentum_rate(m, bc_, nu, rel, u1_, v1_, work_, ru2_, rv2_);
  for (int c = 0; c < nc; ++c) {
    u_[c] = (v_old[c] * u_[c] + dt * (0.5 * (ru1_[c] + ru2_[c]) + fu[c])) / m.volume[c];
    v_[c] = (v_old[c] * v_[c] + dt * (0.5 * (rv1_[c] + rv2_[c]) + fv[c])) / m.volume[c];
  }
}

// Backward Euler in delta form (implicit_momentum.hpp): the right-hand side
// is the explicit Euler change of V u.
void AleFlowSolver::implicit_predictor(double dt, const std::vector<double>& rel, const std::vector<double>& fu,
                                       const std::vector<double>& fv, StepReport& report) {
  const FvMesh& m = mesh_;
  const int nc = m.cells();
  const double nu = props_.kinematic_viscosity;
  momentum_rate(m, bc_, nu, rel, u_, v_, work_, ru1_, rv1_);
  for (int c = 0; c < nc; ++c) {
    ru1_[c] = (v_old_[c] - m.volume[c]) * u_[c] + dt * (ru1_[c] + fu[c]);
    rv1_[c] = (v_old_[c] - m.volume[c]) * v_[c] + dt * (rv1_[c] + fv[c]);
  }
  implicit_.assemble(m, nu, dt, rel);
  ImplicitSolveReport r = implicit_.solve(ru1_, rv1_, u1_, v1_, props_.implicit_tolerance, props_.implicit_max_sweeps);
  report.momentum_sweeps = r.sweeps;
  for (int c = 0; c < nc; ++c) u_[c] += u1_[c], v_[c] += v1_[c];
}

double AleFlowSolver::stable_dt(double cfl, double extra_speed) const {
  const FvMesh& m = mesh_;
  std::vector<double> rate(m.cells(), 0.0);
  const double nu = props_.kinematic_viscosity;
  for (int f = 0; f < m.faces(); ++f) {
    double r = 0.5 * (std::abs(flux_[f] - grid_flux_[f]) + extra_speed * m.area[f]) + nu * m.normal_coeff[f];
    if (m.minus[f] >= 0) rate[m.minus[f]] += r;
    if (m.plus[f] >= 0) rate[m.plus[f]] += r;
  }
  double worst = 0;
  for (int c = 0; c < m.cells(); ++c) worst = std::max(worst, rate[c] / m.volume[c]);
  return worst > 0 ? cfl / worst : 1e300;
}

std::vector<double> AleFlowSolver::boundary_pressure(Side side) const {
  const FvMesh& m = mesh_;
  std::vector<double> out(m.side_faces(side));
  for (int k = 0; k < m.side_faces(side); ++k) {
    out[k] = extrapolated_face_pressure(m, m.boundary_face(side, k), p_, gpx_, gpy_);
  }
  return out;
}

WallForce AleFlowSolver::wall_force(Side side) const {
  const FvMesh& m = mesh_;
  WallForce w;
  std::vector<double> pw = boundary_pressure(side);
  const double mu = props_.density * props_.kinematic_viscosity;
  const BoundarySide& b = bc_[side];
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
    if (!b.through.empty()) boundary_velocity(m, bc_, f, u_[c], v_[c], ub, vb);
    const double fvx = mu * m.normal_coeff[f] * (u_[c] - ub), fvy = mu * m.normal_coeff[f] * (v_[c] - vb);
    w.viscous_x += fvx, w.viscous_y += fvy;
    // The work on the fabric: its own velocity, not the air's through it.
    w.pressure_power += fpx * b.u[k] + fpy * b.v[k];
    w.viscous_power += fvx * b.u[k] + fvy * b.v[k];
  }
  return w;
}

double AleFlowSolver::kinetic_energy() const {
  double e = 0.0;
  for (int c = 0; c < mesh_.cells(); ++c) e += mesh_.volume[c] * (u_[c] * u_[c] + v_[c] * v_[c]);
  return 0.5 * props_.density * e;
}

std::vector<double> AleFlowSolver::vertex_field(const std::vector<double>& cell) const {
  const FvMesh& m = mesh_;
  std::vector<double> sum(grid_.vertices(), 0.0), weight(grid_.vertices(), 0.0);
  for (int i = 0; i < m.ni; ++i)
    for (int j = 0; j < m.nj; ++j) {
      int c = m.cell(i, j);
      double w = m.volume[c];
      for (int di = 0; di < 2; ++di)
        for (int dj = 0; dj < 2; ++dj) {
          std::size_t k = grid_.at(i + di, j + dj);
          sum[k] += w * cell[c], weight[k] += w;
        }
    }
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = weight[k] > 0 ? sum[k] / weight[k] : 0.0;
  return sum;
}

}  // namespace cosim::flow
