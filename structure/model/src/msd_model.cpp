// Assembly of eqs (3)-(6) for all nodes; see msd_model.hpp for the layout.
#include "cosim/structure/msd_model.hpp"

#include "cosim/structure/cala_loads.hpp"
#include "cosim/structure/initial_shape.hpp"
#include "cosim/structure/line_drag.hpp"
#include "cosim/structure/normal_damping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

MsdModel::MsdModel(const MsdParameters& parameters)
    : p_(parameters), half_gore_(parameters.gores), n_(parameters.canopy_nodes), nl_(parameters.line_nodes), nodes_(n_ + nl_ + 1) {
  if (n_ < 3) throw std::invalid_argument("the canopy needs at least 3 nodes");
  // State offsets: apex [y, v], planar nodes [x, y, u, v], payload [y, v].
  offset_.resize(nodes_);
  int o = 0;
  for (int k = 0; k < nodes_; ++k) {
    offset_[k] = o;
    o += planar(k) ? 4 : 2;
  }
  state_size_ = o;
  payload_offset_ = offset_[nodes_ - 1];

  const double N = p_.gores, sin_h = std::sin(kPi / N);
  const double S = p_.canopy_radial_length(), h = S / (n_ - 1);
  const double hl = p_.line_length / (nl_ + 1);

  // Constructed stations and gore widths w = 2 s sin(pi/N) (one gore per radial).
  s0_.resize(n_);
  w_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    s0_[k] = (k == n_ - 1) ? S : k * h;
    w_[k] = 2.0 * s0_[k] * sin_h;
  }

  // Lumped masses (per radial): the gore band [s - h/2, s + h/2] of one gore
  // width, area int w ds = sin(pi/N) (sb^2 - sa^2), plus the radial tape; half
  // of each adjacent line segment; 1/N of the payload.
  mass_.assign(nodes_, 0.0);
  cn_.assign(n_, 0.0);
  for (int k = 0; k < n_; ++k) {
    const double sa = std::max(0.0, s0_[k] - 0.5 * h), sb = std::min(S, s0_[k] + 0.5 * h);
    const double area = sin_h * (sb * sb - sa * sa);
    mass_[k] = p_.fabric_areal_density * area + p_.radial_linear_density * (sb - sa);
    cn_[k] = p_.normal_damping * area;  // Cn_i of eqs (3)-(4)
  }
  for (int j = n_ - 1; j < nodes_ - 1; ++j) {  // line segments j -> j+1
    mass_[j] += 0.5 * p_.line_linear_density * hl;
    mass_[j + 1] += 0.5 * p_.line_linear_density * hl;
  }
  mass_[nodes_ - 1] += p_.payload_mass / N;

  // Segments: canopy radial (tape EA plus the gore cloth's share E t w), lines.
  seg_.resize(nodes_ - 1);
  for (int j = 0; j < n_ - 1; ++j) {
    const double w_mean = 0.5 * (w_[j] + w_[j + 1]);
    seg_[j].rest_length = h;
    seg_[j].stiffness = (p_.radial_stiffness + p_.fabric_stiffness * w_mean) / h;
    seg_[j].damping = p_.meridional_damping_time * seg_[j].stiffness;
  }
  for (int j = n_ - 1; j < nodes_ - 1; ++j) {
    seg_[j].rest_length = hl;
    seg_[j].stiffness = p_.line_stiffness / hl;
    seg_[j].damping = p_.line_damping_time * seg_[j].stiffness;
  }

  dp_.assign(n_, 0.0);
  for (auto* v : {&px_, &py_, &vx_, &vy_, &fx_, &fy_}) v->assign(nodes_, 0.0);
  for (auto* v : {&len_, &ex_, &ey_, &ten_}) v->assign(nodes_ - 1, 0.0);
  nx_.assign(n_, 0.0);
  ny_.assign(n_, 1.0);
  added_mass_.assign(n_, 0.0);
  hoop_.assign(n_, 0.0);
}

double MsdModel::total_mass_per_radial() const {
  double m = 0.0;
  for (double v : mass_) m += v;
  return m;
}

void MsdModel::check_pressure(const std::vector<double>& dp) const {
  if (static_cast<int>(dp.size()) != n_)
    throw std::invalid_argument("pressure has " + std::to_string(dp.size()) + " values, the canopy has " +
                                std::to_string(n_) + " nodes");
  for (std::size_t i = 0; i < dp.size(); ++i)
    if (!std::isfinite(dp[i]))
      throw std::invalid_argument("pressure at canopy node " + std::to_string(i) + " is not finite");
}

void MsdModel::set_pressure(const std::vector<double>& dp) {
  check_pressure(dp);
  dp_ = dp;
  ramp_start_.clear(), ramp_rate_.clear();
}

