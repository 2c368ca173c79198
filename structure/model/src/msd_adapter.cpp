// MsdAdapter: see msd_adapter.hpp.
#include "cosim/structure/msd_adapter.hpp"

#include "cosim/common/log.hpp"
#include "cosim/common/state_fields.hpp"
#include "cosim/structure/msd_adapter_state.hpp"
#include "cosim/structure/msd_model.hpp"
#include "cosim/structure/parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cosim::structure {

namespace {

class MsdAdapter : public StructureAdapter {
 public:
  MsdAdapter(const MsdParameters& p, const RunSettings& run) : model_(p), system_(model_), t_(run.t_start) {
    integrator_ = make_integrator(system_, t_, model_.initial_state());
    diagnose();
  }

  void start(Recorder& r) override {
    recorder_ = &r;
    const std::size_t n = model_.canopy_nodes(), nl = model_.line_nodes();
    const std::size_t segments = model_.segments().size();
    id_.cx = r.series("/structure/canopy/x", "m", n, "canopy node radial position, apex to skirt");
    id_.cy = r.series("/structure/canopy/y", "m", n, "canopy node axial position (up), apex to skirt");
    id_.cu = r.series("/structure/canopy/u", "m/s", n, "canopy node radial velocity");
    id_.cv = r.series("/structure/canopy/v", "m/s", n, "canopy node axial velocity");
    if (nl > 0) {
      id_.lx = r.series("/structure/lines/x", "m", nl, "line node radial position, skirt side first");
      id_.ly = r.series("/structure/lines/y", "m", nl, "line node axial position");
      id_.lu = r.series("/structure/lines/u", "m/s", nl, "line node radial velocity");
      id_.lv = r.series("/structure/lines/v", "m/s", nl, "line node axial velocity");
    }
    id_.tension = r.series("/structure/segment_tension", "N", segments,
                           "tension of one radial's segments (per radial), apex to payload: canopy, then line");
    id_.psi = r.series("/structure/canopy/psi", "rad", n, "CALA gore bulge half-angle per canopy node (apex 0)");
    id_.hoop = r.series("/structure/canopy/hoop_tension", "N/m", n,
                        "CALA horizontal-member tension per unit radial length per canopy node");
    id_.volume = r.series("/structure/canopy/volume", "m^3", 0,
                          "volume of revolution of the canopy meridian, closed by the skirt plane");
    id_.pressure_force =
        r.series("/structure/pressure_axial_force", "N", 0, "axial resultant of the CALA pressure loads, whole canopy");
    id_.reaction = r.series("/structure/support_reaction", "N", 0,
                            "axial force of the fixed support (apex or payload), whole system; 0 when released");
    id_.py = r.series("/payload/position", "m", 0, "payload axial position");
    id_.pv = r.series("/payload/velocity", "m/s", 0, "payload axial velocity");
    id_.pa = r.series("/payload/acceleration", "m/s^2", 0, "payload axial acceleration");
    id_.pf = r.series("/payload/force", "N", 0, "lines' axial pull on the payload, all lines: the load-cell reading");
    id_.energy = r.series("/structure/energy", "J", 3, "whole system: kinetic, elastic (springs), gravity");
    id_.power = r.series("/structure/power", "W", 5,
                         "whole system: rate of work of the pressure loads, normal dampers, meridional and line "
                         "dampers, line and payload drag, and the support; their sum is d/dt of /structure/energy");
    id_.steps =
        r.series("/structure/integrator_steps", "1", 0,
                 "internal steps of the structure's integrator since the start (CVODE's, or the DIRK's substeps)");

    // Fixed data: the model as built.
    const auto& m = model_.node_mass();
    r.write_matrix("/structure/model/node_mass", "kg", m, m.size(), 0, "lumped mass per radial, apex to payload");
    std::vector<double> l0, k, c;
    for (const auto& s : model_.segments())
      l0.push_back(s.rest_length), k.push_back(s.stiffness), c.push_back(s.damping);
    r.write_matrix("/structure/model/rest_length", "m", l0, l0.size(), 0, "constructed segment lengths");
    r.write_matrix("/structure/model/stiffness", "N/m", k, k.size(), 0, "meridional spring constants km, per radial");
    r.write_matrix("/structure/model/damping", "N s/m", c, c.size(), 0, "meridional damping constants Cm, per radial");
    const auto& cn = model_.normal_damping_constant();
    r.write_matrix("/structure/model/normal_damping", "N s/m", cn, cn.size(), 0, "normal damping Cn per canopy node");
    const auto& s0 = model_.constructed_arc_length();
    r.write_matrix("/structure/model/constructed_arc_length", "m", s0, s0.size(), 0,
                   "constructed arc length from the apex of each canopy node");
    r.write_attribute("/structure/model/node_mass", "convention",
                      "per radial: one gore of cloth, one radial, one line, payload/N");
    r.write_attribute("/structure/model/node_mass", "gores", static_cast<double>(model_.parameters().gores));
  }

