// The fluid participant over the coupling scheme, see fluid_adapter.hpp.
#include "cosim/flow/fluid_adapter.hpp"

#include "cosim/common/log.hpp"
#include "cosim/common/state_fields.hpp"
#include "cosim/common/threads.hpp"
#include "cosim/coupler/restart.hpp"
#include "cosim/flow/divergence_guard.hpp"
#include "cosim/flow/field_output.hpp"
#include "cosim/flow/fluid_adapter_state.hpp"
#include "cosim/flow/fluid_settings.hpp"
#include "cosim/flow/polar_grid.hpp"
#include "cosim/flow/surface_loads.hpp"
#include "cosim/grid/c_grid.hpp"
#include "cosim/grid/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace cosim::flow {
namespace {

class AleFluidAdapter : public FluidAdapter {
 public:
  AleFluidAdapter(const FluidSettings& s, const RunSettings& run)
      : s_(s),
        state_{grid::CGrid(s.grid), {}, {}, {}, {}, {}},
        threads_(set_compute_threads(resolve_threads(s.threads))) {
    state_.t = run.t_start;
    s_.snapshot_times_s = snapshot_schedule(s, run.t_start, run.t_end);
  }

  void start(Recorder& r, const InterfaceState& initial) override {
    recorder_ = &r;
    state_.interface = initial;
    Meridian body{initial.x, initial.y};
    layout_ = grid::make_layout(s_.grid);
    grid::SolveReport gr;
    gr.converged = true;
    if (s_.polar_grid) make_polar(body);
    else
      gr = state_.grid.generate(body, initial.payload_position);
    if (!gr.converged)
      log::info("fluid: initial grid generation stopped after " + std::to_string(gr.iterations) + " sweeps, residual " +
                std::to_string(gr.residual));
    check_grid(0);
    solver_ = std::make_unique<AleFlowSolver>(grid(), s_.geometry, s_.flow);
    Boundaries& bc = solver_->boundaries();
    bc[Side::West].kind = bc[Side::East].kind = BoundaryKind::Axis;
    bc[Side::South].kind = BoundaryKind::Wall;
    bc[Side::North].kind = BoundaryKind::FarField;  // u = v = 0 (lab frame)
    set_wall_velocity(initial);
    if (s_.porosity.porous())  // the fabric between the two surfaces; the skirt closure stays solid
      solver_->set_porous_baffle(PorousBaffle(s_.porosity, thin_shell_pairs(solver_->mesh(), layout().surface_cells)));
    const int nc = solver_->mesh().cells();
    solver_->initialise(std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), state_.t);
    double rmax = *std::max_element(initial.x.begin(), initial.x.end());
    area_ = s_.reference_area_m2 ? *s_.reference_area_m2 : M_PI * rmax * rmax;
    fields_ = std::make_unique<FieldWriter>(r);
    state_.next_snapshot = std::lower_bound(s_.snapshot_times_s.begin(), s_.snapshot_times_s.end(), state_.t - 1e-12) -
                           s_.snapshot_times_s.begin();

