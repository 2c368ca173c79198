// Settings of the `fluid` executable, read from the case file's "fluid"
// section (SI units, the unit in each key's name). docs/fluid.md lists them.
#pragma once

#include "cosim/common/air_settings.hpp"
#include "cosim/common/config.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/grid/grid_settings.hpp"

#include <optional>
#include <vector>

namespace cosim::flow {

struct FluidSettings {
  Geometry geometry = Geometry::Axisymmetric;  // "geometry": "axisymmetric" | "planar"
  FlowProperties flow;                         // the air's density and viscosity, max_speed_m_per_s, pressure.*
  double cfl = 0.5;                            // target CFL number (convection + diffusion)
  double dt_max_s = 1e300;                     // the fluid's own cap on its step [s]
  std::optional<double> reference_area_m2;     // default: pi r_max^2 of the initial shape
  double reference_speed_m_per_s = 1.0;        // for the drag coefficient
  std::vector<double> snapshot_times_s;        // full-field output times [s]
  std::optional<double> snapshot_every_s;      // and a snapshot every this much simulated time [s]
  int pressure_mapping_degree = 3;             // Lagrange degree, CFD surface -> structure nodes
  bool conservative_pressure_mapping = true;   // "pressure_mapping": "conservative" | "interpolation"
  grid::GridSettings grid;                     // "grid" section (docs/grid.md)
  bool polar_grid = false;                     // "grid_generator": "elliptic" | "polar" (solid bodies)
  PorousLaw porosity;                          // "porosity" section (thin shell); absent or rated flow 0: solid
  int threads = 1;  // "threads": kernel threads, 0 = all available (cosim/common/threads.hpp)
};

// Reads and validates the "fluid" section (every error names its JSON path).
// The density and viscosity are the case's air; density_kg_per_m3 and
// kinematic_viscosity_m2_per_s in the section are their deprecated aliases.
FluidSettings parse_fluid_settings(const Config& fluid_section, ParticipantAir& air);

// The snapshot times of a run from t_start to t_end: snapshot_times_s and, with
// snapshot_every_s = e, k e for every integer k with t_start <= k e <= t_end,
// sorted, a time within 1e-9 e of another counted once.
std::vector<double> snapshot_schedule(const FluidSettings& s, double t_start, double t_end);

}  // namespace cosim::flow
