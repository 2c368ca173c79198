#include "checkpoints.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace fs = std::filesystem;

namespace cosim {
namespace {

// Two complete checkpoints are kept: the newest, and the one before it in case
// the newest is lost with its disk block.
constexpr std::size_t kKeptCheckpoints = 2;

double tolerance(double t) { return 1e-9 * std::max(1.0, std::abs(t)); }

}  // namespace

Checkpoints::Checkpoints(const EngineContext& c)
    : plan_(c.restart), recorder_(c.recorder), t_start_(c.run.t_start), every_(c.run.checkpoint_every) {}

bool Checkpoints::due(const TimeWindow& w, bool last) const {
  if (!enabled()) return false;
  return last || w.t >= t_start_ + static_cast<double>(next_) * every_ - tolerance(w.t);
}

void Checkpoints::write(const TimeWindow& w, bool last, const std::function<void(StateArchive&)>& fill) {
  while (t_start_ + static_cast<double>(next_) * every_ - tolerance(w.t) <= w.t) ++next_;
  const std::string dir = checkpoint_dir(plan_->run_dir, w.step);
  fs::create_directories(dir);
  StateArchive a = StateArchive::for_saving();
  a.header() = plan_->identity.to_json();
  a.header()["step"] = w.step;
  a.header()["t"] = w.t;
  a.header()["final"] = last;
  {
    auto s = a.scope("checkpoints");
    a.field("next", next_);
  }
  fill(a);
  {
    auto s = a.scope("recorder");
    std::string rows = nlohmann::json(recorder_.rows()).dump();
    a.field("rows", rows);
  }
  a.write(checkpoint_part(dir, plan_->identity.role));
  if (plan_->identity.role == "structure") {
    write_manifest(dir, w, last, a.header());
    prune(w.step);
  }
}

void Checkpoints::resume(StateArchive& a) {
  auto s = a.scope("checkpoints");
  a.field("next", next_);
}

void Checkpoints::write_manifest(const std::string& dir, const TimeWindow& w, bool last,
                                 const nlohmann::json& own) const {
  // The fluid wrote its part before the message that brought this side here.
  const nlohmann::json fluid = StateArchive::read_header(checkpoint_part(dir, "fluid"));
  if (fluid.value("step", -1L) != w.step)
    throw std::runtime_error("checkpoint " + dir + ": the fluid's part is of step " +
                             fluid.value("step", nlohmann::json()).dump() + ", this side's of step " +
                             std::to_string(w.step));
  nlohmann::json manifest = {
      {"format", 1}, {"step", w.step}, {"t", w.t}, {"final", last}, {"parts", {{"fluid", fluid}, {"structure", own}}}};
  write_file_atomically(checkpoint_manifest(dir), manifest.dump(2) + "\n");
}

void Checkpoints::prune(long step) const {
  std::map<long, std::string> complete;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(checkpoints_dir(plan_->run_dir), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("step-", 0) != 0) continue;
    const long s = std::strtol(name.c_str() + 5, nullptr, 10);
    if (fs::exists(checkpoint_manifest(entry.path().string()))) complete[s] = entry.path().string();
    else if (s < step)
      fs::remove_all(entry.path(), ec);  // torn by an earlier crash
  }
  while (complete.size() > kKeptCheckpoints) {
    fs::remove_all(complete.begin()->second, ec);
    complete.erase(complete.begin());
  }
}

Recorder::RowCounts checkpoint_rows(StateArchive& a) {
  auto s = a.scope("recorder");
  std::string rows;
  a.field("rows", rows);
  return nlohmann::json::parse(rows).get<Recorder::RowCounts>();
}

}  // namespace cosim
