#include "launcher.hpp"

#include "cosim/common/air_settings.hpp"
#include "cosim/common/interrupt.hpp"
#include "cosim/coupler/restart.hpp"
#include "cosim/coupler/run_status.hpp"
#include "cosim/proto/messages.hpp"
#include "processes.hpp"
#include "run_directory.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace cosim::launcher {
namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  std::string role, program, log_file;
  pid_t pid = -1;
  bool running = false;
  int status = 0;  // exit code, or 128 + signal
  Clock::time_point ended;
  bool stopped_by_launcher = false;
  bool frozen = false;              // it was stopped (SIGSTOP, a debugger) when the launcher ended it
  std::optional<RunStatus> report;  // its final status message, if it sent one
};

// True when the process is stopped (state T or t in /proc/PID/stat): it acts
// on no signal but SIGKILL and SIGCONT.
bool is_stopped(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  auto paren = text.rfind(')');
  if (paren == std::string::npos || paren + 2 >= text.size()) return false;
  return text[paren + 2] == 'T' || text[paren + 2] == 't';
}

// A participant that timed out waiting for its peer: the peer stopped answering.
bool timed_out(const Child& c) { return c.report && c.report->error_code == proto::ErrorCode::Timeout; }

// Of two failed participants, the one that caused the failure: one killed by a
// signal not sent by the launcher, else one whose error was not caused by its
// peer, else the first to stop.
Child* cause_of_failure(Child* first, Child* second) {
  if (second->status == 0) return first;
  auto killed = [](Child* c) { return c->status > 128 && !c->stopped_by_launcher; };
  if (killed(first) != killed(second)) return killed(first) ? first : second;
  auto consequence = [](Child* c) { return c->report && c->report->caused_by_peer; };
  if (consequence(first) != consequence(second)) return consequence(first) ? second : first;
  return first;
}

std::string self_directory() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : self.parent_path().string();
}

bool is_executable(const fs::path& p) { return fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0; }

// The error lines of a participant's log, or its last lines when it has none.
std::string log_excerpt(const std::string& file, std::size_t max_lines = 6) {
  std::ifstream in(file);
  std::vector<std::string> lines, errors;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (line.find("error:") != std::string::npos) errors.push_back(line);
  }
  const auto& pick = errors.empty() ? lines : errors;
  std::string out;
  for (std::size_t i = pick.size() > max_lines ? pick.size() - max_lines : 0; i < pick.size(); ++i)
    out += "    " + pick[i] + "\n";
  return out.empty() ? "    (its log " + file + " is empty)\n" : out;
}

class ProgressLine {
 public:
  explicit ProgressLine(double t_start, double t_end) : t_start_(t_start), t_end_(t_end) {}
  void update(const nlohmann::json& report) {
    std::string role = report.value("role", "?");
    if (role == "fluid" || !have_fluid_) {
      step_ = report.value("step", 0L);
      t_ = report.value("t", 0.0);
      dt_ = report.value("dt", dt_);
      have_fluid_ = have_fluid_ || role == "fluid";
    }
    if (report.contains("values") && report["values"].is_object())
      for (auto it = report["values"].begin(); it != report["values"].end(); ++it)
        if (it->is_number()) values_[it.key()] = it->get<double>();
  }
  void print(double wall) {
    char head[160];
    double done = (t_ - t_start_) / (t_end_ - t_start_);
    std::string eta = done > 0.01 ? format_duration(wall * (1 - done) / done) : "?";
    std::snprintf(head, sizeof head, "step %7ld  t = %.5g / %.5g s  dt = %.3g s", step_, t_, t_end_, dt_);
    std::string line = head;
    for (const auto& [k, v] : values_) {
      char item[96];
      std::snprintf(item, sizeof item, "  %s = %.4g", k.c_str(), v);
      line += item;
    }
    line += "  wall " + format_duration(wall) + "  ETA " + eta;
    std::cout << line << std::endl;
  }

 private:
  double t_start_, t_end_;
  long step_ = 0;
  double t_ = 0, dt_ = 0;
  bool have_fluid_ = false;
  std::map<std::string, double> values_;
};

