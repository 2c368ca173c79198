// Parameters of the MSD model, read from the case file's "structure" section.
// Keys, units and defaults: docs/structure.md, "Configuration". Every key is
// read through cosim::Config, so errors name the JSON path.
#pragma once

#include "cosim/common/air_settings.hpp"
#include "cosim/common/config.hpp"

#include <string>

namespace cosim::structure {

// What holds the system: nothing (released at t = 0, the paper's drop, or a
// deployment at speed with an initial velocity), the apex (the system hanging
// from the release hook), the payload held fixed (a wind-tunnel style fixed
// confluence, for the static-inflation case), or the payload towed at a
// constant axial velocity (the infinite-mass inflation of a towed or
// wind-tunnel test, from which the opening-force coefficient C_x and the fill
// constant n are measured).
enum class Support { released, apex_fixed, payload_fixed, towed };

struct InitialShapeSpec {
  enum class Kind { cone_cap, hanging } kind = Kind::cone_cap;
  double line_angle = 0.0;    // cone_cap: suspension lines from the axis [rad]
  double cone_angle = 0.0;    // cone_cap: conical base generator from the axis [rad]
  double canopy_angle = 0.0;  // hanging: straight canopy from the downward axis [rad]
};

struct IntegratorSettings {
  // CVODE (adaptive BDF, restarted at every checkpoint) or a fixed-step
  // Runge-Kutta method (fixed_step_integrator.hpp) with equal substeps per coupling step.
  enum class Method { cvode, rk2, rk3, trbdf2, esdirk3 } method = Method::cvode;
  int substeps = 0;             // fixed step: substeps per coupling step, or (0)
  double max_substep = 2.5e-5;  // fixed step: the fewest substeps no longer than this [s]
  int newton_iterations = 0;    // implicit tables: per stage; 0: until converged to the tolerances
  enum class LinearSolver { band, dense } linear_solver = LinearSolver::band;
  double relative_tolerance = 1e-6;
  double position_tolerance = 1e-7;  // absolute [m]
  double velocity_tolerance = 1e-5;  // absolute [m/s]
  long max_steps = 20000;            // CVODE: internal steps per coupling step
  int max_order = 5;                 // CVODE
  double max_step = 0.0;             // CVODE [s]; 0: no limit
};

struct MsdParameters {
  // Geometry (constructed)
  int gores = 28;                     // N, also the number of radials and lines
  double constructed_diameter = 0.0;  // D0 [m]; canopy radial length S = D0 / 2
  int canopy_nodes = 25;              // n, apex .. skirt
  int line_nodes = 15;                // nl, strictly between skirt and payload
  double line_length = 0.0;           // [m], skirt to payload (confluence)
  // Masses
  double payload_mass = 0.0;           // whole payload [kg]
  double fabric_areal_density = 0.0;   // [kg/m^2]
  double radial_linear_density = 0.0;  // radial tape/seam [kg/m]
  double line_linear_density = 0.0;    // [kg/m]
  // Stiffness and damping
  double fabric_stiffness = 0.0;         // E t of the cloth [N/m], hoop and meridional
  double radial_stiffness = 0.0;         // EA of one radial's tape/seam [N]
  double line_stiffness = 0.0;           // EA of one suspension line [N]
  double meridional_damping_time = 0.0;  // tau: Cm = tau * km on canopy segments [s]
  double line_damping_time = 0.0;        // tau on line segments [s]
  double damper_onset_strain = 1e-4;     // damper blend-in band [-]
  double normal_damping = 0.0;           // Cn per constructed canopy area [N s/m^3]
  // Aerodynamics of lines and payload, gravity
  double line_diameter = 0.0;          // [m]
  double line_drag_coefficient = 0.0;  // cross-flow Cd [-]
  double payload_drag_area = 0.0;      // Cd A of the payload [m^2]
  double air_density = 1.225;          // [kg/m^3]
  double gravity = 9.80665;            // [m/s^2]

  Support support = Support::released;
  double tow_velocity = 0.0;      // towed: axial payload velocity, up positive [m/s]
  double initial_velocity = 0.0;  // axial velocity of every node at t_start, up positive [m/s]
  InitialShapeSpec initial_shape;
  IntegratorSettings integrator;

  double canopy_radial_length() const { return 0.5 * constructed_diameter; }
};

// Reads every key of the section it knows (not "executable"); throws
// cosim::ConfigError naming the path of a bad or inconsistent value. The air
// density is the case's air; air_density_kg_per_m3 is its deprecated alias.
MsdParameters parse_msd_parameters(const Config& section, ParticipantAir& air);

}  // namespace cosim::structure
