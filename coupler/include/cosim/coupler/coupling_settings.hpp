// The case file's "coupling" section.
#pragma once

#include "cosim/common/air_settings.hpp"
#include "cosim/common/config.hpp"
#include "cosim/coupler/acceleration.hpp"

#include <optional>
#include <string>

namespace cosim {

// coupling.scheme: "explicit" (serial staggered) or "implicit" (sub-iterated).
enum class SchemeKind { Explicit, Implicit };
// coupling.transport: "ipc" or "tcp".
enum class Transport { Ipc, Tcp };

// The case-file (and, for the scheme, the HELLO/ACCEPT) spelling.
const char* to_string(SchemeKind scheme);
const char* to_string(Transport transport);
// The scheme a HELLO names; nullopt for a name no scheme has.
std::optional<SchemeKind> scheme_kind_of(const std::string& name);

// coupling.implicit: sub-iterations within each time step.
struct ImplicitSettings {
  int max_iterations = 50;            // coupling.implicit.max_iterations
  int min_iterations = 1;             // coupling.implicit.min_iterations
  double relative_tolerance = 1e-6;   // coupling.implicit.relative_tolerance [-]: |r| <= tol |x~|
  double absolute_tolerance = 1e-8;   // coupling.implicit.absolute_tolerance_pa [Pa]: RMS of r
  bool stop_at_max = true;            // coupling.implicit.on_max_iterations: "stop" | "warn"
  int extrapolation_order = 0;        // coupling.implicit.extrapolation_order: first iterate of a step,
                                      // 0 = the last step's loads, 1 = linear from the last two,
                                      // 2 = quadratic from the last three
  bool extrapolate_from_accepted = false;  // coupling.implicit.extrapolation_base: "fluid_loads" (false) |
                                           // "accepted_loads" (true): the line through the fluid's loads,
                                           // or the same slope from the last window's accepted iterate
  AccelerationSettings acceleration;  // coupling.implicit.acceleration.{type, relaxation, reuse_steps, filter_epsilon}
  // coupling.implicit.load_interpolation: the loads the structure sees within
  // a window, "constant" (the iterate's loads at t_n+1 over the whole window),
  // "linear" (from the last window's converged loads at t_n to the iterate's
  // at t_n+1: trapezoidal in time) or "blend" (held over the window at
  // w dp_n+1 + (1 - w) dp_n, w = end_load_weight; docs/coupling.md).
  bool linear_loads = false;
  double end_load_weight = 1.0;  // coupling.implicit.load_blend_weight [-], in [0.5, 1]; 1 unless "blend"
};

// coupling.added_mass: added-mass stabilisation of the explicit scheme.
struct AddedMassSettings {
  bool enabled = false;
  double mass_per_area = 0.0;  // [kg/m^2], given or from a disk: 8 rho a / (3 pi), rho the case's air
};

struct CouplingSettings {
  SchemeKind scheme = SchemeKind::Explicit;  // coupling.scheme
  Transport transport = Transport::Ipc;      // coupling.transport
  // coupling.endpoint: a ZeroMQ endpoint, or "auto" (none here: the launcher chooses one)
  std::optional<std::string> endpoint;
  std::string host = "127.0.0.1";   // coupling.host: address the fluid binds for tcp "auto"
  double timeout = 60.0;            // coupling.timeout_s [s]: longest wait for one message
  double handshake_timeout = 30.0;  // coupling.handshake_timeout_s [s]
  // coupling.spin_wait_s [s]: poll before blocking on a receive; one number for
  // both sides, or {"fluid": s, "structure": s} (a side left out: 0).
  double spin_wait_fluid = 0.0, spin_wait_structure = 0.0;
  bool curve = true;                // coupling.curve: over tcp, authenticate and encrypt with CURVE
  ImplicitSettings implicit;
  AddedMassSettings added_mass;

  // Range of timeout_s and handshake_timeout_s [s].
  static constexpr double kMinTimeout = 1e-3, kMaxTimeout = 86400.0;

  // `air` gives the added-mass disk its density (coupling.added_mass.density_kg_per_m3
  // is that density's deprecated alias).
  static CouplingSettings parse(const Config& coupling, ParticipantAir& air);
};

}  // namespace cosim
