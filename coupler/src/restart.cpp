#include "cosim/coupler/restart.hpp"

#include "cosim/common/state_archive.hpp"
#include "cosim/common/state_fields.hpp"
#include "cosim/proto/messages.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#ifndef COSIM_SOURCE_DESCRIPTION
#define COSIM_SOURCE_DESCRIPTION "unknown"
#endif

namespace fs = std::filesystem;

namespace cosim {
namespace {

std::string hex_hash(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string build_id_of(const std::string& executable) {
  std::ifstream in(executable, std::ios::binary);
  if (!in) return "unreadable:" + executable;
  std::uint64_t h = fnv1a64(nullptr, 0);
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) h = fnv1a64(buf, static_cast<std::size_t>(in.gcount()), h);
  return hex_hash(h);
}

const char* source_description() { return COSIM_SOURCE_DESCRIPTION; }

std::string case_hash(const nlohmann::json& case_document) {
  nlohmann::json c = case_document;
  if (c.contains("run") && c["run"].is_object()) c["run"].erase("t_end_s");
  const std::string text = c.dump();  // objects keep their keys sorted: one text per case
  return hex_hash(fnv1a64(text.data(), text.size()));
}

RestartIdentity RestartIdentity::of_this_process(const std::string& role, const std::string& program,
                                                 const nlohmann::json& case_document) {
  RestartIdentity id;
  id.role = role;
  id.program = program;
  id.build = build_id_of("/proc/self/exe");
  id.source = source_description();
  id.case_hash = cosim::case_hash(case_document);
  id.protocol_version = proto::kVersion;
  return id;
}

nlohmann::json RestartIdentity::to_json() const {
  return {{"role", role},     {"program", program}, {"build", build},
          {"source", source}, {"case", case_hash},  {"protocol_version", protocol_version}};
}

std::string checkpoints_dir(const std::string& run_dir) { return run_dir + "/checkpoints"; }

std::string checkpoint_dir(const std::string& run_dir, long step) {
  char name[32];
  std::snprintf(name, sizeof name, "step-%08ld", step);
  return checkpoints_dir(run_dir) + "/" + name;
}

std::string checkpoint_part(const std::string& dir, const std::string& role) { return dir + "/" + role + ".state"; }
std::string checkpoint_manifest(const std::string& dir) { return dir + "/manifest.json"; }

std::optional<CheckpointInfo> latest_complete_checkpoint(const std::string& run_dir) {
  std::optional<CheckpointInfo> best;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(checkpoints_dir(run_dir), ec)) {
    const std::string dir = entry.path().string();
    std::ifstream in(checkpoint_manifest(dir));
    if (!in) continue;  // torn: the manifest is written last
    nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
    if (!m.is_object() || !m.contains("step") || !m["step"].is_number_integer() || !m.contains("parts")) continue;
    bool parts = true;
    for (const char* role : {"fluid", "structure"}) parts = parts && fs::exists(checkpoint_part(dir, role));
    if (!parts) continue;
    CheckpointInfo info{dir, m["step"].get<long>(), m.value("t", 0.0), m.value("final", false), m};
    if (!best || info.step > best->step) best = std::move(info);
  }
  return best;
}

void archive_interface_state(StateArchive& a, const std::string& name, InterfaceState& s) {
  archive_member(a, name, s);
}

std::string restart_mismatch(const nlohmann::json& part, const RestartIdentity& here) {
  auto text = [&](const char* key) { return part.contains(key) ? part[key].dump() : std::string("(none)"); };
  std::string why;
  auto differ = [&](const std::string& what) { why += (why.empty() ? "" : "; ") + what; };
  if (part.value("role", "") != here.role)
    differ("role: the part is the " + text("role") + "'s, this is the " + here.role);
  if (part.value("case", "") != here.case_hash)
    differ("case: " + text("case") + " in the checkpoint, \"" + here.case_hash +
           "\" for this run (the case differs in a key other than run.t_end_s)");
  if (part.value("protocol_version", -1) != here.protocol_version)
    differ("protocol version: " + text("protocol_version") + " in the checkpoint, " +
           std::to_string(here.protocol_version) + " of this build");
  if (part.value("build", "") != here.build || part.value("program", "") != here.program)
    differ("build: " + text("program") + " " + text("build") + " (source " + text("source") +
           ") wrote the checkpoint, this is " + here.program + " \"" + here.build + "\" (source " + here.source + ")");
  return why;
}

}  // namespace cosim
