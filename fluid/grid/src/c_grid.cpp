// CGrid construction and generation from scratch (the per-step update is in
// grid_update.cpp).
#include "cosim/grid/c_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cosim::grid {

CGrid::CGrid(const GridSettings& s) : settings_(s), options_(SolverOptions::from(s)), layout_(make_layout(s)) {}

void CGrid::set_wall(const Meridian& resampled) {
  std::vector<double> r, y;
  wall_points(resampled, layout_, settings_.thickness_m, r, y);
  for (int i = 0; i <= grid_.ni; ++i) {
    grid_.X(i, 0) = r[i];
    grid_.Y(i, 0) = y[i];
  }
  resampled_ = resampled;
}

namespace {

// The midline with every segment's direction angle scaled by lambda: a flat
// disk at lambda = 0, the given midline at lambda = 1, same segment lengths.
Meridian unbent_midline(const Meridian& mid, double lambda) {
  Meridian out;
  out.r.assign(mid.size(), 0.0);
  out.y.assign(mid.size(), mid.y.front());
  double previous = 0.0;
  for (std::size_t k = 0; k + 1 < mid.size(); ++k) {
    const double dr = mid.r[k + 1] - mid.r[k], dy = mid.y[k + 1] - mid.y[k];
    double theta = std::atan2(dy, dr);
    while (theta - previous > M_PI) theta -= 2 * M_PI;  // unwrap along the midline
    while (theta - previous < -M_PI) theta += 2 * M_PI;
    previous = theta;
    const double len = std::hypot(dr, dy);
    out.r[k + 1] = out.r[k] + len * std::cos(lambda * theta);
    out.y[k + 1] = out.y[k] + len * std::sin(lambda * theta);
  }
  return out;
}

double max_turning(const Meridian& mid) {
  double worst = 0.0, previous = 0.0;
  for (std::size_t k = 0; k + 1 < mid.size(); ++k) {
    double theta = std::atan2(mid.y[k + 1] - mid.y[k], mid.r[k + 1] - mid.r[k]);
    while (theta - previous > M_PI) theta -= 2 * M_PI;
    while (theta - previous < -M_PI) theta += 2 * M_PI;
    previous = theta;
    worst = std::max(worst, std::abs(theta));
  }
  return worst;
}

// A shape the grid can be built around, checked before any sweep: an absurd
// one (not finite, collapsed, its apex off the axis, larger than the far
// field) would otherwise be swept on NaN to the iteration limit.
void check_body(const Meridian& body, const GridSettings& s) {
  const std::size_t n = body.size();
  if (n < 2 || body.y.size() != n) throw std::invalid_argument("grid: the body needs at least 2 nodes");
  double arc = 0.0, extent = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(body.r[k]) || !std::isfinite(body.y[k]))
      throw std::invalid_argument("grid: body node " + std::to_string(k) + " is not finite");
    extent = std::max({extent, std::abs(body.r[k]), std::abs(body.y[k] - body.y.front())});
    if (k > 0) arc += std::hypot(body.r[k] - body.r[k - 1], body.y[k] - body.y[k - 1]);
  }
  if (!(extent < s.far_field_radius_m))
    throw std::invalid_argument("grid: the body reaches " + std::to_string(extent) +
                                " m from its apex, beyond the far field (fluid.grid.far_field_radius_m = " +
                                std::to_string(s.far_field_radius_m) + " m)");
  if (!(arc > s.first_cell_m))
    throw std::invalid_argument(
        "grid: the body is collapsed: its arc length " + std::to_string(arc) +
        " m is not longer than the first cell (fluid.grid.first_cell_m = " + std::to_string(s.first_cell_m) + " m)");
  if (std::abs(body.r.front()) > 1e-6 * arc)
    throw std::invalid_argument("grid: the body's first node (the apex) is at r = " + std::to_string(body.r.front()) +
                                " m, off the symmetry axis");
}

}  // namespace

SolveReport CGrid::generate(const Meridian& body, double payload_y, std::optional<double> centre_y) {
  check_body(body, settings_);
  const Meridian target = resample_body(body, layout_, settings_.interpolation_degree);
  grid_ = StructuredGrid(settings_.cells_around, settings_.cells_out);
  control_.reset(grid_.ni);
  set_wall(target);
  if (centre_y) {
    far_.centre_y = *centre_y;
  } else {
    double ymin = grid_.Y(0, 0), ymax = ymin;
    for (int i = 0; i <= grid_.ni; ++i) ymin = std::min(ymin, grid_.Y(i, 0)), ymax = std::max(ymax, grid_.Y(i, 0));
    far_.centre_y = 0.5 * (ymin + ymax) + settings_.far_field_offset_m;
  }
  far_.radius = settings_.far_field_radius_m;
  far_anchor_ = far_.centre_y - payload_y;
  set_far_field(grid_, far_);

  SolveReport total;
  if (layout_.body == BodyKind::Solid) {
    straight_line_grid(grid_, settings_.first_cell_m);
    total = solver_.solve(grid_, control_, options_, settings_.max_generate_iterations);
  } else {
    // Continuation from a flat disk (whose straight-line grid is valid) through
    // shapes bent by lambda = n / K, each step an update as in the run.
    int steps = settings_.continuation_steps;
    if (steps <= 0) steps = std::max(1, static_cast<int>(std::ceil(max_turning(target) / (M_PI / 12.0))));
    SolverOptions loose = options_;
    loose.tolerance = std::max(options_.tolerance, 1e-3);
    set_wall(unbent_midline(target, 0.0));
    straight_line_grid(grid_, settings_.first_cell_m);
    SolveReport r = solver_.solve(grid_, control_, loose, settings_.max_generate_iterations);
    total.iterations += r.iterations;
    // A diverged step (non-finite residual) ends it: the shapes after it would sweep on NaN.
    for (int n = 1; n <= steps && std::isfinite(r.residual); ++n) {
      previous_ = grid_;
      set_wall(n == steps ? target : unbent_midline(target, static_cast<double>(n) / steps));
      blend_boundary_motion(previous_, grid_);
      r = solver_.solve(grid_, control_, n == steps ? options_ : loose, settings_.max_generate_iterations);
      total.iterations += r.iterations;
    }
    total.converged = r.converged;
    total.residual = r.residual;
    total.wall_mismatch = r.wall_mismatch;
  }
  previous_ = grid_;
  has_step_ = has_prior_step_ = false;
  generated_ = true;
  return total;
}

}  // namespace cosim::grid
