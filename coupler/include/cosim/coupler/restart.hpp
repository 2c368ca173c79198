// Restart checkpoints of a run (docs/restart.md): where they are, which one
// is complete, and whether one may continue this run.
//
//   RUN_DIR/checkpoints/step-NNNNNNNN/fluid.state       the fluid's part (StateArchive)
//                                     structure.state   the structure's part
//                                     manifest.json     written last: the checkpoint is complete
//
// Both sides write their part at the same window start (the first at or after
// each multiple of run.checkpoint_every_s from run.t_start_s, and the last
// window), the fluid first: it writes before it sends the LOADS (or BYE) of
// that window, and the structure, which writes when that message has come,
// then finds the fluid's part there and writes the manifest. A directory
// without its manifest is torn (a crash during the writes) and is ignored.
//
// A part's header names what it belongs to: role, program, build (a hash of
// the executable and the source's git description), case (a hash of the case
// as run without run.t_end_s), protocol version, step and t. A checkpoint of
// another build, case or protocol version cannot continue a run: the
// arithmetic after it would not be the one it interrupted.
#pragma once

#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/interface_state.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace cosim {

// What a checkpoint part must match to continue this run.
struct RestartIdentity {
  std::string role, program;
  std::string build;   // "fnv64:<hex>" of the executable
  std::string source;  // git description of the source at configure time (informative)
  std::string case_hash;
  int protocol_version = 0;

  // This process, running `program` as `role` on the case `case_document`.
  static RestartIdentity of_this_process(const std::string& role, const std::string& program,
                                         const nlohmann::json& case_document);
  nlohmann::json to_json() const;
};

// "fnv64:<hex>" of a file's bytes (an executable: its build).
std::string build_id_of(const std::string& executable);
// The source's git description baked in at configure time.
const char* source_description();
// FNV-1a 64 of the canonical case (keys sorted) without run.t_end_s, "fnv64:<hex>".
std::string case_hash(const nlohmann::json& case_document);

std::string checkpoints_dir(const std::string& run_dir);
std::string checkpoint_dir(const std::string& run_dir, long step);
std::string checkpoint_part(const std::string& dir, const std::string& role);  // DIR/ROLE.state
std::string checkpoint_manifest(const std::string& dir);                       // DIR/manifest.json

struct CheckpointInfo {
  std::string dir;
  long step = 0;
  double t = 0.0;
  bool final = false;  // written at the run's last window (t_end)
  nlohmann::json manifest;
};
// The complete checkpoint of the highest step in RUN_DIR/checkpoints (torn
// ones, without a manifest or with a part missing, are skipped), if any.
std::optional<CheckpointInfo> latest_complete_checkpoint(const std::string& run_dir);

// An interface state as archive entries NAME/x, NAME/y, ... (saved or loaded).
void archive_interface_state(StateArchive& a, const std::string& name, InterfaceState& s);

// Empty when the part header `part` may continue a run of `here`, else what
// differs ("case: ... (checkpoint) vs ... (this run)").
std::string restart_mismatch(const nlohmann::json& part, const RestartIdentity& here);

}  // namespace cosim
