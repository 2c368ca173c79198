// cosim sweep, see sweep.hpp.
#include "sweep.hpp"

#include "cosim/common/interrupt.hpp"
#include "cosim/common/threads.hpp"
#include "processes.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace cosim::launcher {
namespace {

using Clock = std::chrono::steady_clock;

std::string element_path(std::size_t k, const std::string& key) {
  return "parameters." + std::to_string(k) + (key.empty() ? "" : "." + key);
}

// The node at a dotted path of a JSON document (array elements by index), or null.
const nlohmann::json* find_path(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  std::stringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) {
    if (node->is_object()) {
      auto it = node->find(part);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
      std::size_t k = std::stoul(part);
      if (k >= node->size()) return nullptr;
      node = &(*node)[k];
    } else {
      return nullptr;
    }
  }
  return node;
}

SweepParameter read_parameter(const nlohmann::json& j, std::size_t k, const nlohmann::json& base) {
  if (!j.is_object()) throw ConfigError(element_path(k, ""), "expected an object {\"path\": ..., \"values\": [...]}");
  for (const auto& [key, value] : j.items())
    if (key != "path" && key != "values" && key != "from" && key != "to" && key != "count")
      throw ConfigError(element_path(k, key), "unknown key (known: path, values, from, to, count)");
  SweepParameter p;
  if (!j.contains("path") || !j["path"].is_string() || j["path"].get<std::string>().empty())
    throw ConfigError(element_path(k, "path"), "required: the JSON path of a value of the base case");
  p.path = j["path"].get<std::string>();
  if (!find_path(base, p.path))  // a misspelt path would fail every point
    throw ConfigError(element_path(k, "path"), "\"" + p.path + "\" is not a value of the base case");
  const bool listed = j.contains("values"), ranged = j.contains("from") || j.contains("to") || j.contains("count");
  if (listed == ranged)
    throw ConfigError(element_path(k, listed ? "from" : "values"),
                      "give either \"values\": [...] or \"from\", \"to\" and \"count\"");
  if (listed) {
    if (!j["values"].is_array() || j["values"].empty())
      throw ConfigError(element_path(k, "values"), "expected a non-empty list");
    for (const auto& v : j["values"]) p.values.push_back(v);
    return p;
  }
  for (const char* key : {"from", "to"})
    if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()))
      throw ConfigError(element_path(k, key), "required with a range: a finite number");
  if (!j.contains("count") || !j["count"].is_number_integer() || j["count"].get<long>() < 2)
    throw ConfigError(element_path(k, "count"), "required with a range: an integer >= 2 (both ends included)");
  const double from = j["from"].get<double>(), to = j["to"].get<double>();
  const long n = j["count"].get<long>();
  for (long i = 0; i < n; ++i) p.values.emplace_back(i == n - 1 ? to : from + (to - from) * double(i) / double(n - 1));
  return p;
}

// The value as it goes into a --set assignment and a table cell.
std::string value_text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number_text(const nlohmann::json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<long>());
  if (v.is_number()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
    return buf;
  }
  return v.is_null() ? "" : value_text(v);
}

std::string scripts_dir() {
  if (const char* s = std::getenv("COSIM_SCRIPTS")) return s;
  return COSIM_SCRIPTS_DIR;
}

std::string self_executable() { return fs::read_symlink("/proc/self/exe").string(); }

// The point's record beside its run directory: what it was run with.
nlohmann::json point_record(const SweepPlan& plan, const SweepPoint& p) {
  nlohmann::json j = {{"base_case", plan.base_case}, {"set", plan.fixed}, {"parameters", nlohmann::json::object()}};
  for (std::size_t k = 0; k < plan.parameters.size(); ++k) j["parameters"][plan.parameters[k].path] = p.values[k];
  return j;
}

struct Job {
  const SweepPoint* point = nullptr;
  pid_t pid = -1;
  bool summarizing = false;  // cosim run is done; scripts/summarize runs
  Clock::time_point started;
};

}  // namespace