    const std::size_t n = initial.size(), m = layout().surface_cells + 1;
    ids_.dp = r.series("/surface/dp", "Pa", n, "lower minus upper surface pressure at the structure nodes");
    ids_.upper = r.series("/surface/p_upper", "Pa", n, "upper (outer) surface pressure at the structure nodes");
    ids_.lower =
        r.series("/surface/p_lower", "Pa", n, "lower (inner) surface pressure at the structure nodes (0 for a solid)");
    ids_.cfd_upper = r.series("/surface/cfd_p_upper", "Pa", m, "upper surface pressure at the CFD surface nodes");
    ids_.cfd_lower = r.series("/surface/cfd_p_lower", "Pa", m, "lower surface pressure at the CFD surface nodes");
    ids_.drag = r.series("/forces/drag", "N", 0, "axial force of the fluid on the body (pressure + viscous), +y");
    ids_.pdrag = r.series("/forces/pressure_drag", "N", 0, "pressure part of /forces/drag");
    ids_.vdrag = r.series("/forces/viscous_drag", "N", 0, "viscous part of /forces/drag");
    ids_.cd = r.series("/forces/drag_coefficient", "1", 0, "drag / (rho U_ref^2 A_ref / 2)");
    ids_.power = r.series("/forces/wall_power", "W", 2,
                          "rate of work of the air on the body's moving wall: pressure, viscous (whole body)");
    ids_.energy =
        r.series("/fluid/kinetic_energy", "J", 0, "kinetic energy of the air in the grid, sum of rho V |u|^2 / 2");
    ids_.iters = r.series("/fluid/pressure_iterations", "1", 0, "pressure solver iterations of the last step");
    ids_.resid = r.series("/fluid/pressure_residual", "1", 0, "pressure residual / flux norm after the solve");
    ids_.div = r.series("/fluid/max_divergence", "1/s", 0, "max |sum of face fluxes| / V after the projection");
    ids_.cfl_dt = r.series("/fluid/stable_dt", "s", 0, "CFL-limited step the fluid proposed");
    if (s_.flow.predictor == Predictor::Implicit)
      ids_.sweeps = r.series("/fluid/momentum_sweeps", "1", 0, "Gauss-Seidel sweeps of the implicit predictor");
    if (s_.flow.turbulence.active()) {
      ids_.turbulence_sweeps =
          r.series("/fluid/turbulence_sweeps", "1", 0, "line Gauss-Seidel sweeps of the Spalart-Allmaras step");
      ids_.eddy_ratio =
          r.series("/fluid/max_eddy_viscosity_ratio", "1", 0, "largest eddy viscosity over the molecular, nu_t / nu");
    }
    if (s_.porosity.porous()) {
      ids_.through = r.series("/surface/cfd_through_flow_velocity", "m/s", m - 1,
                              "air velocity through the fabric relative to it at the CFD surface faces (midline "
                              "segments apex -> skirt), positive from the lower (inner) to the upper surface");
      ids_.flow_rate = r.series("/porosity/flow_rate", "m^3/s", 0,
                                "total volume flow through the fabric, lower (inner) to upper surface");
      r.write_attribute("/porosity", "linear_coefficient_pa_s_per_m", s_.porosity.linear);
      r.write_attribute("/porosity", "quadratic_coefficient_pa_s2_per_m2", s_.porosity.quadratic);
    }
    r.write_attribute("/forces", "density_kg_m3", s_.flow.density);
    r.write_attribute("/forces", "reference_area_m2", area_);
    r.write_attribute("/forces", "reference_speed_m_s", s_.reference_speed_m_per_s);
    r.write_attribute("/forces", "kinematic_viscosity_m2_s", s_.flow.kinematic_viscosity);
    r.write_attribute("/fluid", "threads", threads_);
    log::info("fluid: " + std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads"));
    const StructuredGrid& g = grid();
    r.write_matrix("/grid/initial_x", "m", g.x, g.ni + 1, g.nj + 1, "initial C-grid vertices, radial");
    r.write_matrix("/grid/initial_y", "m", g.y, g.ni + 1, g.nj + 1, "initial C-grid vertices, axial");
    compute_loads();
  }

  InterfaceLoads loads() override { return {state_.loads.dp}; }

  double stable_dt() override {
    double speed = std::abs(state_.interface.payload_velocity);
    for (std::size_t k = 0; k < state_.interface.size(); ++k)
      speed = std::max(speed, std::hypot(state_.interface.u[k], state_.interface.v[k]));
    state_.last_dt = std::min(solver_->stable_dt(s_.cfl, speed), s_.dt_max_s);
    return state_.last_dt;
  }

