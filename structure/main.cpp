// structure: the mass-spring-damper parachute solver (canopy, suspension lines
// and payload on one meridian; paper eqs (3)-(6); CALA pressure loads; CVODE),
// speaking proto/ through the coupler. Model and keys: docs/structure.md.
//
//   cosim run configs/c9_free_fall.json          (with the prescribed-pressure stub)
//   structure --case CASE.json --validate        (check the "structure" section only)
#include "cosim/coupler/participant_main.hpp"
#include "cosim/structure/msd_adapter.hpp"

int main(int argc, char** argv) {
  return cosim::structure_main(argc, argv, "structure", cosim::structure::make_msd_adapter);
}