std::vector<SweepPoint> sweep_points(const std::vector<SweepParameter>& parameters, bool zip) {
  std::vector<SweepPoint> points;
  if (parameters.empty()) return points;
  std::size_t count = 1;
  if (zip) {
    count = parameters[0].values.size();
    for (std::size_t k = 1; k < parameters.size(); ++k)
      if (parameters[k].values.size() != count)
        throw ConfigError(element_path(k, "values"), "\"combine\": \"zip\" needs lists of one length: " +
                                                         std::to_string(parameters[k].values.size()) + " values, " +
                                                         "parameters.0 has " + std::to_string(count));
  } else {
    for (const auto& p : parameters) count *= p.values.size();
  }
  for (std::size_t i = 0; i < count; ++i) {
    SweepPoint point;
    char name[32];
    std::snprintf(name, sizeof name, "p%03zu", i);
    point.name = name;
    std::size_t rest = i;
    point.values.resize(parameters.size());
    for (std::size_t k = parameters.size(); k-- > 0;) {
      const std::size_t n = parameters[k].values.size();
      point.values[k] = parameters[k].values[zip ? i : rest % n];
      rest /= n;
    }
    points.push_back(std::move(point));
  }
  return points;
}

SweepPlan read_sweep(const Config& c, const std::string& sweep_file) {
  SweepPlan plan;
  c.string_or("description", "");
  const fs::path dir = fs::absolute(sweep_file).parent_path();
  const std::string base = c.string("base_case");
  plan.base_case = (fs::path(base).is_absolute() ? fs::path(base) : dir / base).lexically_normal().string();
  if (!fs::is_regular_file(plan.base_case)) throw c.error("base_case", "no file " + plan.base_case);
  nlohmann::json base_doc;
  {
    std::ifstream in(plan.base_case);
    try {
      base_doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw c.error("base_case", plan.base_case + " is not JSON: " + e.what());
    }
  }
  plan.zip = c.string_or("combine", "product", {"product", "zip"}) == "zip";
  if (c.has("set")) {
    const nlohmann::json& fixed = c.json()["set"];
    if (!fixed.is_object()) throw c.error("set", "expected an object {\"PATH\": VALUE, ...}");
    for (const auto& [path, value] : fixed.items()) plan.fixed.push_back(path + "=" + value_text(value));
    c.accept_subtree("set");
  }
  if (!c.has("parameters") || !c.json()["parameters"].is_array() || c.json()["parameters"].empty())
    throw c.error("parameters", "required: a non-empty list of {\"path\": ..., \"values\": [...]}");
  c.accept_subtree("parameters");
  std::set<std::string> seen;
  const nlohmann::json& list = c.json()["parameters"];
  for (std::size_t k = 0; k < list.size(); ++k) {
    plan.parameters.push_back(read_parameter(list[k], k, base_doc));
    if (!seen.insert(plan.parameters.back().path).second)
      throw ConfigError(element_path(k, "path"), "\"" + plan.parameters.back().path + "\" is swept twice");
  }
  c.check_unknown();
  plan.points = sweep_points(plan.parameters, plan.zip);
  plan.document = c.document();
  plan.document["base_case"] = plan.base_case;
  return plan;
}

const std::vector<SummaryColumn>& sweep_summary_columns() {
  static const std::vector<SummaryColumn> columns = {
      {"peak_force_n", "peak_force_n"},
      {"peak_force_time_s", "peak_force_time_s"},
      {"first_full_opening_time_s", "first_full_opening_time_s"},
      {"fill_time_s", "design_fill_time_s"},
      {"terminal_descent_rate_m_s", "terminal_descent_rate_m_s"},
      {"steps", "fluid_steps"},
      {"wall_s", "fluid_wall_total_s"},
  };
  return columns;
}