  void advance(const InterfaceState& next, double t, double dt) override {
    write_pending_snapshot();
    try {
      if (s_.polar_grid) make_polar(Meridian{next.x, next.y});
      else
        count_grid_update(state_.grid.update(Meridian{next.x, next.y}, next.payload_position));
      check_grid(state_.step + 1);
      solver_->move_grid(grid());
      set_wall_velocity(next);
      state_.report = solver_->advance(dt);
    } catch (...) {
      recorder_->flush();
      throw;
    }
    state_.interface = next;
    state_.t = t + dt;
    ++state_.step;
    compute_loads();
    // The snapshot is written once the step stands: at the next step (or
    // checkpoint, or the end), so that a repeated step writes it once.
    while (state_.next_snapshot < s_.snapshot_times_s.size() &&
           state_.t >= s_.snapshot_times_s[state_.next_snapshot] - 1e-9 * dt) {
      snapshot_pending_ = true;
      ++state_.next_snapshot;
    }
  }

  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override {
    write_pending_snapshot();
    // Assigned into the one checkpoint, whose storage is reused from window to window.
    if (!checkpoint_) checkpoint_ = std::make_unique<Checkpoint>(Checkpoint{state_, {}});
    checkpoint_->adapter = state_;
    solver_->checkpoint_into(checkpoint_->flow);
  }
  void restore_checkpoint() override {
    state_ = checkpoint_->adapter;
    solver_->restore(checkpoint_->flow);
    snapshot_pending_ = false;
  }

  // Restart: the adapter's state and the flow's (one list each, State and
  // FlowState), the tallies and the snapshot schedule. A pending snapshot is
  // written first, so that the records at the checkpoint hold it.
  bool can_save_state() const override { return true; }
  void archive_state(StateArchive& a) override {
    if (a.saving()) write_pending_snapshot();
    auto s = a.scope("ale_fluid");
    archive_fields(a, state_);
    archive_fields(a, tallies_);
    solver_->archive_state(a);
    fields_->archive(a, grid().ni, grid().nj);
    if (!a.saving()) snapshot_pending_ = false;
  }

  void record(long, double) override {
    Recorder& r = *recorder_;
    r.append(ids_.dp, state_.loads.dp), r.append(ids_.upper, state_.loads.upper),
        r.append(ids_.lower, state_.loads.lower);
    r.append(ids_.cfd_upper, state_.surface.upper), r.append(ids_.cfd_lower, state_.surface.lower);
    r.append(ids_.drag, state_.drag), r.append(ids_.pdrag, state_.pressure_drag),
        r.append(ids_.vdrag, state_.drag - state_.pressure_drag);
    r.append(ids_.cd, drag_coefficient());
    r.append(ids_.power, {state_.wall_power[0], state_.wall_power[1]});
    // The air's kinetic energy is a record only: computed for an accepted step, not every iterate.
    r.append(ids_.energy, wedge() * solver_->kinetic_energy());
    r.append(ids_.iters, state_.report.pressure_iterations), r.append(ids_.resid, state_.report.pressure_residual);
    r.append(ids_.div, state_.report.max_divergence), r.append(ids_.cfl_dt, state_.last_dt);
    if (s_.flow.predictor == Predictor::Implicit) r.append(ids_.sweeps, state_.report.momentum_sweeps);
    if (s_.flow.turbulence.active()) {
      r.append(ids_.turbulence_sweeps, state_.report.turbulence_sweeps);
      r.append(ids_.eddy_ratio, state_.report.max_eddy_viscosity_ratio);
    }
    if (s_.porosity.porous()) {
      const PorousBaffle::State& b = solver_->porous_state();
      r.append(ids_.through, b.velocity), r.append(ids_.flow_rate, wedge() * PorousBaffle::total_flow(b));
    }
  }

  ProgressValues progress() const override {
    return {{"Cd", drag_coefficient()}, {"p_iter", double(state_.report.pressure_iterations)}};
  }

  void finish() override {
    if (solver_) write_pending_snapshot();
    if (recorder_) recorder_->flush();
    if (tallies_.unconverged_updates > 0)
      log::info("fluid: " + std::to_string(tallies_.unconverged_updates) + " of " +
                std::to_string(tallies_.grid_updates) +
                " grid updates stopped at grid.max_update_iterations before grid.tolerance (the grids were used: "
                "none folded)");
  }

 private:
  // An update that stops at its sweep limit leaves a valid, unfolded grid (checked
  // every step) that is only less smooth; counted and reported at the end.
  void count_grid_update(const grid::SolveReport& r) {
    ++tallies_.grid_updates;
    if (!r.converged) ++tallies_.unconverged_updates;
  }

