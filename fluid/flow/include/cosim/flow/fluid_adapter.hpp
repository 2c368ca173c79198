// The `fluid` participant: the C-grid (fluid/grid) around the structure's
// canopy or body, the ALE flow on it, dp at the structure nodes, records.
//
// C-grid sides: j = 0 the body wall (no-slip, velocity mapped from the
// structure nodes), j = nj the far field (u = v = 0, the grid translating with
// the payload), i = 0 and i = ni the symmetry axis above and below the body.
#pragma once

#include "cosim/common/air_settings.hpp"
#include "cosim/common/config.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/coupler/adapters.hpp"

#include <memory>

namespace cosim::flow {

std::unique_ptr<FluidAdapter> make_fluid_adapter(const Config& fluid_section, const RunSettings& run,
                                                 ParticipantAir& air);

}  // namespace cosim::flow
