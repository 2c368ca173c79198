// The fluid's state lists (state_fields.hpp): every member of each state
// struct is named by its visit, so checkpoints (copies of the structs) and
// restart archives (their visits) hold the same state. A member added to a
// struct and not to its visit fails here.
#include "cosim/common/state_fields.hpp"
#include "cosim/coupler/interface_state.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/fluid_adapter_state.hpp"

#include <gtest/gtest.h>

namespace cosim::flow {
namespace {

template <class S>
void expect_complete(S& s, const char* name) {
  EXPECT_EQ(visited_field_count(s), aggregate_field_count<S>()) << name << ": a member is missing from its visit_state";
}

TEST(FluidStateLists, EveryMemberIsVisited) {
  FlowState flow;
  expect_complete(flow, "FlowState");
  FvMesh mesh;
  expect_complete(mesh, "FvMesh");
  BoundarySide side;
  expect_complete(side, "BoundarySide");
  Boundaries bc;
  expect_complete(bc, "Boundaries");
  PreviousTimeLevel previous;
  expect_complete(previous, "PreviousTimeLevel");
  PorousBaffle::State porous;
  expect_complete(porous, "PorousBaffle::State");
  StepReport report;
  expect_complete(report, "StepReport");
  SurfacePressure surface;
  expect_complete(surface, "SurfacePressure");
  NodeLoads loads;
  expect_complete(loads, "NodeLoads");
  InterfaceState interface;
  expect_complete(interface, "InterfaceState");
  FluidAdapterState adapter{grid::CGrid(grid::GridSettings{}), {}, {}, {}, {}, {}};
  expect_complete(adapter, "FluidAdapterState");
  FluidAdapterTallies tallies;
  expect_complete(tallies, "FluidAdapterTallies");
}

}  // namespace
}  // namespace cosim::flow
