// The coupling scheme: what a scheme adds to the time-window engine's loop
// (coupling_engine.hpp; fluid_side.cpp, structure_side.cpp; docs/coupling.md,
// "The engine").
//
// The engine owns the window loop of its side: open a window (t, dt), iterate
// (send, receive, solve), close the window (records, BYE after the last).
// Every hook's default is the explicit scheme's, which has none of the parts:
// one iteration a window, no checkpoint, no convergence measure, no
// acceleration, no extrapolation, no fields beyond protocol version 1, no
// records or progress values of its own. A scheme overrides the hooks of the
// parts it has:
//
//   explicit (explicit_scheme.cpp): its name, the refusal of a repeated
//     window, and (coupling.added_mass) the load correction as its load part.
//   implicit (implicit_scheme.cpp): checkpoints at the window's start,
//     the extrapolation, convergence measure and acceleration (fluid), the
//     iteration and decision on each message (PROTOCOL.md §13), the iteration
//     record, and (coupling.implicit.load_interpolation) the loads within a
//     window as its load part.
//
// A parallel-implicit scheme (both sides send at once, the convergence
// measure over loads and state) is a third pair; a restart checkpoint saves
// the engine's TimeWindow with each scheme's archive().
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/coupler/load_part.hpp"
#include "cosim/coupler/participant.hpp"
#include "cosim/coupler/time_window.hpp"
#include "cosim/proto/messages.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cosim {

// The fluid side decides: it chooses dt, and (implicit) judges convergence.
class FluidScheme {
 public:
  virtual ~FluidScheme() = default;
  virtual const char* name() const = 0;  // coupling.scheme, offered at the handshake
  // What the scheme needs of the solver (implicit: checkpoints); throws if missing.
  virtual void require(const FluidAdapter& /*solver*/) const {}
  // The scheme's own series, created after the interface record, and their
  // row at each recorded window start.
  virtual void create_records(Recorder& /*recorder*/) {}
  virtual void record() {}
  // Opens window w, which starts with the converged loads dp; returns the
  // loads of its first iteration.
  virtual std::vector<double> open(const TimeWindow& /*w*/, const std::vector<double>& dp) { return dp; }
  // The first LOADS of the window is sent and the solver is still at the
  // window's start (implicit: its checkpoint, saved while the structure solves).
  virtual void opened(FluidAdapter& /*solver*/) {}
  // Adds the scheme's fields to the LOADS of iteration w.iteration and to the BYE.
  virtual void stamp_loads(proto::Message& /*loads*/, const TimeWindow& /*w*/) const {}
  virtual void stamp_bye(proto::Message& /*bye*/) const {}
  // Checks that a STATE answers this iteration.
  virtual void check_reply(Participant& /*link*/, const proto::Message& /*state*/, const TimeWindow& /*w*/) const {}
  // Before the solver repeats the window (iterations after the first).
  virtual void before_repeat(FluidAdapter& /*solver*/) {}
  // The solver answered the loads x of iteration w.iteration with x_tilde:
  // true and the next loads in x, or false: the window is done.
  virtual bool iterate_again(std::vector<double>& /*x*/, const std::vector<double>& /*x_tilde*/,
                             const TimeWindow& /*w*/) {
    return false;
  }
  // The window w (w.iteration its last) that started with the loads dp is closed.
  virtual void close(const TimeWindow& /*w*/, const std::vector<double>& /*dp*/) {}
  virtual void add_progress(ProgressValues& /*values*/, const TimeWindow& /*w*/) const {}
  // The run is over (log what the user should know).
  virtual void finish() const {}
  // Restart: the scheme's state between windows (saved or loaded).
  virtual void archive(StateArchive& /*a*/) {}
};

// The structure side follows the fluid's messages; its load part, if the
// scheme has one, shapes the loads it advances with.
class StructureScheme {
 public:
  explicit StructureScheme(std::unique_ptr<LoadPart> load_part) : load_part_(std::move(load_part)) {}
  virtual ~StructureScheme() = default;
  virtual const char* name() const = 0;

  // Checks what the scheme needs of the solver (implicit: checkpoints) and
  // installs its load part; throws if the solver cannot follow.
  void install(StructureAdapter& solver) const {
    require(solver);
    if (load_part_) load_part_->install(solver);
  }
  // The loads the structure advances with: the iterate's, through the load part.
  InterfaceLoads window_loads(InterfaceLoads iterate) {
    return load_part_ ? load_part_->window_loads(std::move(iterate)) : iterate;
  }
  // The open window, from `start` to `end` (dt long), is closed.
  void window_closed(const InterfaceState& start, const InterfaceState& end, double dt) {
    if (load_part_) load_part_->window_closed(start, end, dt);
  }
  // Restart: the scheme's state between windows (saved or loaded).
  void archive(StateArchive& a) {
    if (load_part_) load_part_->archive(a);
  }

  virtual void create_records(Recorder& /*recorder*/) {}
  // Does `next` (LOADS or BYE) close the open window, its last STATE standing?
  // Without repeats, every message that follows does.
  virtual bool closes_window(const proto::Message& /*next*/) const { return true; }
  // The iteration a LOADS belongs to.
  virtual long iteration_of(const proto::Message& /*loads*/) const { return 0; }
  // Checks the LOADS that opens a window.
  virtual void check_open(Participant& /*link*/, const proto::Message& /*loads*/) const {}
  // The scheme's rows at a recorded window start (after the interface row).
  virtual void record_open(const TimeWindow& /*w*/) {}
  // Window w is open; the solver is at its start.
  virtual void opened(StructureAdapter& /*solver*/) {}
  // Checks a LOADS that repeats the open window and returns the solver to its
  // start; without repeats, a protocol error.
  virtual void repeat(Participant& link, StructureAdapter& solver, const proto::Message& loads, const TimeWindow& w);
  virtual void stamp_state(proto::Message& /*state*/, const TimeWindow& /*w*/) const {}
  // Window w (now closed: w.step is the next) ended with iteration `iterations - 1`;
  // `next` is the message that closed it.
  virtual void closed(const TimeWindow& /*w*/, long /*iterations*/, const proto::Message& /*next*/,
                      const RunSettings& /*run*/) {}
  virtual void add_progress(ProgressValues& /*values*/, const TimeWindow& /*w*/) const {}

 protected:
  // What the scheme needs of the solver beyond its load part.
  virtual void require(const StructureAdapter& /*solver*/) const {}

 private:
  std::unique_ptr<LoadPart> load_part_;  // none: the iterate's loads as they are
};

// "LOADS of step 4": how errors name a received message.
inline std::string describe(const proto::Message& m) {
  return std::string(proto::to_string(m.type)) + " of step " + std::to_string(m.step);
}

// The scheme coupling.scheme names; n is the number of interface nodes.
std::unique_ptr<FluidScheme> make_fluid_scheme(const CouplingSettings& coupling);
std::unique_ptr<StructureScheme> make_structure_scheme(const CouplingSettings& coupling, std::size_t n);

// Each scheme's pair (explicit_scheme.cpp, implicit_scheme.cpp).
std::unique_ptr<FluidScheme> make_explicit_fluid_scheme();
std::unique_ptr<StructureScheme> make_explicit_structure_scheme(const AddedMassSettings& added_mass, std::size_t n);
std::unique_ptr<FluidScheme> make_implicit_fluid_scheme(const ImplicitSettings& settings);
std::unique_ptr<StructureScheme> make_implicit_structure_scheme(const ImplicitSettings& settings);

}  // namespace cosim
