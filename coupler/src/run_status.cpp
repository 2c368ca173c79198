#include "cosim/coupler/run_status.hpp"

#include "spellings.hpp"

#include <array>

#include <algorithm>
#include <sstream>

namespace cosim {

namespace {
constexpr std::array<Spelling<Outcome>, 3> kOutcomes{
    {{"done", Outcome::Done}, {"failed", Outcome::Failed}, {"interrupted", Outcome::Interrupted}}};
}  // namespace

const char* to_string(Outcome outcome) { return spelling_of(kOutcomes, outcome, "failed"); }

Outcome outcome_of(const std::string& spelling) { return value_of(kOutcomes, spelling).value_or(Outcome::Failed); }

double RunStatus::wall_other() const { return std::max(0.0, wall_total - summary.wall_solver - summary.wall_coupling); }

std::string RunStatus::summary_line() const {
  std::ostringstream line;
  line << summary.steps << " steps to t = " << summary.t_end << " s; wall time in solver " << summary.wall_solver
       << " s, in coupling " << summary.wall_coupling << " s";
  if (scheme == SchemeKind::Implicit && summary.steps > 0)
    line << "; " << summary.iterations << " coupling iterations (" << double(summary.iterations) / double(summary.steps)
         << " per step)";
  line << "; other " << wall_other() << " s of " << wall_total << " s";
  return line.str();
}

nlohmann::json RunStatus::to_json() const {
  nlohmann::json s = {{"program", program}, {"outcome", to_string(outcome)}, {"exit_status", exit_status}};
  if (outcome != Outcome::Done) {
    s["error"] = {{"code", error_code ? proto::to_string(*error_code) : ""},
                  {"text", error_text},
                  {"caused_by_peer", caused_by_peer}};
  } else {
    s["scheme"] = to_string(scheme);
    s["steps"] = summary.steps;
    s["t_end"] = summary.t_end;
    s["iterations"] = summary.iterations;
    s["wall_s"] = {{"solver", summary.wall_solver},
                   {"coupling", summary.wall_coupling},
                   {"other", wall_other()},
                   {"total", wall_total}};
    s["values"] = values;
  }
  return {{"role", role}, {"status", s}};
}

std::optional<RunStatus> RunStatus::from_json(const nlohmann::json& message) {
  if (!message.is_object() || !message.contains("status") || !message["status"].is_object()) return std::nullopt;
  const nlohmann::json& s = message["status"];
  RunStatus r;
  r.role = message.value("role", "");
  r.program = s.value("program", "");
  r.outcome = outcome_of(s.value("outcome", to_string(Outcome::Failed)));
  r.exit_status = s.value("exit_status", 1);
  if (s.contains("error") && s["error"].is_object()) {
    proto::ErrorCode code{};
    if (proto::parse_error_code(s["error"].value("code", ""), code)) r.error_code = code;
    r.error_text = s["error"].value("text", "");
    r.caused_by_peer = s["error"].value("caused_by_peer", false);
  }
  r.scheme = scheme_kind_of(s.value("scheme", "")).value_or(SchemeKind::Explicit);
  r.summary.steps = s.value("steps", 0L);
  r.summary.t_end = s.value("t_end", 0.0);
  r.summary.iterations = s.value("iterations", 0L);
  if (s.contains("wall_s") && s["wall_s"].is_object()) {
    r.summary.wall_solver = s["wall_s"].value("solver", 0.0);
    r.summary.wall_coupling = s["wall_s"].value("coupling", 0.0);
    r.wall_total = s["wall_s"].value("total", 0.0);
  }
  if (s.contains("values") && s["values"].is_object())
    for (auto it = s["values"].begin(); it != s["values"].end(); ++it)
      if (it->is_number()) r.values[it.key()] = it->get<double>();
  return r;
}

void write_timing_attributes(Recorder& recorder, const RunStatus& status) {
  recorder.write_attribute("/", "wall_solver_s", status.summary.wall_solver);
  recorder.write_attribute("/", "wall_coupling_s", status.summary.wall_coupling);
  recorder.write_attribute("/", "wall_other_s", status.wall_other());
  recorder.write_attribute("/", "wall_total_s", status.wall_total);
  recorder.write_attribute("/", "coupling_steps", static_cast<double>(status.summary.steps));
  recorder.write_attribute("/", "coupling_iterations", static_cast<double>(status.summary.iterations));
}

}  // namespace cosim