void signal_child(Child& c, int sig) {
  if (!c.running) return;
  c.stopped_by_launcher = true;
  if (is_stopped(c.pid)) c.frozen = true;
  ::kill(c.pid, sig);
  // A stopped process keeps a SIGTERM pending until it runs again: let it run,
  // so that it writes its records and exits.
  if (sig != SIGKILL) ::kill(c.pid, SIGCONT);
}

void reap(Child& c) {
  if (!c.running) return;
  int raw = 0;
  pid_t r = ::waitpid(c.pid, &raw, WNOHANG);
  if (r == c.pid) {
    c.running = false;
    c.status = decode_status(raw);
    c.ended = Clock::now();
  }
}

// SIGTERM, then SIGKILL after `grace`: whatever happens, nobody is left behind.
void stop(const std::vector<Child*>& children, double grace) {
  for (Child* c : children) signal_child(*c, SIGTERM);
  auto deadline = Clock::now() + std::chrono::duration<double>(grace);
  for (;;) {
    bool any = false;
    for (Child* c : children) reap(*c), any = any || c->running;
    if (!any) return;
    if (Clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (Child* c : children) {
    if (!c->running) continue;
    c->stopped_by_launcher = true;
    ::kill(c->pid, SIGKILL);
    int raw = 0;
    ::waitpid(c->pid, &raw, 0);
    c->running = false;
    c->status = decode_status(raw);
  }
}

// Why the run directory no longer holds the run's records (empty when it does):
// removed or replaced during the run, or a record file gone (our
// participants, which send a final status, write ROLE.h5 there, docs/OUTPUT.md).
std::string records_lost(const std::string& dir, const struct stat& at_start) {
  struct stat now {};
  if (::stat(dir.c_str(), &now) != 0) return "the run directory " + dir + " was removed during the run";
  if (now.st_dev != at_start.st_dev || now.st_ino != at_start.st_ino)
    return "the run directory " + dir + " was replaced during the run";
  if (::stat((dir + "/case.json").c_str(), &now) != 0) return "case.json was removed from " + dir;
  return "";
}

}  // namespace

std::string find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return is_executable(name) ? fs::absolute(name).string() : "";
  fs::path sibling = fs::path(self_directory()) / name;
  if (is_executable(sibling)) return sibling.string();
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && is_executable(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  return "";
}

CaseSummary validate_case(const Config& root) {
  CaseSummary c;
  c.description = root.string_or("description", "");
  c.run = RunSettings::parse(root.section("run"));
  ParticipantAir air(CaseAir::parse(root));  // checked here too, so that its errors come first
  c.coupling = CouplingSettings::parse(root.optional_section("coupling"), air);
  if (c.coupling.transport == Transport::Tcp && !c.coupling.endpoint) {
    try {
      (void)free_tcp_port(c.coupling.host);
    } catch (const std::exception&) {
      throw root.optional_section("coupling")
          .error("host", "'" + c.coupling.host + "' cannot be bound here: not an address of this machine");
    }
  }
  for (const char* role : {"fluid", "structure"}) {
    Config section = root.section(role);
    std::string name = section.string("executable");
    std::string path = find_executable(name);
    if (path.empty())
      throw section.error("executable", "'" + name + "' is not an executable here, next to cosim (" + self_directory() +
                                            ") or on PATH");
    (std::string(role) == "fluid" ? c.fluid_executable : c.structure_executable) = path;
    root.accept_subtree(role);  // its keys are the participant's to validate
  }
  root.check_unknown();
  return c;
}

std::string validate_participants(const CaseSummary& c, const std::string& case_file, const std::string& case_dir,
                                  const std::string& shown_case_file) {
  std::string messages;
  // The air each side reads, as it reports it (a participant that does not
  // report it is not checked).
  nlohmann::json air_used[2];
  int side = 0;
  for (const std::string& exe : {c.fluid_executable, c.structure_executable}) {
    std::string text;
    const int status = run_captured({exe, "--case", case_file, "--validate"},
                                    {{"COSIM_CASE_DIR", case_dir}, {"COSIM_CASE_NAME", shown_case_file}}, text);
    if (status != 0) {
      messages += text.empty()
                      ? fs::path(exe).filename().string() + " rejected the case (" + describe_status(status) + ")\n"
                      : text;
    } else {
      // Its report of the air for the check below; its warnings (deprecated keys) to the user.
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);) {
        if (line.rfind(ParticipantAir::report_prefix, 0) == 0) {
          air_used[side] = nlohmann::json::parse(line.substr(std::string(ParticipantAir::report_prefix).size()),
                                                 nullptr, /*allow_exceptions=*/false);
        } else if (line.find("warning:") != std::string::npos) {
          std::cerr << line << "\n";
        }
      }
    }
    ++side;
  }
  if (messages.empty())
    if (auto different = air_disagreement(air_used[0], air_used[1])) messages += "  " + *different + "\n";
  return messages;
}