  void write_pending_snapshot() {
    if (!snapshot_pending_) return;
    fields_->write(*solver_, state_.t);
    snapshot_pending_ = false;
  }

  const StructuredGrid& grid() const { return s_.polar_grid ? state_.polar : state_.grid.grid(); }
  const grid::SurfaceLayout& layout() const { return s_.polar_grid ? layout_ : state_.grid.layout(); }
  void make_polar(const Meridian& body) {
    Meridian surface = grid::resample_body(body, layout_, s_.grid.interpolation_degree);
    double centre = 0.5 * (body.y.front() + body.y.back());
    state_.polar = polar_grid(surface, centre, s_.grid.first_cell_m, s_.grid.far_field_radius_m, s_.grid.cells_out);
  }

  double drag_coefficient() const {
    return state_.drag / (0.5 * s_.flow.density * s_.reference_speed_m_per_s * s_.reference_speed_m_per_s * area_);
  }

  void check_grid(long step) {
    grid::QualityReport q = grid::find_folded_cells(grid());
    if (!q.folded()) return;
    std::ostringstream m;
    m << "fluid grid folded at step " << step << ", t = " << state_.t << " s: " << q.folded_cells
      << " cells, first at (i=" << q.first_folded_cell.i << ", j=" << q.first_folded_cell.j << ")";
    if (recorder_) recorder_->flush();
    throw std::runtime_error(m.str());
  }

  void set_wall_velocity(const InterfaceState& st) {
    BoundarySide& wall = solver_->boundaries()[Side::South];
    wall_face_velocity(Meridian{st.x, st.y}, st.u, st.v, layout(), s_.grid.interpolation_degree, wall.u, wall.v);
  }

  // Whole-body totals from the solver's per-radian (axisymmetric) or per-metre (planar) ones.
  double wedge() const { return s_.geometry == Geometry::Axisymmetric ? 2 * M_PI : 1.0; }

  void compute_loads() {
    state_.surface = surface_pressure(solver_->boundary_pressure(Side::South), layout());
    const Meridian structure{state_.interface.x, state_.interface.y};
    state_.loads = s_.conservative_pressure_mapping
                       ? conservative_node_loads(state_.surface, layout(), structure, s_.grid.interpolation_degree,
                                                 s_.geometry == Geometry::Axisymmetric)
                       : node_loads(state_.surface, layout(), structure, s_.pressure_mapping_degree);
    WallForce w = solver_->wall_force(Side::South);
    state_.pressure_drag = wedge() * w.pressure_y;
    state_.drag = wedge() * (w.pressure_y + w.viscous_y);
    state_.wall_power = {wedge() * w.pressure_power, wedge() * w.viscous_power};
  }

  struct Ids {
    Recorder::SeriesId dp, upper, lower, cfd_upper, cfd_lower, drag, pdrag, vdrag, cd, power, energy, iters, resid, div,
        cfl_dt, sweeps;
    Recorder::SeriesId through, flow_rate, turbulence_sweeps, eddy_ratio;
  };

  FluidSettings s_;
  FluidAdapterState state_;
  FluidAdapterTallies tallies_;
  grid::SurfaceLayout layout_;
  std::unique_ptr<AleFlowSolver> solver_;
  std::unique_ptr<FieldWriter> fields_;
  Recorder* recorder_ = nullptr;
  Ids ids_{};
  double area_ = 1;  // reference area of the drag coefficient [m^2]
  int threads_ = 1;  // of the kernels (fluid.threads resolved)
  bool snapshot_pending_ = false;
  struct Checkpoint {
    FluidAdapterState adapter;
    FlowState flow;
  };
  std::unique_ptr<Checkpoint> checkpoint_;
};

}  // namespace

std::unique_ptr<FluidAdapter> make_fluid_adapter(const Config& section, const RunSettings& run, ParticipantAir& air) {
  return std::make_unique<AleFluidAdapter>(parse_fluid_settings(section, air), run);
}

}  // namespace cosim::flow
