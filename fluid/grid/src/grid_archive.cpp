// The grid's restart state (docs/restart.md): what one update of the C-grid
// leaves to the next, member by member, saved or loaded by one StateArchive
// pass. A restarted fluid runs generate() as the new run did, then loads this.
#include "cosim/grid/c_grid.hpp"
#include "cosim/grid/coarse_correction.hpp"
#include "cosim/grid/elliptic_solver.hpp"

namespace cosim::grid {

void BandLU::archive(StateArchive& a) {
  auto s = a.scope("band_lu");
  a.field("n", n_), a.field("kl", kl_), a.field("ku", ku_), a.field("ld", ld_);
  a.field("ab", ab_), a.field("pivot", pivot_);
}

void CoarseLines::archive(StateArchive& a) { a.field("fine", fine), a.field("left", left), a.field("weight", weight); }

void CoarseCorrection::archive(StateArchive& a) {
  auto s = a.scope("coarse");
  a.field("ni", ni_), a.field("nj", nj_);
  {
    auto c = a.scope("columns");
    ci_.archive(a);
  }
  {
    auto r = a.scope("rows");
    cj_.archive(a);
  }
  lu_.archive(a);
  a.field("rhs", rhs_), a.field("half_x", half_x_), a.field("half_y", half_y_), a.field("size", size_);
  a.field("semi", semi_), a.field("ready", ready_);
}

void EllipticSolver::archive(StateArchive& a) {
  auto s = a.scope("elliptic");
  a.field("psi_line", bg_.psi_line), a.field("tx", bg_.tx), a.field("ty", bg_.ty), a.field("aspect", bg_.aspect);
  a.field("decay", bg_.decay), a.field("decay_p", bg_.decay_p);
  a.field("log_ratio", log_ratio_), a.field("rx", rx_), a.field("ry", ry_);
  coarse_.archive(a);
  a.field("coarse_wall_x", coarse_wall_x_), a.field("coarse_wall_y", coarse_wall_y_);
  a.field("sweeps_since_build", sweeps_since_build_), a.field("coarse_builds", coarse_builds_);
}

namespace {

void archive_control(StateArchive& a, const std::string& name, WallControl& c) {
  auto s = a.scope(name);
  a.field("p", c.p), a.field("q", c.q);
}

}  // namespace

void CGrid::archive(StateArchive& a) {
  auto s = a.scope("c_grid");
  solver_.archive(a);
  archive_grid(a, "grid", grid_), archive_grid(a, "previous", previous_);
  archive_control(a, "control", control_);
  a.field("far_centre_y_m", far_.centre_y), a.field("far_radius_m", far_.radius), a.field("far_anchor_m", far_anchor_);
  a.field("resampled_r", resampled_.r), a.field("resampled_y", resampled_.y);
  archive_grid(a, "step", step_), archive_grid(a, "prior_step", prior_step_);
  archive_grid(a, "motion", motion_), archive_grid(a, "predicted", predicted_);
  archive_control(a, "control_step", control_step_), archive_control(a, "prior_control_step", prior_control_step_);
  archive_control(a, "control_motion", control_motion_), archive_control(a, "previous_control", previous_control_);
  a.field("far_step_m", far_step_), a.field("prior_far_step_m", prior_far_step_), a.field("far_motion_m", far_motion_);
  a.field("has_step", has_step_), a.field("has_prior_step", has_prior_step_), a.field("generated", generated_);
}

}  // namespace cosim::grid
