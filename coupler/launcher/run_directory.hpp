// Run directories and scratch space for the launcher.
#pragma once

#include <string>

namespace cosim::launcher {

// The default run directory: runs/<case stem>-<YYYYmmdd-HHMMSS>.
std::string default_run_dir(const std::string& case_file);
// Creates `dir` (and parents). Refuses an existing directory that is not empty
// and holds no run (no case.json), and one that holds a run unless
// `overwrite`; then removes the files of a run it holds, its restart
// checkpoints included (symbolic links among them are removed, not followed).
void create_run_dir(const std::string& dir, bool overwrite);
// A private temporary directory for the run's ipc sockets.
std::string make_scratch_dir();
void remove_scratch_dir(const std::string& dir);
// 32 hex characters from /dev/urandom.
std::string make_run_token();
// A free TCP port on `host`, found by binding port 0.
int free_tcp_port(const std::string& host);
// Writes a new file at `path` (replacing a file or symbolic link there, never
// writing through a link).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace cosim::launcher