  InterfaceState initial_state() override { return state(); }

  // The model's right-hand side takes the pressure at its time t: a ramp over
  // the window is integrated as any other time-dependent force.
  bool can_interpolate_loads() const override { return true; }

  InterfaceState advance(const InterfaceLoads& loads, double t, double dt) override {
    if (std::abs(t - t_) > 1e-9 * std::max(1.0, std::abs(t))) {
      std::ostringstream o;
      o.precision(12);
      o << "structure: asked to advance from t = " << t << " s, but the structure is at t = " << t_ << " s";
      throw std::runtime_error(o.str());
    }
    try {
      if (loads.dp_start.empty()) model_.set_pressure(loads.dp);
      else
        model_.set_pressure_ramp(t, dt, loads.dp_start, loads.dp);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("structure: bad loads at step ") + std::to_string(step_) + ": " + e.what());
    }
    integrator_->advance_to(t + dt, step_);  // throws IntegratorError with flag name, step and time
    t_ = t + dt;
    ++step_;
    diagnose();
    if (d_.payload_force > peak_force_) peak_force_ = d_.payload_force, peak_time_ = t_;
    return state();
  }

  void record(long, double) override {
    Recorder& r = *recorder_;
    const std::size_t n = model_.canopy_nodes();
    auto head = [&](const std::vector<double>& v) { return std::vector<double>(v.begin(), v.begin() + n); };
    auto tail = [&](const std::vector<double>& v) { return std::vector<double>(v.begin() + n, v.end()); };
    r.append(id_.cx, head(d_.x));
    r.append(id_.cy, head(d_.y));
    r.append(id_.cu, head(d_.u));
    r.append(id_.cv, head(d_.v));
    if (model_.line_nodes() > 0) {
      r.append(id_.lx, tail(d_.x));
      r.append(id_.ly, tail(d_.y));
      r.append(id_.lu, tail(d_.u));
      r.append(id_.lv, tail(d_.v));
    }
    r.append(id_.tension, d_.segment_tension);
    r.append(id_.psi, d_.psi);
    r.append(id_.hoop, d_.hoop_tension);
    r.append(id_.volume, d_.canopy_volume);
    r.append(id_.pressure_force, d_.pressure_axial_force);
    r.append(id_.reaction, d_.support_reaction);
    r.append(id_.py, d_.payload_position);
    r.append(id_.pv, d_.payload_velocity);
    r.append(id_.pa, d_.payload_acceleration);
    r.append(id_.pf, d_.payload_force);
    const double N = model_.parameters().gores;
    r.append(id_.energy, {N * d_.kinetic_energy, N * d_.elastic_energy, N * d_.gravity_energy});
    const MsdPower& w = d_.power;
    r.append(id_.power, {N * w.pressure, N * w.normal_damping, N * w.meridional_damping, N * w.drag, N * w.support});
    r.append(id_.steps, static_cast<double>(integrator_->stats().steps));
  }

  ProgressValues progress() const override {
    return {{"payload_v", d_.payload_velocity}, {"payload_F", d_.payload_force}, {"volume", d_.canopy_volume}};
  }
  ProgressValues final_values() const override {
    return {{"peak_payload_force_n", peak_force_},
            {"peak_payload_force_time_s", peak_time_},
            {"payload_velocity_m_s", d_.payload_velocity}};
  }

  // Implicit coupling. CVODE keeps a history (order, step size, Nordsieck
  // array) that cannot be saved, so a checkpoint restarts the integrator at the
  // saved state: the first attempt of a step and every repetition then start
  // alike, and a repeated step is bit-identical to the first. The DIRK is a
  // one-step method: its whole state is y (and the bulge angles' warm start,
  // which the checkpoint keeps with it), and it starts every window afresh anyway.
  bool can_add_interface_mass() const override { return true; }
  void set_interface_added_mass(const std::vector<double>& mass_per_area) override {
    model_.set_interface_added_mass(mass_per_area);
  }

  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override {
    checkpoint_ = resume_point();
    integrator_->reinit(t_, checkpoint_.y);
    windows_restart_cvode_ = true;
  }
  void restore_checkpoint() override { resume(checkpoint_); }