std::string checkpoint_to_continue(const std::string& run_dir, const Config& root, const CaseSummary& c) {
  std::optional<CheckpointInfo> latest = latest_complete_checkpoint(run_dir);
  if (!latest)
    throw std::runtime_error("no complete checkpoint in " + checkpoints_dir(run_dir) +
                             " (the case writes them with run.checkpoint_every_s)");
  const double tolerance = 1e-9 * std::max(1.0, std::abs(latest->t));
  if (c.run.t_end <= latest->t + tolerance)
    throw std::runtime_error(std::string(latest->final ? "the run is finished" : "its latest checkpoint is") +
                             " at t = " + std::to_string(latest->t) + " s (" + latest->dir +
                             "): give a later end with --t-end");
  std::string why;
  for (const auto& [role, exe] :
       {std::pair<std::string, std::string>{"fluid", c.fluid_executable}, {"structure", c.structure_executable}}) {
    RestartIdentity here{role,
                         fs::path(exe).filename().string(),
                         build_id_of(exe),
                         source_description(),
                         case_hash(root.document()),
                         proto::kVersion};
    const nlohmann::json& part = latest->manifest["parts"].value(role, nlohmann::json::object());
    const std::string differs = restart_mismatch(part, here);
    if (!differs.empty()) why.append("\n  the ").append(role).append("'s part: ").append(differs);
  }
  if (!why.empty()) throw std::runtime_error("checkpoint " + latest->dir + " cannot continue this run:" + why);
  // Torn checkpoints after it (a crash during their writes) would be in the way.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(checkpoints_dir(run_dir), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("step-", 0) == 0 && std::strtol(name.c_str() + 5, nullptr, 10) > latest->step)
      fs::remove_all(entry.path(), ec);
  }
  return latest->dir;
}

