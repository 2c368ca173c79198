// How a participant ended, told to the launcher as structured data: the last
// message on the progress channel (PROTOCOL.md §9),
//   {"role": "fluid", "status": {"outcome": "done", "exit_status": 0, "steps": ..., ...}},
// and, for a clean end, the wall times as attributes of its HDF5 file
// (docs/OUTPUT.md). The launcher reads the outcome to tell the cause of a
// failure from its consequence and prints the summary; nothing parses logs.
#pragma once

#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/coupling_engine.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/proto/messages.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace cosim {

// How a participant's run ended; in the status message "done", "failed" or
// "interrupted".
enum class Outcome { Done, Failed, Interrupted };
const char* to_string(Outcome outcome);
Outcome outcome_of(const std::string& spelling);  // "failed" for any but the three

struct RunStatus {
  std::string role;              // "fluid" or "structure"
  std::string program;           // the participant's program name
  Outcome outcome = Outcome::Done;
  int exit_status = 0;           // PROTOCOL.md §10
  // outcome not Done: the error code (PROTOCOL.md §8), its text, and whether
  // it is the consequence of the peer's failure (its ERROR, or its loss).
  // The code travels as its PROTOCOL.md spelling; none: "" (a code this
  // build does not know reads as none).
  std::optional<proto::ErrorCode> error_code;
  std::string error_text;
  bool caused_by_peer = false;
  // outcome Done: the run.
  SchemeKind scheme = SchemeKind::Explicit;  // coupling.scheme
  EngineSummary summary;
  double wall_total = 0.0;  // [s] from the handshake to the end of the engine
  ProgressValues values;    // the adapter's final_values()

  double wall_other() const;  // [s] outside the solver and the coupling: checkpoints, records, acceleration
  // "75 steps to t = 0.15 s; wall time in solver 1.7 s, in coupling 3.5 s; ..."
  std::string summary_line() const;

  nlohmann::json to_json() const;
  // From a progress-channel message; nothing when it is not a status message.
  static std::optional<RunStatus> from_json(const nlohmann::json& message);
};

// The wall times of a clean end as root attributes of the side's HDF5 file:
// wall_solver_s, wall_coupling_s, wall_other_s, wall_total_s [s], coupling_steps,
// coupling_iterations.
void write_timing_attributes(Recorder& recorder, const RunStatus& status);

}  // namespace cosim