void MsdModel::set_pressure_ramp(double t0, double dt, const std::vector<double>& dp_start,
                                 const std::vector<double>& dp_end) {
  check_pressure(dp_start);
  check_pressure(dp_end);
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(t0))
    throw std::invalid_argument("pressure ramp: needs a finite start time and a window dt > 0");
  dp_ = dp_end;
  ramp_start_ = dp_start;
  ramp_rate_.resize(n_);
  for (int k = 0; k < n_; ++k) ramp_rate_[k] = (dp_end[k] - dp_start[k]) / dt;
  ramp_t0_ = t0;
  dp_at_t_.resize(n_);
}

std::vector<double> MsdModel::state_from_shape(const std::vector<double>& x, const std::vector<double>& y,
                                               double payload_y) const {
  if (static_cast<int>(x.size()) != nodes_ - 1 || y.size() != x.size())
    throw std::invalid_argument("shape has the wrong number of nodes");
  std::vector<double> s(state_size_, 0.0);
  for (int k = 0; k < nodes_ - 1; ++k) {
    if (planar(k)) {
      s[offset_[k]] = x[k];
      s[offset_[k] + 1] = y[k];
    } else {
      s[offset_[k]] = y[k];
    }
  }
  s[payload_offset_] = payload_y;
  return s;
}

std::vector<double> MsdModel::initial_state() const {
  const ChainShape shape = initial_shape(p_);
  std::vector<double> s = state_from_shape(shape.x, shape.y, shape.payload_y);
  // The starting motion: one axial velocity for every node (parameters.hpp).
  if (p_.initial_velocity != 0.0)
    for (int k = 0; k < nodes_; ++k) s[offset_[k] + (planar(k) ? 3 : 1)] = p_.initial_velocity;
  return s;
}

std::vector<double> MsdModel::absolute_tolerances() const {
  std::vector<double> a(state_size_);
  for (int k = 0; k < nodes_; ++k) {
    const int o = offset_[k];
    const int dof = planar(k) ? 2 : 1;
    for (int d = 0; d < dof; ++d) {
      a[o + d] = p_.integrator.position_tolerance;
      a[o + dof + d] = p_.integrator.velocity_tolerance;
    }
  }
  return a;
}

