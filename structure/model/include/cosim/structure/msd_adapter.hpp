// The MSD model as the coupling scheme's StructureAdapter: holds the model and
// its CVODE integrator, advances one coupling step with dp held constant, and
// records the structure's series in structure.h5 (names: docs/structure.md).
#pragma once

#include "cosim/common/air_settings.hpp"
#include "cosim/common/config.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/coupler/adapters.hpp"

#include <memory>

namespace cosim::structure {

// Reads the "structure" section (all keys but "executable") and builds the adapter.
std::unique_ptr<StructureAdapter> make_msd_adapter(const Config& section, const RunSettings& run, ParticipantAir& air);

}  // namespace cosim::structure