void write_sweep_table(const SweepPlan& plan, const std::string& out_dir) {
  const std::string path = out_dir + "/sweep.csv", temp = path + ".tmp";
  {
    std::ofstream out(temp);
    out << "point,status";
    for (const auto& p : plan.parameters) out << "," << csv_cell(p.path);
    for (const auto& col : sweep_summary_columns()) out << "," << col.column;
    out << ",run_dir\n";
    for (const SweepPoint& point : plan.points) {
      const std::string run_dir = out_dir + "/" + point.name;
      nlohmann::json summary;
      std::string status = "not run";
      if (std::ifstream in(run_dir + "/summary.json"); in) {
        try {
          summary = nlohmann::json::parse(in);
          status = "done";
        } catch (const nlohmann::json::exception&) {
          status = "failed";
        }
      } else if (fs::exists(out_dir + "/" + point.name + ".failed")) {
        status = "failed";
      }
      out << point.name << "," << status;
      for (const auto& v : point.values) out << "," << csv_cell(value_text(v));
      for (const auto& col : sweep_summary_columns())
        out << "," << (summary.contains(col.key) ? csv_cell(number_text(summary[col.key])) : "");
      out << "," << csv_cell(point.name) << "\n";
    }
  }
  fs::rename(temp, path);
}

int default_sweep_jobs() {
  const unsigned cores = std::thread::hardware_concurrency();
  return std::max(1, static_cast<int>(cores / 2));
}

std::map<std::string, std::string> sweep_point_environment(int jobs) {
  if (std::getenv("OMP_NUM_THREADS")) return {};  // the user's own budget, inherited
  return {{"OMP_NUM_THREADS", std::to_string(std::max(1, available_cores() / std::max(1, jobs)))}};
}

namespace {

// Creates DIR with its sweep.json and the points' records; returns the points
// still to run (all, or `only`) and counts the finished ones in `skipped`.
std::vector<const SweepPoint*> prepare_points(const SweepPlan& plan, const std::string& out_dir,
                                              const std::string& only, long& skipped) {
  if (!only.empty() &&
      std::none_of(plan.points.begin(), plan.points.end(), [&](const SweepPoint& p) { return p.name == only; }))
    throw std::runtime_error("the sweep has no point " + only);
  fs::create_directories(out_dir);
  const std::string plan_file = out_dir + "/sweep.json";
  if (std::ifstream in(plan_file); in) {
    nlohmann::json had = nlohmann::json::parse(in, nullptr, false);
    if (had.is_discarded() || had.value("parameters", nlohmann::json()) != plan.document["parameters"] ||
        had.value("set", nlohmann::json()) != plan.document.value("set", nlohmann::json()) ||
        had.value("base_case", "") != plan.base_case ||
        had.value("combine", "product") != plan.document.value("combine", "product"))
      throw std::runtime_error(out_dir + " holds another sweep (" + plan_file + "): use another --out directory");
  } else {
    std::ofstream(plan_file + ".tmp") << plan.document.dump(1) << "\n";
    fs::rename(plan_file + ".tmp", plan_file);
  }
  std::vector<const SweepPoint*> pending;
  skipped = 0;
  for (const SweepPoint& p : plan.points) {
    if (!only.empty() && p.name != only) continue;
    const std::string record = out_dir + "/" + p.name + ".point.json";
    const nlohmann::json wanted = point_record(plan, p);
    if (std::ifstream in(record); in) {
      nlohmann::json had = nlohmann::json::parse(in, nullptr, false);
      if (had != wanted)
        throw std::runtime_error(record +
                                 " was run with other values than the sweep file gives now: "
                                 "use another --out directory, or remove it");
    }
    if (fs::exists(out_dir + "/" + p.name + "/summary.json")) {
      ++skipped;
      continue;
    }
    std::ofstream(record) << wanted.dump(1) << "\n";
    pending.push_back(&p);
  }
  return pending;
}

}  // namespace

SweepPlan read_sweep_dir(const std::string& out_dir) {
  const std::string file = out_dir + "/sweep.json";
  if (!fs::is_regular_file(file)) throw std::runtime_error(out_dir + " is not a sweep directory (no sweep.json)");
  return read_sweep(Config::load(file), file);
}

