// cosim: runs one co-simulation case: a fluid and a structure participant
// (solvers or stubs, named by the case file) coupled through ZeroMQ.
//
//   cosim run CASE.json [--out DIR] [--overwrite] [--set PATH=VALUE]...
//   cosim validate CASE.json [--set PATH=VALUE]...
//   cosim restart RUN_DIR [--t-end T]
//   cosim sweep SWEEP.json [--out DIR] [--jobs N]
//   cosim sweep SWEEP.json --slurm [--out DIR] [--partition P] [--time T] [--sbatch-arg ARG]...
//   cosim sweep --collect DIR
//
// --set overrides any value of the case file by its JSON path (fluid.cfl=0.4);
// the result is validated like the file and kept as DIR/case.json. The
// command line is CLI11's (cosim --help, cosim run --help, ...).
// Exit status: 0 done, 1 a participant failed, 2 bad usage or case file,
// 130 interrupted. A sweep (sweep.hpp) runs `cosim run` at each point of a
// parameter study, N at a time; exit 1 when a point failed.
#include "cosim/common/command_line.hpp"
#include "cosim/common/interrupt.hpp"
#include "launcher.hpp"
#include "run_directory.hpp"
#include "sweep.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace cosim;
using namespace cosim::launcher;

namespace {

struct SweepArguments {
  std::string sweep_file, out_dir, point, collect_dir;
  int jobs = default_sweep_jobs();
  bool slurm = false;
  SlurmOptions slurm_options;
};

// cosim sweep SWEEP.json [--out DIR] [--jobs N | --slurm [--partition P] [--time T]
//             [--sbatch-arg ARG]... | --point pNNN]
// cosim sweep --collect DIR
// Default DIR runs/sweeps/<sweep stem>, N half the cores.
int sweep_main(const CLI::App& app, SweepArguments a) {
  install_interrupt_handlers();
  if (!a.collect_dir.empty()) {
    try {
      write_sweep_table(read_sweep_dir(a.collect_dir), a.collect_dir);
      std::cout << "sweep: table " << a.collect_dir << "/sweep.csv\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "cosim: " << e.what() << "\n";
      return 2;
    }
  }
  if (a.sweep_file.empty()) return bad_usage(app, "sweep: SWEEP.json is required (or --collect DIR)");
  if (a.out_dir.empty()) a.out_dir = "runs/sweeps/" + std::filesystem::path(a.sweep_file).stem().string();
  SweepPlan plan;
  try {
    plan = read_sweep(Config::load(a.sweep_file), a.sweep_file);
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << a.sweep_file << ": " << e.what() << "\n";
    return 2;
  }
  try {
    if (a.slurm) return submit_sweep_to_slurm(plan, a.out_dir, a.slurm_options);
    return run_sweep(plan, a.out_dir, a.point.empty() ? a.jobs : 1, a.point);
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << e.what() << "\n";
    return 2;
  }
}

// Validates the case `root` (read from `case_file`) and its participants, then
// (unless `validate_only`) runs it in `out_dir`: a new run directory, or the
// run `restart` continues. Returns the exit status.
// `shown_case_file` names the case in the participants' messages (default: case_file).
int check_and_launch(const Config& root, const std::string& case_file, std::string out_dir, bool overwrite,
                     bool validate_only, bool restart, std::string case_dir = "", std::string shown_case_file = "") {
  std::string scratch;
  try {
    CaseSummary summary = validate_case(root);
    const std::string checkpoint = restart ? checkpoint_to_continue(out_dir, root, summary) : "";
    scratch = make_scratch_dir();
    std::string resolved = scratch + "/case.json";
    write_text_file(resolved, root.document().dump(2) + "\n");
    if (case_dir.empty()) case_dir = std::filesystem::absolute(case_file).parent_path().string();
    if (shown_case_file.empty()) shown_case_file = case_file;
    std::string problems = validate_participants(summary, resolved, case_dir, shown_case_file);
    if (!problems.empty()) {
      std::cerr << "cosim: " << case_file << " is not valid:\n" << problems;
      remove_scratch_dir(scratch);
      return 2;
    }
    if (validate_only) {
      std::cout << "cosim: " << case_file << " is valid\n";
      remove_scratch_dir(scratch);
      return 0;
    }
    if (!restart) {
      if (out_dir.empty()) out_dir = default_run_dir(case_file);
      create_run_dir(out_dir, overwrite);
    }
    LaunchOptions options{out_dir, out_dir + "/case.json", scratch, case_dir, checkpoint};
    write_text_file(options.resolved_case_file, root.document().dump(2) + "\n");
    int status = launch(summary, options);
    remove_scratch_dir(scratch);
    return status;
  } catch (const ConfigError& e) {
    std::cerr << "cosim: " << case_file << ": " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << e.what() << "\n";
  }
  if (!scratch.empty()) remove_scratch_dir(scratch);
  return 2;
}

// cosim restart RUN_DIR [--t-end T]: the run's own case (RUN_DIR/case.json),
// from its latest complete checkpoint. Nothing of the case may change but its
// end (docs/restart.md): `--set run.t_end_s=T` is --t-end, any other --set is refused.
int restart_main(const std::string& run_dir, const std::vector<std::string>& sets, const std::string& t_end) {
  const std::string key = "run.t_end_s=";
  std::vector<std::string> overrides;
  for (const std::string& value : sets) {
    if (value.rfind(key, 0) != 0) {
      std::cerr << "cosim: restart: --set " << value
                << " is refused: a restart continues the run's own case, whose only value that may change is "
                   "its end, run.t_end_s (--t-end T)\n";
      return 2;
    }
    overrides.push_back(value);
  }
  if (!t_end.empty()) overrides.push_back(key + t_end);
  install_interrupt_handlers();
  const std::string case_file = run_dir + "/case.json";
  if (!std::filesystem::is_regular_file(case_file)) {
    std::cerr << "cosim: restart: " << run_dir << " holds no run (no case.json)\n";
    return 2;
  }
  // Relative paths in the case are relative to where the first run's case file was.
  std::ifstream processes(run_dir + "/processes.json");
  nlohmann::json launched = nlohmann::json::parse(processes, nullptr, false);
  const std::string case_dir = launched.is_object() ? launched.value("case_dir", "") : "";
  try {
    return check_and_launch(Config::load(case_file, overrides), case_file, run_dir, false, false, true, case_dir);
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << case_file << ": " << e.what() << "\n";
    return 2;
  }
}

// --set PATH=VALUE, once per value.
CLI::Option* add_overrides(CLI::App* command, std::vector<std::string>& overrides) {
  return command
      ->add_option("--set", overrides, "override a value of the case by its JSON path (fluid.cfl=0.4), in the key's unit")
      ->type_name("PATH=VALUE")
      ->expected(1)
      ->take_all()
      ->allow_extra_args(false);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs (or only checks) a fluid-structure co-simulation case; see README.md.\n"
               "Exit status: 0 done, 1 a participant failed, 2 bad usage or case file, 130 interrupted.",
               "cosim"};
  app.require_subcommand(0, 1);