  // Restart. The state between windows is the resume point
  // (msd_adapter_state.hpp), the same the checkpoint copies, and the
  // integrator's tallies. CVODE's history (order, step, Nordsieck array) cannot be saved: it must start
  // afresh from y at the checkpoint's window in the uninterrupted run as in
  // the restarted one. With implicit coupling every window does
  // (save_checkpoint()); with explicit coupling the checkpoint itself
  // restarts CVODE, so a run with checkpoints differs from one without
  // within CVODE's tolerances, and a restarted run is still bit for bit the
  // uninterrupted one.
  bool can_save_state() const override { return true; }
  void archive_state(StateArchive& a) override {
    if (a.saving() && !windows_restart_cvode_) integrator_->reinit(t_, integrator_->state_vector());
    auto s = a.scope("msd");
    MsdResumePoint r = a.saving() ? resume_point() : MsdResumePoint();
    IntegratorStats counts = a.saving() ? integrator_->stats() : IntegratorStats();
    archive_fields(a, r);
    archive_member(a, "integrator", counts);
    if (a.saving()) return;
    resume(r);  // d_ as the uninterrupted run had it
    integrator_->continue_counts(counts);
  }

  void finish() override {
    const IntegratorStats s = integrator_->stats();
    std::ostringstream o;
    o << integrator_->name() << ": " << s.steps << " steps, " << s.rhs_evals << " RHS evaluations (+" << s.jac_rhs_evals
      << " for Jacobians), " << s.jac_evals << " Jacobians, " << s.error_test_fails << " error-test failures, "
      << s.newton_fails << " Newton failures over " << step_ << " coupling steps";
    log::info(o.str());
    std::ostringstream summary;
    summary << "peak payload force " << peak_force_ << " N at t = " << peak_time_ << " s; payload velocity "
            << d_.payload_velocity << " m/s at t = " << t_ << " s";
    log::info(summary.str());
  }

 private:
  // d_ at the integrator's state. Its evaluation starts from the integrator's
  // warm start and leaves its roots there: the next step's first evaluation
  // begins from them.
  void diagnose() {
    const auto y = integrator_->state_vector();
    diagnosed_from_ = system_.warm;
    d_ = model_.diagnose(y.data(), system_.warm);
    for (double v : d_.psi)
      if (!std::isfinite(v))
        throw std::runtime_error("structure: non-finite bulge angle at step " + std::to_string(step_));
  }

  InterfaceState state() const {
    InterfaceState s;
    const std::size_t n = model_.canopy_nodes();
    s.x.assign(d_.x.begin(), d_.x.begin() + n);
    s.y.assign(d_.y.begin(), d_.y.begin() + n);
    s.u.assign(d_.u.begin(), d_.u.begin() + n);
    s.v.assign(d_.v.begin(), d_.v.begin() + n);
    s.payload_position = d_.payload_position;
    s.payload_velocity = d_.payload_velocity;
    s.payload_force = d_.payload_force;
    return s;
  }

  struct Ids {
    Recorder::SeriesId cx, cy, cu, cv, lx, ly, lu, lv, tension, psi, hoop, volume, pressure_force, reaction, py, pv, pa,
        pf, energy, power, steps;
  };

  MsdResumePoint resume_point() const {
    return {t_,          step_,     integrator_->state_vector(), system_.warm, diagnosed_from_, model_.pressure(),
            peak_force_, peak_time_};
  }
  void resume(const MsdResumePoint& r) {
    t_ = r.t;
    step_ = r.step;
    if (!r.pressure.empty()) model_.set_pressure(r.pressure);
    peak_force_ = r.peak_force, peak_time_ = r.peak_time;
    integrator_->reinit(t_, r.y);
    system_.warm = r.diagnosed_from;
    diagnose();
    system_.warm = r.warm;
  }

  MsdModel model_;
  MsdOdeSystem system_;  // the integrator's f(t, y): the model with the bulge angles' warm start
  std::unique_ptr<OdeIntegrator> integrator_;
  MsdResumePoint checkpoint_;
  MsdDiagnostics d_;
  double t_;
  long step_ = 0;
  double peak_force_ = 0.0, peak_time_ = 0.0;  // of the load cell, over the run so far
  BulgeAngleWarmStart diagnosed_from_;         // the warm start the last diagnose() began from
  // Each window starts CVODE afresh (implicit coupling's save_checkpoint()):
  // y at a window start is the whole integrator state, and a checkpoint exact.
  bool windows_restart_cvode_ = false;
  Recorder* recorder_ = nullptr;
  Ids id_{};
};

}  // namespace

std::unique_ptr<StructureAdapter> make_msd_adapter(const Config& section, const RunSettings& run, ParticipantAir& air) {
  return std::make_unique<MsdAdapter>(parse_msd_parameters(section, air), run);
}

}  // namespace cosim::structure