int run_sweep(const SweepPlan& plan, const std::string& out_dir, int jobs, const std::string& only_point) {
  const std::string cosim = self_executable(), summarize = scripts_dir() + "/summarize";
  if (::access(summarize.c_str(), X_OK) != 0)
    throw std::runtime_error("cannot execute " + summarize + " (set COSIM_SCRIPTS to the scripts/ directory)");
  long skipped = 0, done = 0, failed = 0;
  std::vector<const SweepPoint*> pending = prepare_points(plan, out_dir, only_point, skipped);
  std::cout << "sweep: " << plan.points.size() << " points into " << out_dir << ", " << skipped << " already done, "
            << pending.size() << " to run, " << jobs << " at a time" << std::endl;

  // The threads of each point's participants: the cores shared out among the jobs.
  const std::map<std::string, std::string> point_environment = sweep_point_environment(jobs);
  const Clock::time_point start = Clock::now();
  std::vector<Job> running;
  std::size_t next = 0;
  double finished_wall = 0.0;  // of the points finished in this sweep
  long finished_here = 0;
  bool stopping = false;
  Clock::time_point last_line = start - std::chrono::seconds(10);
  auto progress = [&](bool force) {
    const Clock::time_point now = Clock::now();
    if (!force && now - last_line < std::chrono::seconds(5)) return;
    last_line = now;
    const double wall = std::chrono::duration<double>(now - start).count();
    std::string eta = "?";
    if (finished_here > 0) {
      const double per_point = finished_wall / double(finished_here);
      double left = double(pending.size() - next) * per_point;
      for (const Job& j : running)
        left += std::max(0.0, per_point - std::chrono::duration<double>(now - j.started).count());
      eta = format_duration(left / std::max(1, jobs));
    }
    std::cout << "sweep: " << done + skipped << "/" << plan.points.size() << " done, " << running.size() << " running, "
              << failed << " failed, wall " << format_duration(wall) << ", ETA " << eta << std::endl;
  };
  auto point_failed = [&](const Job& j, const std::string& why) {
    ++failed;
    std::ofstream(out_dir + "/" + j.point->name + ".failed") << why << "\n";
    std::cout << "sweep: " << j.point->name << " failed: " << why << " (log: " << out_dir << "/" << j.point->name
              << ".log)" << std::endl;
  };

  while ((!stopping && next < pending.size()) || !running.empty()) {
    bool changed = false;
    if (interrupted() && !stopping) {
      stopping = true;
      std::cout << "sweep: interrupted; stopping " << running.size() << " running point(s)" << std::endl;
      for (const Job& j : running) ::kill(j.pid, SIGINT);
    }
    while (!stopping && next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const SweepPoint& p = *pending[next++];
      const std::string run_dir = out_dir + "/" + p.name;
      fs::remove(out_dir + "/" + p.name + ".failed");
      std::vector<std::string> argv = {cosim, "run", plan.base_case, "--out", run_dir, "--overwrite"};
      for (const std::string& s : plan.fixed) argv.insert(argv.end(), {"--set", s});
      for (std::size_t k = 0; k < plan.parameters.size(); ++k)
        argv.insert(argv.end(), {"--set", plan.parameters[k].path + "=" + value_text(p.values[k])});
      Job j;
      j.point = &p;
      j.started = Clock::now();
      j.pid = spawn(argv, point_environment, out_dir + "/" + p.name + ".log");
      running.push_back(j);
      changed = true;
    }
    for (std::size_t k = 0; k < running.size();) {
      Job& j = running[k];
      int raw = 0;
      if (::waitpid(j.pid, &raw, WNOHANG) != j.pid) {
        ++k;
        continue;
      }
      changed = true;
      const int status = decode_status(raw);
      const std::string run_dir = out_dir + "/" + j.point->name;
      if (!j.summarizing && status == 0 && !stopping) {
        // The numbers of the point: scripts/summarize, as JSON into its run directory.
        j.summarizing = true;
        j.pid = spawn({summarize, run_dir, "--json", run_dir + "/summary.json.tmp"}, {},
                      out_dir + "/" + j.point->name + ".summary.log");
        ++k;
        continue;
      }
      if (j.summarizing && status == 0) {
        fs::rename(run_dir + "/summary.json.tmp", run_dir + "/summary.json");
        ++done;
        ++finished_here;
        finished_wall += std::chrono::duration<double>(Clock::now() - j.started).count();
      } else if (j.summarizing) {
        point_failed(j, "scripts/summarize: " + describe_status(status));
      } else if (!stopping || status != 130) {
        point_failed(j, "cosim run: " + describe_status(status));
      }
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
    }
    progress(changed);
    if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (only_point.empty()) write_sweep_table(plan, out_dir);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << "sweep: " << done + skipped << " of " << plan.points.size() << " points done (" << skipped
            << " from before), " << failed << " failed, in " << format_duration(wall) << "; table " << out_dir
            << "/sweep.csv" << std::endl;
  if (stopping) return 130;
  return failed > 0 ? 1 : 0;
}

int submit_sweep_to_slurm(const SweepPlan& plan, const std::string& out_dir, const SlurmOptions& o) {
  long skipped = 0;
  std::vector<const SweepPoint*> pending = prepare_points(plan, out_dir, "", skipped);
  const std::string dir = fs::absolute(out_dir).lexically_normal().string();
  if (pending.empty()) {
    std::cout << "sweep: all " << plan.points.size() << " points of " << dir
              << " are done; the table: cosim sweep --collect " << dir << std::endl;
    write_sweep_table(plan, dir);
    return 0;
  }
  for (const SweepPoint* p : pending) fs::remove(dir + "/" + p->name + ".failed");
  // One array task per point: the task's index picks its point, and it runs
  // `cosim sweep --point` (cosim run, then scripts/summarize) on its node.
  const std::string script = dir + "/sweep.sbatch";
  {
    std::ofstream out(script);
    out << "#!/bin/bash\n"
        << "#SBATCH --job-name=cosim-sweep-" << fs::path(dir).filename().string() << "\n"
        << "#SBATCH --array=0-" << pending.size() - 1 << "\n"
        << "#SBATCH --nodes=1\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
        << "#SBATCH --output=" << dir << "/slurm-%A_%a.out\n";
    if (!o.partition.empty()) out << "#SBATCH --partition=" << o.partition << "\n";
    if (!o.time_limit.empty()) out << "#SBATCH --time=" << o.time_limit << "\n";
    out << "# " << pending.size() << " of the sweep's " << plan.points.size()
        << " points (the others are done); written by cosim sweep --slurm\n"
        << "points=(";
    for (const SweepPoint* p : pending) out << " " << p->name;
    out << " )\n"
        << "export COSIM_SCRIPTS=" << scripts_dir() << "\n"
        << "exec " << self_executable() << " sweep " << dir << "/sweep.json --out " << dir
        << " --point \"${points[$SLURM_ARRAY_TASK_ID]}\"\n";
  }
  std::vector<std::string> argv = {"/bin/sh", "-c", "exec sbatch \"$@\"", "sbatch"};
  argv.insert(argv.end(), o.sbatch_args.begin(), o.sbatch_args.end());
  argv.push_back(script);
  std::string reply;
  const int status = run_captured(argv, {}, reply);
  while (!reply.empty() && (reply.back() == '\n' || reply.back() == ' ')) reply.pop_back();
  if (status != 0) {
    std::cerr << "cosim: sbatch " << script << " failed (" << describe_status(status) << "):\n" << reply << "\n";
    return 1;
  }
  std::cout << "sweep: " << reply << ": " << pending.size() << " points as a Slurm array (" << skipped
            << " already done), logs " << dir << "/slurm-*.out; when they are done: cosim sweep --collect " << dir
            << std::endl;
  return 0;
}

}  // namespace cosim::launcher
