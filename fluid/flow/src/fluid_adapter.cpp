// The fluid participant over the coupling scheme, see fluid_adapter.hpp.
#include "cosim/flow/fluid_adapter.hpp"

#include "cosim/common/log.hpp"
#include "cosim/common/threads.hpp"
#include "cosim/coupler/restart.hpp"
#include "cosim/flow/divergence_guard.hpp"
#include "cosim/flow/field_output.hpp"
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
      : s_(s), grid_(s.grid), t_(run.t_start), threads_(set_compute_threads(resolve_threads(s.threads))) {
    s_.snapshot_times_s = snapshot_schedule(s, run.t_start, run.t_end);
  }

  void start(Recorder& r, const InterfaceState& initial) override {
    recorder_ = &r;
    state_ = initial;
    Meridian body{initial.x, initial.y};
    layout_ = grid::make_layout(s_.grid);
    grid::SolveReport gr;
    gr.converged = true;
    if (s_.polar_grid) make_polar(body);
    else
      gr = grid_.generate(body, initial.payload_position);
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
    solver_->initialise(std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), t_);
    double rmax = *std::max_element(initial.x.begin(), initial.x.end());
    area_ = s_.reference_area_m2 ? *s_.reference_area_m2 : M_PI * rmax * rmax;
    fields_ = std::make_unique<FieldWriter>(r);
    next_snapshot_ = std::lower_bound(s_.snapshot_times_s.begin(), s_.snapshot_times_s.end(), t_ - 1e-12) -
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

  InterfaceLoads loads() override { return {loads_.dp}; }

  double stable_dt() override {
    double speed = std::abs(state_.payload_velocity);
    for (std::size_t k = 0; k < state_.size(); ++k) speed = std::max(speed, std::hypot(state_.u[k], state_.v[k]));
    last_dt_ = std::min(solver_->stable_dt(s_.cfl, speed), s_.dt_max_s);
    return last_dt_;
  }

  void advance(const InterfaceState& next, double t, double dt) override {
    write_pending_snapshot();
    try {
      if (s_.polar_grid) make_polar(Meridian{next.x, next.y});
      else
        count_grid_update(grid_.update(Meridian{next.x, next.y}, next.payload_position));
      check_grid(step_ + 1);
      solver_->move_grid(grid());
      set_wall_velocity(next);
      report_ = solver_->advance(dt);
    } catch (...) {
      recorder_->flush();
      throw;
    }
    state_ = next;
    t_ = t + dt;
    ++step_;
    compute_loads();
    // The snapshot is written once the step stands: at the next step (or
    // checkpoint, or the end), so that a repeated step writes it once.
    while (next_snapshot_ < s_.snapshot_times_s.size() && t_ >= s_.snapshot_times_s[next_snapshot_] - 1e-9 * dt) {
      snapshot_pending_ = true;
      ++next_snapshot_;
    }
  }

  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override {
    write_pending_snapshot();
    // Assigned member by member into the one checkpoint, whose storage is reused from window to window.
    if (!checkpoint_) checkpoint_ = std::make_unique<Checkpoint>(Checkpoint{grid_, polar_, {}, {}, {}, {}, {}});
    Checkpoint& c = *checkpoint_;
    c.grid = grid_, c.polar = polar_;
    solver_->checkpoint_into(c.solver);
    c.state = state_, c.surface = surface_, c.loads = loads_, c.report = report_;
    c.t = t_, c.drag = drag_, c.pdrag = pdrag_, c.last_dt = last_dt_, c.step = step_;
    c.next_snapshot = next_snapshot_;
  }
  void restore_checkpoint() override {
    const Checkpoint& c = *checkpoint_;
    grid_ = c.grid, polar_ = c.polar;
    solver_->restore(c.solver);
    state_ = c.state, surface_ = c.surface, loads_ = c.loads, report_ = c.report;
    t_ = c.t, drag_ = c.drag, pdrag_ = c.pdrag, last_dt_ = c.last_dt, step_ = c.step;
    next_snapshot_ = c.next_snapshot;
    snapshot_pending_ = false;
  }

  // Restart: the grid (its update history), the flow, the interface and load
  // state between windows, the snapshot schedule and the counters. A pending
  // snapshot is written first, so that the records at the checkpoint hold it.
  bool can_save_state() const override { return true; }
  void archive_state(StateArchive& a) override {
    if (a.saving()) write_pending_snapshot();
    auto s = a.scope("ale_fluid");
    if (s_.polar_grid) grid::archive_grid(a, "polar", polar_);
    else
      grid_.archive(a);
    solver_->archive_state(a);
    archive_interface_state(a, "state", state_);
    a.field("surface_upper_pa", surface_.upper), a.field("surface_lower_pa", surface_.lower);
    a.field("loads_dp_pa", loads_.dp), a.field("loads_upper_pa", loads_.upper), a.field("loads_lower_pa", loads_.lower);
    a.field("pressure_iterations", report_.pressure_iterations),
        a.field("pressure_residual", report_.pressure_residual);
    a.field("max_divergence", report_.max_divergence), a.field("momentum_sweeps", report_.momentum_sweeps);
    a.field("t_s", t_), a.field("drag_n", drag_), a.field("pressure_drag_n", pdrag_), a.field("last_dt_s", last_dt_);
    a.field("pressure_power_w", wall_power_[0]), a.field("viscous_power_w", wall_power_[1]);
    a.field("step", step_), a.field("next_snapshot", next_snapshot_);
    a.field("grid_updates", grid_updates_), a.field("unconverged_updates", unconverged_updates_);
    fields_->archive(a, grid().ni, grid().nj);
    if (!a.saving()) snapshot_pending_ = false;
  }

  void record(long, double) override {
    Recorder& r = *recorder_;
    r.append(ids_.dp, loads_.dp), r.append(ids_.upper, loads_.upper), r.append(ids_.lower, loads_.lower);
    r.append(ids_.cfd_upper, surface_.upper), r.append(ids_.cfd_lower, surface_.lower);
    r.append(ids_.drag, drag_), r.append(ids_.pdrag, pdrag_), r.append(ids_.vdrag, drag_ - pdrag_);
    r.append(ids_.cd, drag_coefficient());
    r.append(ids_.power, {wall_power_[0], wall_power_[1]});
    // The air's kinetic energy is a record only: computed for an accepted step, not every iterate.
    r.append(ids_.energy, wedge() * solver_->kinetic_energy());
    r.append(ids_.iters, report_.pressure_iterations), r.append(ids_.resid, report_.pressure_residual);
    r.append(ids_.div, report_.max_divergence), r.append(ids_.cfl_dt, last_dt_);
    if (s_.flow.predictor == Predictor::Implicit) r.append(ids_.sweeps, report_.momentum_sweeps);
    if (s_.porosity.porous()) {
      const PorousBaffle& b = solver_->porous_baffle();
      r.append(ids_.through, b.state().velocity), r.append(ids_.flow_rate, wedge() * b.total_flow());
    }
  }

  ProgressValues progress() const override {
    return {{"Cd", drag_coefficient()}, {"p_iter", double(report_.pressure_iterations)}};
  }

  void finish() override {
    if (solver_) write_pending_snapshot();
    if (recorder_) recorder_->flush();
    if (unconverged_updates_ > 0)
      log::info("fluid: " + std::to_string(unconverged_updates_) + " of " + std::to_string(grid_updates_) +
                " grid updates stopped at grid.max_update_iterations before grid.tolerance (the grids were used: "
                "none folded)");
  }

 private:
  // An update that stops at its sweep limit leaves a valid, unfolded grid (checked
  // every step) that is only less smooth; counted and reported at the end.
  void count_grid_update(const grid::SolveReport& r) {
    ++grid_updates_;
    if (!r.converged) ++unconverged_updates_;
  }

  struct Checkpoint {
    grid::CGrid grid;
    StructuredGrid polar;
    AleFlowSolver::Checkpoint solver;
    InterfaceState state;
    SurfacePressure surface;
    NodeLoads loads;
    StepReport report;
    double t = 0.0, drag = 0.0, pdrag = 0.0, last_dt = 0.0;
    long step = 0;
    std::size_t next_snapshot = 0;
  };

  void write_pending_snapshot() {
    if (!snapshot_pending_) return;
    fields_->write(*solver_, t_);
    snapshot_pending_ = false;
  }

  const StructuredGrid& grid() const { return s_.polar_grid ? polar_ : grid_.grid(); }
  const grid::SurfaceLayout& layout() const { return s_.polar_grid ? layout_ : grid_.layout(); }
  void make_polar(const Meridian& body) {
    Meridian surface = grid::resample_body(body, layout_, s_.grid.interpolation_degree);
    double centre = 0.5 * (body.y.front() + body.y.back());
    polar_ = polar_grid(surface, centre, s_.grid.first_cell_m, s_.grid.far_field_radius_m, s_.grid.cells_out);
  }

  double drag_coefficient() const {
    return drag_ / (0.5 * s_.flow.density * s_.reference_speed_m_per_s * s_.reference_speed_m_per_s * area_);
  }

  void check_grid(long step) {
    grid::QualityReport q = grid::find_folded_cells(grid());
    if (!q.folded()) return;
    std::ostringstream m;
    m << "fluid grid folded at step " << step << ", t = " << t_ << " s: " << q.folded_cells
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
    surface_ = surface_pressure(solver_->boundary_pressure(Side::South), layout());
    const Meridian structure{state_.x, state_.y};
    loads_ = s_.conservative_pressure_mapping
                 ? conservative_node_loads(surface_, layout(), structure, s_.grid.interpolation_degree,
                                           s_.geometry == Geometry::Axisymmetric)
                 : node_loads(surface_, layout(), structure, s_.pressure_mapping_degree);
    WallForce w = solver_->wall_force(Side::South);
    pdrag_ = wedge() * w.pressure_y;
    drag_ = wedge() * (w.pressure_y + w.viscous_y);
    wall_power_ = {wedge() * w.pressure_power, wedge() * w.viscous_power};
  }

  struct Ids {
    Recorder::SeriesId dp, upper, lower, cfd_upper, cfd_lower, drag, pdrag, vdrag, cd, power, energy, iters, resid, div,
        cfl_dt, sweeps;
    Recorder::SeriesId through, flow_rate;
  };

  FluidSettings s_;
  grid::CGrid grid_;
  grid::SurfaceLayout layout_;
  StructuredGrid polar_;
  std::unique_ptr<AleFlowSolver> solver_;
  std::unique_ptr<FieldWriter> fields_;
  Recorder* recorder_ = nullptr;
  InterfaceState state_;
  SurfacePressure surface_;
  NodeLoads loads_;
  StepReport report_;
  Ids ids_{};
  double t_ = 0, area_ = 1, drag_ = 0, pdrag_ = 0, last_dt_ = 0;
  int threads_ = 1;  // of the kernels (fluid.threads resolved)
  std::array<double, 2> wall_power_{};
  long step_ = 0;
  std::size_t next_snapshot_ = 0;
  long grid_updates_ = 0, unconverged_updates_ = 0;  // every attempt, repeated steps included
  bool snapshot_pending_ = false;
  std::unique_ptr<Checkpoint> checkpoint_;
};

}  // namespace

std::unique_ptr<FluidAdapter> make_fluid_adapter(const Config& section, const RunSettings& run, ParticipantAir& air) {
  return std::make_unique<AleFluidAdapter>(parse_fluid_settings(section, air), run);
}

}  // namespace cosim::flow