void MsdModel::evaluate(const double* y, const std::vector<double>& dp, BulgeAngleWarmStart& warm) {
  if (static_cast<int>(warm.psi.size()) != n_)
    throw std::invalid_argument("bulge-angle warm start has " + std::to_string(warm.psi.size()) +
                                " values, the canopy has " + std::to_string(n_) + " nodes");
  std::vector<double>& psi = warm.psi;
  const int P = nodes_ - 1;  // payload node
  for (int k = 0; k < nodes_; ++k) {
    const int o = offset_[k];
    if (planar(k)) {
      px_[k] = y[o], py_[k] = y[o + 1], vx_[k] = y[o + 2], vy_[k] = y[o + 3];
    } else {
      px_[k] = 0.0, py_[k] = y[o], vx_[k] = 0.0, vy_[k] = y[o + 1];
    }
    fx_[k] = 0.0;
    fy_[k] = -mass_[k] * p_.gravity;  // F4, gravity
  }

  // The power budget is a diagnostic: summed only when diagnose() asks, not in the integrator's calls.
  const bool power = power_wanted_;
  power_ = MsdPower{};
  // Meridional springs and dampers (km, Cm terms of eqs (3)-(6)).
  for (int j = 0; j < nodes_ - 1; ++j) {
    const double dx = px_[j + 1] - px_[j], dy = py_[j + 1] - py_[j];
    const double l = std::sqrt(dx * dx + dy * dy);
    double ex = 0.0, ey = -1.0;  // any unit vector: a zero-length segment is slack
    if (l > 0.0) ex = dx / l, ey = dy / l;
    const double rate = ex * (vx_[j + 1] - vx_[j]) + ey * (vy_[j + 1] - vy_[j]);
    const double T = segment_tension(seg_[j], l, rate, p_.damper_onset_strain);
    len_[j] = l, ex_[j] = ex, ey_[j] = ey, ten_[j] = T;
    // The damper's share of T works against the stretching rate; the spring's is -dE_elastic/dt.
    if (power && T > 0.0) power_.meridional_damping -= (T - seg_[j].stiffness * (l - seg_[j].rest_length)) * rate;
    fx_[j] += T * ex, fy_[j] += T * ey;
    fx_[j + 1] -= T * ex, fy_[j + 1] -= T * ey;
  }

  // Canopy nodes: CALA pressure loads and normal damping.
  pressure_axial_ = 0.0;
  const double vp = vy_[P];
  for (int k = 0; k < n_; ++k) {
    // Normal n = (sin alpha, cos alpha) of eqs (3)-(4): the tangent apex -> skirt
    // turned +90 degrees, so n points to the upper (outer) side, where dp > 0
    // pushes. Central differences inside; by symmetry the apex tangent is radial.
    double nx = 0.0, ny = 1.0;
    if (k > 0) {
      const int a = k - 1, b = (k == n_ - 1) ? k : k + 1;
      const double tx = px_[b] - px_[a], ty = py_[b] - py_[a];
      const double tl = std::sqrt(tx * tx + ty * ty);
      if (tl > 0.0) nx = -ty / tl, ny = tx / tl;
    }
    nx_[k] = nx, ny_[k] = ny;
    if (k > 0) {  // at the apex R = 0: no chord, no pressure force
      const double trib = 0.5 * (len_[k - 1] + (k < n_ - 1 ? len_[k] : 0.0));  // current radial length
      if (!mass_per_area_.empty()) added_mass_[k] = mass_per_area_[k] * trib * 2.0 * px_[k] * half_gore_.sin;
      const CalaLoad load = cala_load_per_length(dp[k], px_[k], w_[k], nx, ny, half_gore_, p_.fabric_stiffness, psi[k]);
      fx_[k] += trib * load.fr;
      fy_[k] += trib * load.fy;
      if (power) power_.pressure += trib * (load.fr * vx_[k] + load.fy * vy_[k]);
      pressure_axial_ += trib * load.fy;
      psi[k] = load.bulge.psi;
      hoop_[k] = load.bulge.tension;
    }
    const Force2 d = normal_damping_force(vx_[k], vy_[k], vp, nx, ny, cn_[k]);
    fx_[k] += d.r, fy_[k] += d.y;
    if (power) power_.normal_damping += d.r * vx_[k] + d.y * vy_[k];
  }

  // Normal drag of the line segments (DX, DY of eqs (5)-(6)), half to each end.
  if (p_.line_drag_coefficient > 0.0 && p_.line_diameter > 0.0) {
    for (int j = n_ - 1; j < nodes_ - 1; ++j) {
      const Force2 D = line_segment_drag(ex_[j], ey_[j], 0.5 * (vx_[j] + vx_[j + 1]), 0.5 * (vy_[j] + vy_[j + 1]),
                                         len_[j], p_.air_density, p_.line_drag_coefficient, p_.line_diameter);
      fx_[j] += 0.5 * D.r, fy_[j] += 0.5 * D.y;
      fx_[j + 1] += 0.5 * D.r, fy_[j + 1] += 0.5 * D.y;
      if (power) power_.drag += 0.5 * (D.r * (vx_[j] + vx_[j + 1]) + D.y * (vy_[j] + vy_[j + 1]));
    }
  }
  // Payload drag, this radial's 1/N share.
  const double payload_drag = -0.5 * p_.air_density * (p_.payload_drag_area / p_.gores) * std::abs(vp) * vp;
  fy_[P] += payload_drag;
  if (power) power_.drag += payload_drag * vp;
}

void MsdModel::set_interface_added_mass(const std::vector<double>& mass_per_area) {
  if (static_cast<int>(mass_per_area.size()) != n_)
    throw std::invalid_argument("interface added mass: " + std::to_string(mass_per_area.size()) + " values for " +
                                std::to_string(n_) + " canopy nodes");
  for (double mu : mass_per_area)
    if (!(mu >= 0.0) || !std::isfinite(mu)) throw std::invalid_argument("interface added mass must be finite and >= 0");
  mass_per_area_ = mass_per_area;
}

void MsdModel::rhs(double t, const double* y, double* ydot, BulgeAngleWarmStart& warm) {
  if (ramp_start_.empty()) return rates(y, dp_, ydot, warm);
  for (int k = 0; k < n_; ++k) dp_at_t_[k] = ramp_start_[k] + (t - ramp_t0_) * ramp_rate_[k];
  rates(y, dp_at_t_, ydot, warm);
}

void MsdModel::rates(const double* y, const std::vector<double>& dp, double* ydot, BulgeAngleWarmStart& warm) {
  evaluate(y, dp, warm);
  for (int k = 0; k < nodes_; ++k) {
    const int o = offset_[k];
    // A held node keeps its velocity: zero for a fixed support, the tow velocity when towed.
    const bool held = (k == 0 && p_.support == Support::apex_fixed) ||
                      (k == nodes_ - 1 && (p_.support == Support::payload_fixed || p_.support == Support::towed));
    if (planar(k)) {
      ydot[o] = vx_[k], ydot[o + 1] = vy_[k];
      double fx = fx_[k], fy = fy_[k];
      if (k < n_ && added_mass_[k] > 0.0) {  // (m I + c n n^T) a = F
        const double c = added_mass_[k], fn = nx_[k] * fx + ny_[k] * fy, share = c / (mass_[k] + c);
        fx -= share * fn * nx_[k], fy -= share * fn * ny_[k];
      }
      ydot[o + 2] = fx / mass_[k], ydot[o + 3] = fy / mass_[k];
    } else if (held) {
      ydot[o] = vy_[k], ydot[o + 1] = 0.0;
    } else {
      // Axial nodes: the radial force is balanced by the other radials.
      ydot[o] = vy_[k], ydot[o + 1] = fy_[k] / mass_[k];
    }
  }
}