  std::string case_file, out_dir;
  bool overwrite = false;
  std::vector<std::string> overrides;
  CLI::App* run = app.add_subcommand("run", "validate the case and its participants, then run it");
  run->add_option("CASE.json", case_file, "the case file (docs/case-file.md)")->required();
  run->add_option("--out", out_dir, "the run directory (default runs/<case>-<date>-<time>)")->type_name("DIR");
  run->add_flag("--overwrite", overwrite, "replace the run directory if it holds a run");
  add_overrides(run, overrides);
  CLI::App* validate =
      app.add_subcommand("validate", "only check the case: its own sections, then each participant's (EXE --validate)");
  validate->add_option("CASE.json", case_file, "the case file (docs/case-file.md)")->required();
  add_overrides(validate, overrides);

  std::string run_dir, t_end;
  CLI::App* restart = app.add_subcommand("restart", "go on from the run's latest complete checkpoint (docs/restart.md)");
  restart->add_option("RUN_DIR", run_dir, "the directory of the run")->required();
  restart->add_option("--t-end", t_end, "a later end of the run [s] (its run.t_end_s)")->type_name("T");
  add_overrides(restart, overrides)->description("only run.t_end_s=T: the run's case may change only its end");

  SweepArguments sw;
  CLI::App* sweep = app.add_subcommand("sweep", "a parameter study: cosim run at each point of SWEEP.json");
  CLI::Option* file = sweep->add_option("SWEEP.json", sw.sweep_file, "the sweep file (docs/case-file.md)");
  CLI::Option* out = sweep->add_option("--out", sw.out_dir, "the sweep directory (default runs/sweeps/<sweep stem>)")
                         ->type_name("DIR");
  CLI::Option* jobs = sweep->add_option("--jobs", sw.jobs, "points run at once on this machine (default half the cores)")
                          ->type_name("N")
                          ->check(CLI::Range(1, 999999));
  CLI::Option* point = sweep->add_option("--point", sw.point, "run this point only (what a Slurm task runs)")
                           ->type_name("pNNN");
  CLI::Option* slurm = sweep->add_flag("--slurm", sw.slurm, "submit the points not done as a Slurm job array (sbatch)");
  CLI::Option* partition = sweep->add_option("--partition", sw.slurm_options.partition, "the Slurm partition")
                               ->type_name("P")
                               ->needs(slurm);
  CLI::Option* time = sweep->add_option("--time", sw.slurm_options.time_limit, "the Slurm time limit of each task")
                          ->type_name("HH:MM:SS")
                          ->needs(slurm);
  CLI::Option* sbatch = sweep->add_option("--sbatch-arg", sw.slurm_options.sbatch_args,
                                          "one more argument to sbatch (--sbatch-arg=--mem=4G)")
                            ->type_name("ARG")
                            ->expected(1)
                            ->take_all()
                            ->allow_extra_args(false)
                            ->needs(slurm);
  jobs->excludes(slurm);
  point->excludes(slurm);
  sweep->add_option("--collect", sw.collect_dir, "only write DIR/sweep.csv from the points' summaries")
      ->type_name("DIR")
      ->excludes(file)
      ->excludes(out)
      ->excludes(jobs)
      ->excludes(point)
      ->excludes(slurm)
      ->excludes(partition)
      ->excludes(time)
      ->excludes(sbatch);

  if (const int status = parse_command_line(app, argc, argv); status >= 0) return status;
  if (app.get_subcommands().empty()) return bad_usage(app, "a command is required: run, validate, restart or sweep");
  if (sweep->parsed()) return sweep_main(app, sw);
  if (restart->parsed()) return restart_main(run_dir, overrides, t_end);
  install_interrupt_handlers();
  try {
    return check_and_launch(Config::load(case_file, overrides), case_file, out_dir, overwrite, validate->parsed(),
                            false, "", overrides.empty() ? case_file : case_file + " with --set");
  } catch (const ConfigError& e) {
    std::cerr << "cosim: " << case_file << ": " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << e.what() << "\n";
  }
  return 2;
}
