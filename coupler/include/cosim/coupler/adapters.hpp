// What a solver (or a stub) provides to the coupling scheme. The scheme owns
// the time loop, the messages and the records of the interface; an adapter only
// advances its own physics.
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/interface_state.hpp"

#include <map>
#include <string>

namespace cosim {

// Values shown on the launcher's progress line, e.g. {"payload_v", -3.2}.
using ProgressValues = std::map<std::string, double>;

// Implicit coupling: a solver keeps its state at the start of a step and
// returns to it (bit for bit) to repeat the step with new loads.
class Checkpointable {
 public:
  virtual ~Checkpointable() = default;
  virtual bool can_checkpoint() const { return false; }
  virtual void save_checkpoint() {}
  virtual void restore_checkpoint() {}

  // Restart (docs/restart.md): the whole state between two windows, to a
  // checkpoint file and back; archive_state lists each member once and the
  // archive saves or loads it (a.saving()). On a restart it is called (to
  // load) after start(), which has run as for a new run: it must set
  // everything that evolved since, and whatever a later step reads, so that the
  // continued run is bit-identical to the uninterrupted one. A solver that
  // cannot leaves can_save_state() false: run.checkpoint_every_s is refused.
  virtual bool can_save_state() const { return false; }
  virtual void archive_state(StateArchive& /*a*/) {}
};

class StructureAdapter : public Checkpointable {
 public:
  // Opens outputs, builds the initial shape; `recorder` is this participant's
  // HDF5 file (structure.h5), valid until finish().
  virtual void start(Recorder& recorder) = 0;
  virtual InterfaceState initial_state() = 0;
  // Advances t -> t + dt with the loads held constant over the step, or, when
  // loads.dp_start is given, linear in time from dp_start at t to dp at t + dt
  // (interface_state.hpp); only an adapter that says can_interpolate_loads()
  // is given dp_start.
  virtual InterfaceState advance(const InterfaceLoads& loads, double t, double dt) = 0;
  virtual bool can_interpolate_loads() const { return false; }
  // Appends this adapter's own series for the step just taken.
  virtual void record(long step, double t) = 0;
  virtual ProgressValues progress() const { return {}; }
  // Numbers that sum up a finished run (e.g. the peak load), for the final
  // status the launcher prints (run_status.hpp); names carry their unit.
  virtual ProgressValues final_values() const { return {}; }
  virtual void finish() {}

  // Added-mass stabilisation of explicit coupling: treat `mass_per_area`
  // [kg/m^2] of fluid at each canopy node as moving with the node along its
  // normal, implicitly; the coupler adds the matching correction to the loads.
  virtual bool can_add_interface_mass() const { return false; }
  virtual void set_interface_added_mass(const std::vector<double>& /*mass_per_area*/) {}
};

// For implicit coupling, loads() after advance() gives the loads at the end
// of the step.
class FluidAdapter : public Checkpointable {
 public:
  // Builds the grid and flow around the initial shape; `recorder` is fluid.h5.
  virtual void start(Recorder& recorder, const InterfaceState& initial) = 0;
  // Loads at the structure nodes for the current state.
  virtual InterfaceLoads loads() = 0;
  // The largest step the fluid accepts now (e.g. from its CFL limit) [s];
  // the scheme caps it by run.dt_max_s and the end time.
  virtual double stable_dt() = 0;
  // Moves the surface and grid to `next` (the structure at t + dt) and
  // advances the flow from t to t + dt.
  virtual void advance(const InterfaceState& next, double t, double dt) = 0;
  virtual void record(long step, double t) = 0;
  virtual ProgressValues progress() const { return {}; }
  virtual ProgressValues final_values() const { return {}; }  // as StructureAdapter's
  virtual void finish() {}
};

}  // namespace cosim
