// The coupling scheme as a strategy of the time-window engine
// (fluid_side.cpp, structure_side.cpp; docs/coupling.md, "The engine").
//
// The engine owns the window loop of its side: open a window (t, dt), iterate
// (send, receive, solve), close the window (records, BYE after the last). A
// strategy says what differs between schemes: whether a window is repeated,
// what a repeat needs (checkpoints), how the next iterate is found
// (convergence measure, acceleration, extrapolation), what the messages carry
// beyond the interface data (version 2: iteration and decision), and the
// scheme's own records and progress values.
//
//   explicit (explicit_scheme.cpp): one iteration a window, no checkpoint.
//   implicit (implicit_scheme.cpp): serial iterations to convergence.
//
// A parallel-implicit scheme (both sides send at once, the convergence
// measure over loads and state) is a third pair of strategies; a restart
// checkpoint saves the engine's TimeWindow with each strategy's archive().
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/coupler/participant.hpp"
#include "cosim/proto/messages.hpp"
#include "time_window.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cosim {

// The fluid side decides: it chooses dt, and (implicit) judges convergence.
class FluidStrategy {
 public:
  virtual ~FluidStrategy() = default;
  virtual const char* scheme() const = 0;  // coupling.scheme, offered at the handshake
  // What the scheme needs of the solver (implicit: checkpoints); throws if missing.
  virtual void require(const FluidAdapter& solver) const = 0;
  // The scheme's own series, created after the interface record, and their
  // row at each recorded window start.
  virtual void create_records(Recorder& recorder) = 0;
  virtual void record() = 0;
  // Opens window w, which starts with the converged loads dp; returns the
  // loads of its first iteration.
  virtual std::vector<double> open(const TimeWindow& w, const std::vector<double>& dp) = 0;
  // The first LOADS of the window is sent and the solver is still at the
  // window's start (implicit: its checkpoint, saved while the structure solves).
  virtual void opened(FluidAdapter& solver) = 0;
  // Adds the scheme's fields to the LOADS of iteration w.iteration and to the BYE.
  virtual void stamp_loads(proto::Message& loads, const TimeWindow& w) const = 0;
  virtual void stamp_bye(proto::Message& bye) const = 0;
  // Checks that a STATE answers this iteration.
  virtual void check_reply(Participant& link, const proto::Message& state, const TimeWindow& w) const = 0;
  // Before the solver repeats the window (iterations after the first).
  virtual void before_repeat(FluidAdapter& solver) = 0;
  // The solver answered the loads x of iteration w.iteration with x_tilde:
  // true and the next loads in x, or false: the window is done.
  virtual bool iterate_again(std::vector<double>& x, const std::vector<double>& x_tilde, const TimeWindow& w) = 0;
  // The window w (w.iteration its last) that started with the loads dp is closed.
  virtual void close(const TimeWindow& w, const std::vector<double>& dp) = 0;
  virtual void add_progress(ProgressValues& values, const TimeWindow& w) const = 0;
  // The run is over (log what the user should know).
  virtual void finish() const = 0;
  // Restart: the scheme's state between windows (saved or loaded).
  virtual void archive(StateArchive& /*a*/) {}
};

// The structure side follows the fluid's messages.
class StructureStrategy {
 public:
  virtual ~StructureStrategy() = default;
  virtual const char* scheme() const = 0;
  virtual void require(const StructureAdapter& solver) const = 0;
  virtual void create_records(Recorder& recorder) = 0;
  // Does `next` (LOADS or BYE) close the open window, its last STATE standing?
  virtual bool closes_window(const proto::Message& next) const = 0;
  // The iteration a LOADS belongs to.
  virtual long iteration_of(const proto::Message& loads) const = 0;
  // Checks the LOADS that opens a window.
  virtual void check_open(Participant& link, const proto::Message& loads) const = 0;
  // The scheme's rows at a recorded window start (after the interface row).
  virtual void record_open(const TimeWindow& w) = 0;
  // Window w is open; the solver is at its start.
  virtual void opened(StructureAdapter& solver) = 0;
  // Checks a LOADS that repeats the open window and returns the solver to its start.
  virtual void repeat(Participant& link, StructureAdapter& solver, const proto::Message& loads,
                      const TimeWindow& w) = 0;
  virtual void stamp_state(proto::Message& state, const TimeWindow& w) const = 0;
  // Window w (now closed: w.step is the next) ended with iteration `iterations - 1`;
  // `next` is the message that closed it.
  virtual void closed(const TimeWindow& w, long iterations, const proto::Message& next, const RunSettings& run) = 0;
  virtual void add_progress(ProgressValues& values, const TimeWindow& w) const = 0;
  virtual void archive(StateArchive& /*a*/) {}
};

// "LOADS of step 4": how errors name a received message.
inline std::string describe(const proto::Message& m) {
  return std::string(proto::to_string(m.type)) + " of step " + std::to_string(m.step);
}

std::unique_ptr<FluidStrategy> make_fluid_strategy(const CouplingSettings& coupling);
std::unique_ptr<StructureStrategy> make_structure_strategy(const CouplingSettings& coupling);

// Each scheme's pair (explicit_scheme.cpp, implicit_scheme.cpp).
std::unique_ptr<FluidStrategy> make_explicit_fluid_strategy();
std::unique_ptr<StructureStrategy> make_explicit_structure_strategy();
std::unique_ptr<FluidStrategy> make_implicit_fluid_strategy(const ImplicitSettings& settings);
std::unique_ptr<StructureStrategy> make_implicit_structure_strategy();

}  // namespace cosim
