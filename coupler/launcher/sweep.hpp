// cosim sweep: a base case run at every point of a parameter study, N runs at
// a time on this machine; a table of each point's summary at the end
// (README "Parameter sweeps", docs/case-file.md "Sweep files", docs/OUTPUT.md).
//
// A sweep only writes case overrides and runs `cosim run` on them; the numbers
// of a point are scripts/summarize's, written as JSON into its run directory
// (summary.json), so that a sweep never parses logs.
#pragma once

#include "cosim/common/config.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace cosim::launcher {

// One swept value: a JSON path of the base case and the values it takes.
struct SweepParameter {
  std::string path;
  std::vector<nlohmann::json> values;
};

// One point: its name (p000, p001, ...) and the value of each parameter.
struct SweepPoint {
  std::string name;
  std::vector<nlohmann::json> values;  // in the order of the parameters
};

struct SweepPlan {
  std::string base_case;           // the base case file (absolute)
  std::vector<std::string> fixed;  // "PATH=VALUE" applied to every point ("set")
  std::vector<SweepParameter> parameters;
  bool zip = false;  // "combine": "zip" (else "product")
  std::vector<SweepPoint> points;
  nlohmann::json document;  // the sweep file, base_case made absolute (DIR/sweep.json)
};

// Reads and checks a sweep file (every error names its JSON path; each
// parameter's path must exist in the base case).
SweepPlan read_sweep(const Config& sweep, const std::string& sweep_file);

// The points: every combination of the values (product, the last parameter
// fastest), or the k-th value of every parameter (zip: all of one length).
std::vector<SweepPoint> sweep_points(const std::vector<SweepParameter>& parameters, bool zip);

// The columns of sweep.csv taken from each point's summary.json, with the
// summary key each comes from.
struct SummaryColumn {
  const char* column;
  const char* key;
};
const std::vector<SummaryColumn>& sweep_summary_columns();

// sweep.csv for the plan, from the summary.json files under out_dir.
void write_sweep_table(const SweepPlan& plan, const std::string& out_dir);

// Runs the points not yet finished (no summary.json), `jobs` at a time, with a
// progress line; writes sweep.csv. Returns 0 (every point done), 1 (some
// failed) or 130 (interrupted). With `only_point` (a Slurm array task), that
// point alone and no table.
int run_sweep(const SweepPlan& plan, const std::string& out_dir, int jobs, const std::string& only_point = "");

// The plan a sweep directory was made with (DIR/sweep.json).
SweepPlan read_sweep_dir(const std::string& out_dir);

// Slurm: one array task per unfinished point, each `cosim sweep DIR/sweep.json
// --out DIR --point pNNN` on one node (DIR must be on a filesystem the nodes
// share). Writes DIR/sweep.sbatch and submits it with sbatch; the table comes
// from `cosim sweep --collect DIR` once the tasks are done.
struct SlurmOptions {
  std::string partition;                 // --partition (empty: the cluster's default)
  std::string time_limit;                // --time per task (empty: the partition's)
  int cpus_per_task = 2;                 // each run is two processes
  std::vector<std::string> sbatch_args;  // further sbatch options, as given
};
int submit_sweep_to_slurm(const SweepPlan& plan, const std::string& out_dir, const SlurmOptions& options);

// Default for --jobs: half the cores (each run is two processes), at least 1.
int default_sweep_jobs();

// The environment of a local sweep's points: OMP_NUM_THREADS = the available
// cores / jobs (at least 1), so that `jobs` runs at once, each with its
// participants' compute threads (fluid.threads) capped by it, never ask for
// more threads than there are cores; nothing when the user set OMP_NUM_THREADS.
std::map<std::string, std::string> sweep_point_environment(int jobs);

}  // namespace cosim::launcher