MsdDiagnostics MsdModel::diagnose(const double* y, BulgeAngleWarmStart& warm) {
  std::vector<double> ydot(state_size_);
  power_wanted_ = true;
  rates(y, dp_, ydot.data(), warm);
  power_wanted_ = false;
  const int P = nodes_ - 1;
  const double N = p_.gores;
  MsdDiagnostics d;
  d.x.assign(px_.begin(), px_.end() - 1);
  d.y.assign(py_.begin(), py_.end() - 1);
  d.u.assign(vx_.begin(), vx_.end() - 1);
  d.v.assign(vy_.begin(), vy_.end() - 1);
  d.segment_tension = ten_;
  d.segment_length = len_;
  d.psi.assign(n_, 0.0);
  for (int k = 1; k < n_; ++k) d.psi[k] = std::max(warm.psi[k], 0.0);
  d.hoop_tension = hoop_;
  d.payload_position = py_[P];
  d.payload_velocity = vy_[P];
  d.payload_acceleration = ydot[payload_offset_ + 1];
  d.payload_force = -N * ten_[P - 1] * ey_[P - 1];  // the lines' axial pull on the payload
  if (p_.support == Support::apex_fixed) d.support_reaction = -N * fy_[0];
  if (p_.support == Support::payload_fixed || p_.support == Support::towed) d.support_reaction = -N * fy_[P];
  d.pressure_axial_force = N * pressure_axial_;
  for (int j = 0; j < n_ - 1; ++j) {
    const double ra = px_[j], rb = px_[j + 1];
    d.canopy_volume += kPi / 3.0 * (ra * ra + ra * rb + rb * rb) * (py_[j] - py_[j + 1]);
  }
  for (int k = 0; k < nodes_; ++k) {
    d.kinetic_energy += 0.5 * mass_[k] * (vx_[k] * vx_[k] + vy_[k] * vy_[k]);
    d.gravity_energy += mass_[k] * p_.gravity * py_[k];
  }
  for (int j = 0; j < nodes_ - 1; ++j) d.elastic_energy += segment_energy(seg_[j], len_[j]);
  d.power = power_;
  // A held node's support cancels the other forces on it: its power is -F . v.
  if (p_.support == Support::apex_fixed) d.power.support = -fy_[0] * vy_[0];
  if (p_.support == Support::payload_fixed || p_.support == Support::towed) d.power.support = -fy_[P] * vy_[P];
  return d;
}

CvodeSettings cvode_settings(const MsdModel& model) {
  const auto& i = model.parameters().integrator;
  CvodeSettings s;
  s.linear_solver = i.linear_solver == IntegratorSettings::LinearSolver::dense ? CvodeSettings::LinearSolver::dense
                                                                               : CvodeSettings::LinearSolver::band;
  s.relative_tolerance = i.relative_tolerance;
  s.absolute_tolerance = model.absolute_tolerances();
  s.max_steps = i.max_steps;
  s.max_order = i.max_order;
  s.max_step = i.max_step;
  return s;
}

FixedStepSettings fixed_step_settings(const MsdModel& model) {
  const auto& i = model.parameters().integrator;
  FixedStepSettings s;
  using M = IntegratorSettings::Method;
  using T = FixedStepSettings::Table;
  s.table = i.method == M::rk2       ? T::rk2
            : i.method == M::trbdf2  ? T::trbdf2
            : i.method == M::esdirk3 ? T::esdirk3
                                     : T::rk3;
  s.substeps = std::max(1, i.substeps);
  s.max_substep = i.substeps > 0 ? 0.0 : i.max_substep;
  s.newton_iterations = i.newton_iterations;
  s.relative_tolerance = i.relative_tolerance;
  s.absolute_tolerance = model.absolute_tolerances();
  return s;
}

std::unique_ptr<OdeIntegrator> make_integrator(MsdOdeSystem& system, double t0, const std::vector<double>& y0) {
  const MsdModel& model = system.model();
  if (model.parameters().integrator.method == IntegratorSettings::Method::cvode)
    return std::make_unique<CvodeIntegrator>(system, t0, y0, cvode_settings(model));
  return std::make_unique<FixedStepIntegrator>(system, t0, y0, fixed_step_settings(model));
}

}  // namespace cosim::structure
