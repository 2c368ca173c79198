// The main() of every participant executable, solver or stub.
//
//   EXE --case CASE.json --endpoint ENDPOINT --out RUN_DIR   (run, as cosim starts it)
//       [--restart CHECKPOINT_DIR]                           (continue from a checkpoint, docs/restart.md)
//   EXE --case CASE.json --validate                          (check the case file only)
//
// It reads the case file, validates the "run", "coupling" and "air" sections and
// hands the participant's own section ("fluid" or "structure") to the factory,
// which must read every key it uses from it (unknown keys are errors), and the
// case's air, which the factory asks for the density and viscosity it uses
// (cosim/common/air_settings.hpp). Under --validate it prints the air it read on
// stdout (one line, ParticipantAir::report_prefix then JSON) for the
// launcher's check that both sides see the same air. Then it opens
// RUN_DIR/<role>.h5, records the air under /air, connects, and runs the
// coupling scheme. The run token
// comes from the environment variable COSIM_RUN_TOKEN. Exit status: 0 on a
// clean end, 1 on a coupling or solver failure, 2 on a usage or case-file
// error, 130 when interrupted (SIGINT/SIGTERM).
#pragma once

#include "cosim/common/air_settings.hpp"
#include "cosim/common/config.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/coupler/adapters.hpp"

#include <functional>
#include <memory>
#include <string>

namespace cosim {

using StructureFactory = std::function<std::unique_ptr<StructureAdapter>(const Config& section, const RunSettings& run,
                                                                         ParticipantAir& air)>;
using FluidFactory =
    std::function<std::unique_ptr<FluidAdapter>(const Config& section, const RunSettings& run, ParticipantAir& air)>;

int structure_main(int argc, char** argv, const std::string& program, const StructureFactory& make);
int fluid_main(int argc, char** argv, const std::string& program, const FluidFactory& make);

}  // namespace cosim
