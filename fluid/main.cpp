// fluid: the ALE incompressible Navier–Stokes participant. Solves the flow
// around the structure's canopy (or a solid body) on the elliptic C-grid that
// moves with it every step, and sends dp (lower minus upper surface pressure)
// at the structure nodes. Started by the launcher:
//   build/bin/cosim run configs/validation/sphere_re100.json --out runs/sphere100
// or checked alone:  build/bin/fluid --case CASE.json --validate
// Method, keys and records: docs/fluid.md.
#include "cosim/coupler/participant_main.hpp"
#include "cosim/flow/fluid_adapter.hpp"

int main(int argc, char** argv) { return cosim::fluid_main(argc, argv, "fluid", cosim::flow::make_fluid_adapter); }
