// The `fluid` participant's own state list (state_fields.hpp): what its
// adapter keeps between coupling steps besides the flow's FlowState
// (ale_solver.hpp). Its checkpoints copy both; its restart archive visits both.
#pragma once

#include "cosim/coupler/interface_state.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/surface_loads.hpp"
#include "cosim/grid/c_grid.hpp"

#include <array>
#include <cstddef>

namespace cosim::flow {

// The adapter's state between steps (state_fields.hpp); the flow's own is
// the solver's FlowState. Checkpoints copy it, the restart archive visits it.
struct FluidAdapterState {
  grid::CGrid grid;                        // the C-grid generator and its update history
  StructuredGrid polar;                    // fluid.polar_grid: the grid in its place
  InterfaceState interface;                // the structure at t
  SurfacePressure surface;                 // at the CFD surface nodes
  NodeLoads loads;                         // at the structure nodes: what loads() sends
  StepReport report;                       // of the last step
  double t = 0.0;                          // [s]
  double drag = 0.0, pressure_drag = 0.0;  // axial force of the air on the body, and its pressure part [N]
  double last_dt = 0.0;                    // the step the fluid proposed last [s]
  std::array<double, 2> wall_power{};      // pressure, viscous rate of work on the wall [W]
  long step = 0;
  std::size_t next_snapshot = 0;  // index of the next field snapshot time
};

template <class Field>
void visit_state(FluidAdapterState& s, Field&& field) {
  field("grid", s.grid), field("polar", s.polar), field("state", s.interface), field("surface", s.surface);
  field("loads", s.loads), field("report", s.report), field("t_s", s.t), field("drag_n", s.drag);
  field("pressure_drag_n", s.pressure_drag), field("last_dt_s", s.last_dt), field("wall_power_w", s.wall_power);
  field("step", s.step), field("next_snapshot", s.next_snapshot);
}

// Counts over every attempt, repeated steps included: archived, never restored by a repeat.
struct FluidAdapterTallies {
  long grid_updates = 0, unconverged_updates = 0;
};

template <class Field>
void visit_state(FluidAdapterTallies& s, Field&& field) {
  field("grid_updates", s.grid_updates), field("unconverged_updates", s.unconverged_updates);
}

}  // namespace cosim::flow