int launch(const CaseSummary& c, const LaunchOptions& o) {
  const std::string endpoint = c.coupling.endpoint ? *c.coupling.endpoint
                               : c.coupling.transport == Transport::Ipc
                                   ? "ipc://" + o.scratch_dir + "/coupling"
                                   : "tcp://" + c.coupling.host + ":" + std::to_string(free_tcp_port(c.coupling.host));
  const std::string progress_endpoint = "ipc://" + o.scratch_dir + "/progress";
  zmq::context_t context(1);
  zmq::socket_t progress(context, zmq::socket_type::pull);
  progress.set(zmq::sockopt::linger, 0);
  progress.bind(progress_endpoint);

  std::map<std::string, std::string> env = {
      {"COSIM_RUN_TOKEN", make_run_token()}, {"COSIM_PROGRESS", progress_endpoint}, {"COSIM_CASE_DIR", o.case_dir}};
  ProgressLine line(c.run.t_start, c.run.t_end);
  Child fluid{"fluid",
              fs::path(c.fluid_executable).filename().string(),
              o.run_dir + "/fluid.log",
              -1,
              false,
              0,
              {},
              false,
              false,
              std::nullopt};
  Child structure{"structure",
                  fs::path(c.structure_executable).filename().string(),
                  o.run_dir + "/structure.log",
                  -1,
                  false,
                  0,
                  {},
                  false,
                  false,
                  std::nullopt};
  std::vector<Child*> children{&fluid, &structure};
  // A progress report updates the line; a final status belongs to its sender.
  bool have_report = false;
  auto take = [&](const zmq::message_t& message) {
    try {
      nlohmann::json j = nlohmann::json::parse(message.to_string());
      if (std::optional<RunStatus> status = RunStatus::from_json(j)) {
        const auto sender =  // one child per role
            std::find_if(children.begin(), children.end(), [&](const Child* c) { return c->role == status->role; });
        if (sender != children.end()) (*sender)->report = std::move(status);
      } else {
        line.update(j);
        have_report = true;
      }
    } catch (...) {}
  };
  // Over tcp, anyone who can reach the port could connect: each side gets a
  // CURVE key pair of this run and the peer's public key (in its environment,
  // which only this user can read), and the fluid admits only the structure's.
  std::map<std::string, std::string> fluid_env = env, structure_env = env;
  // OpenMP threads (fluid.threads > 1) that sleep when idle instead of spinning:
  // a spinning thread at a barrier holds a core that the thread it waits for, the
  // peer's solver or another job needs (docs/fluid.md, "Threads"). The user's own
  // OMP_WAIT_POLICY is inherited.
  if (!std::getenv("OMP_WAIT_POLICY")) fluid_env["OMP_WAIT_POLICY"] = structure_env["OMP_WAIT_POLICY"] = "passive";
  const bool curve = c.coupling.transport == Transport::Tcp && c.coupling.curve;
  if (curve) {
    if (!zmq_has("curve")) throw std::runtime_error("coupling.curve: this libzmq has no CURVE support (set it false)");
    char fluid_public[41], fluid_secret[41], structure_public[41], structure_secret[41];
    if (zmq_curve_keypair(fluid_public, fluid_secret) != 0 ||
        zmq_curve_keypair(structure_public, structure_secret) != 0)
      throw std::runtime_error("cannot make CURVE key pairs");
    fluid_env["COSIM_CURVE_SECRET_KEY"] = fluid_secret;
    fluid_env["COSIM_CURVE_PUBLIC_KEY"] = fluid_public;
    fluid_env["COSIM_CURVE_PEER_KEY"] = structure_public;
    structure_env["COSIM_CURVE_SECRET_KEY"] = structure_secret;
    structure_env["COSIM_CURVE_PUBLIC_KEY"] = structure_public;
    structure_env["COSIM_CURVE_PEER_KEY"] = fluid_public;
  }
  for (Child* child : children) {
    const std::string& exe = child == &fluid ? c.fluid_executable : c.structure_executable;
    std::vector<std::string> argv{exe, "--case", o.resolved_case_file, "--endpoint", endpoint, "--out", o.run_dir};
    if (!o.restart_dir.empty()) argv.insert(argv.end(), {"--restart", o.restart_dir});
    child->pid = spawn(argv, child == &fluid ? fluid_env : structure_env, child->log_file);
    child->running = true;
  }
  write_text_file(o.run_dir + "/processes.json",
                  nlohmann::json({{"launcher", ::getpid()},
                                  {"fluid", {{"pid", fluid.pid}, {"program", fluid.program}}},
                                  {"structure", {{"pid", structure.pid}, {"program", structure.program}}},
                                  {"endpoint", endpoint},
                                  {"case_dir", o.case_dir}})
                          .dump(2) +
                      "\n");
  std::cout << "cosim: " << fluid.program << " (fluid) and " << structure.program << " (structure) on " << endpoint
            << (curve ? " (CURVE)" : "") << "\ncosim: run directory " << o.run_dir << std::endl;
  if (!o.restart_dir.empty()) std::cout << "cosim: continuing from " << o.restart_dir << std::endl;

  struct stat run_dir_at_start {};
  ::stat(o.run_dir.c_str(), &run_dir_at_start);
  const auto t0 = Clock::now();
  auto last_print = t0 - std::chrono::seconds(1);
  bool interrupted_here = false;
  Child* first_failure = nullptr;
  // A survivor usually stops on its own (PEER_LOST) within this; one that the
  // failed side timed out waiting for, or a stopped process, is not answering
  // and is stopped at once, with a shorter grace before SIGKILL.
  const double survivor_grace = 2.0, unresponsive_grace = 0.5;
  for (;;) {
    zmq::pollitem_t items[] = {{progress.handle(), 0, ZMQ_POLLIN, 0}};
    try {
      zmq::poll(items, 1, std::chrono::milliseconds(100));
    } catch (const zmq::error_t&) {}
    zmq::message_t report;
    while (progress.recv(report, zmq::recv_flags::dontwait)) take(report);
    auto now = Clock::now();
    double wall = std::chrono::duration<double>(now - t0).count();
    if (have_report && now - last_print >= std::chrono::seconds(1)) {
      line.print(wall);
      last_print = now;
    }
    for (Child* child : children) {
      reap(*child);
      if (!child->running && child->status != 0 && !first_failure) first_failure = child;
    }
    if (interrupted() && !interrupted_here) {
      interrupted_here = true;
      std::cout << "cosim: interrupted; stopping both participants" << std::endl;
      stop(children, 5.0);
    }
    if (!fluid.running && !structure.running) break;
    if (first_failure) {
      Child* survivor = first_failure == &fluid ? &structure : &fluid;
      if (survivor->running) {
        bool unresponsive = timed_out(*first_failure) || is_stopped(survivor->pid);
        if (unresponsive) stop({survivor}, unresponsive_grace);
        else if (std::chrono::duration<double>(now - first_failure->ended).count() > survivor_grace)
          stop({survivor}, 3.0);
      }
    }
  }
  double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  // The final statuses were sent before the participants exited; take what is left.
  for (zmq::pollitem_t items[] = {{progress.handle(), 0, ZMQ_POLLIN, 0}};;) {
    try {
      if (zmq::poll(items, 1, std::chrono::milliseconds(50)) <= 0) break;
    } catch (const zmq::error_t&) {
      break;
    }
    zmq::message_t report;
    while (progress.recv(report, zmq::recv_flags::dontwait)) take(report);
  }
  if (have_report) line.print(wall);

  // The records are only results if they are still where the user will look.
  std::string lost = records_lost(o.run_dir, run_dir_at_start);
  for (Child* child : children)
    if (lost.empty() && child->report && !fs::exists(o.run_dir + "/" + child->role + ".h5"))
      lost = child->role + ".h5 was removed from " + o.run_dir;
  if (!lost.empty() && (interrupted_here || first_failure))
    std::cerr << "cosim: " << lost << ": the records are lost" << std::endl;

  if (interrupted_here) {
    std::cout << "cosim: interrupted after " << format_duration(wall) << "; records so far are in " << o.run_dir
              << std::endl;
    return 130;
  }
  if (first_failure) {
    Child* other = first_failure == &fluid ? &structure : &fluid;
    first_failure = cause_of_failure(first_failure, other);
    other = first_failure == &fluid ? &structure : &fluid;
    if (first_failure->frozen || timed_out(*other))
      std::cerr << "cosim: the " << first_failure->role << " (" << first_failure->program << ") stopped answering"
                << (first_failure->frozen ? " (its process was stopped, e.g. by SIGSTOP)" : "")
                << (timed_out(*other) ? "; the " + other->role + " timed out waiting for it" : std::string())
                << "; cosim stopped it" << (first_failure->status == 128 + SIGKILL ? " with SIGKILL" : "") << ":\n"
                << log_excerpt(first_failure->log_file);
    else
      std::cerr << "cosim: the " << first_failure->role << " (" << first_failure->program << ") failed, "
                << describe_status(first_failure->status) << ":\n"
                << log_excerpt(first_failure->log_file);
    if (other->status != 0)
      std::cerr << "cosim: the " << other->role << " (" << other->program << ") then stopped, "
                << describe_status(other->status) << ":\n"
                << log_excerpt(other->log_file, 3);
    if (lost.empty()) std::cerr << "cosim: records so far are in " << o.run_dir << std::endl;
    return 1;
  }
  if (!lost.empty()) {
    std::cerr << "cosim: both participants finished, but " << lost << ": the results are lost" << std::endl;
    return 1;
  }
  std::cout << "cosim: finished in " << format_duration(wall) << "\n";
  for (Child* child : children) {
    if (!child->report) continue;
    const std::string who = "  [" + child->role + ":" + child->program + "] ";
    std::cout << who << "done: " << child->report->summary_line() << "\n";
    if (child->report->values.empty()) continue;
    std::cout << who;
    const char* separator = "";
    for (const auto& [name, value] : child->report->values)
      std::cout << separator << name << " = " << value, separator = ", ";
    std::cout << "\n";
  }
  std::cout << "cosim: results in " << o.run_dir << std::endl;
  return 0;
}

}  // namespace cosim::launcher
