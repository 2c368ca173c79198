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
// the result is validated like the file and kept as DIR/case.json.
// Exit status: 0 done, 1 a participant failed, 2 bad usage or case file,
// 130 interrupted. A sweep (sweep.hpp) runs `cosim run` at each point of a
// parameter study, N at a time; exit 1 when a point failed.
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

void usage() {
  std::cerr << "usage: cosim run CASE.json [--out DIR] [--overwrite] [--set PATH=VALUE]...\n"
               "       cosim validate CASE.json [--set PATH=VALUE]...\n"
               "       cosim restart RUN_DIR [--t-end T]\n"
               "       cosim sweep SWEEP.json [--out DIR] [--jobs N]\n"
               "       cosim sweep SWEEP.json --slurm [--out DIR] [--partition P] [--time T] [--sbatch-arg ARG]...\n"
               "       cosim sweep --collect DIR\n"
               "Runs (or only checks) a fluid-structure co-simulation case; see README.md.\n";
}

// cosim sweep SWEEP.json [--out DIR] [--jobs N | --slurm [--partition P] [--time T]
//             [--sbatch-arg ARG]... | --point pNNN]
// cosim sweep --collect DIR
// Default DIR runs/sweeps/<sweep stem>, N half the cores.
int sweep_main(int argc, char** argv) {
  install_interrupt_handlers();
  if (std::string(argv[2]) == "--collect") {
    if (argc != 4) {
      usage();
      return 2;
    }
    try {
      write_sweep_table(read_sweep_dir(argv[3]), argv[3]);
      std::cout << "sweep: table " << argv[3] << "/sweep.csv\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "cosim: " << e.what() << "\n";
      return 2;
    }
  }
  const std::string sweep_file = argv[2];
  std::string out_dir = "runs/sweeps/" + std::filesystem::path(sweep_file).stem().string(), point;
  int jobs = default_sweep_jobs();
  bool slurm = false, local_only = false;
  SlurmOptions slurm_options;
  for (int i = 3; i < argc; ++i) {
    std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--out" && has_value) {
      out_dir = argv[++i];
    } else if (arg == "--jobs" && has_value) {
      std::string n = argv[++i];
      if (n.empty() || n.size() > 6 || n.find_first_not_of("0123456789") != std::string::npos || std::stoi(n) < 1) {
        std::cerr << "cosim: --jobs takes a positive integer, not '" << n << "'\n";
        return 2;
      }
      jobs = std::stoi(n);
      local_only = true;
    } else if (arg == "--point" && has_value) {
      point = argv[++i];
      local_only = true;
    } else if (arg == "--slurm") {
      slurm = true;
    } else if (arg == "--partition" && has_value) {
      slurm_options.partition = argv[++i];
    } else if (arg == "--time" && has_value) {
      slurm_options.time_limit = argv[++i];
    } else if (arg == "--sbatch-arg" && has_value) {
      slurm_options.sbatch_args.emplace_back(argv[++i]);
    } else {
      std::cerr << "cosim: unknown or incomplete argument '" << arg << "'\n";
      usage();
      return 2;
    }
  }
  const bool slurm_keys =
      !slurm_options.partition.empty() || !slurm_options.time_limit.empty() || !slurm_options.sbatch_args.empty();
  if ((slurm && local_only) || (!slurm && slurm_keys)) {
    std::cerr << "cosim: --partition, --time and --sbatch-arg go with --slurm; --jobs and --point without it\n";
    return 2;
  }
  SweepPlan plan;
  try {
    plan = read_sweep(Config::load(sweep_file), sweep_file);
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << sweep_file << ": " << e.what() << "\n";
    return 2;
  }
  try {
    if (slurm) return submit_sweep_to_slurm(plan, out_dir, slurm_options);
    return run_sweep(plan, out_dir, point.empty() ? jobs : 1, point);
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
int restart_main(int argc, char** argv) {
  const std::string run_dir = argv[2];
  std::vector<std::string> overrides;
  for (int i = 3; i < argc; ++i) {
    std::string arg = argv[i];
    if ((arg == "--t-end" || arg == "--set") && i + 1 < argc) {
      std::string value = argv[++i];
      const std::string key = "run.t_end_s=";
      if (arg == "--set" && value.rfind(key, 0) != 0) {
        std::cerr << "cosim: restart: --set " << value
                  << " is refused: a restart continues the run's own case, whose only value that may change is "
                     "its end, run.t_end_s (--t-end T)\n";
        return 2;
      }
      overrides.push_back(arg == "--set" ? value : key + value);
    } else {
      std::cerr << "cosim: unknown or incomplete argument '" << arg << "'\n";
      usage();
      return 2;
    }
  }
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

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "sweep") return sweep_main(argc, argv);
  if (argc >= 3 && std::string(argv[1]) == "restart") return restart_main(argc, argv);
  if (argc < 3 || (std::string(argv[1]) != "run" && std::string(argv[1]) != "validate")) {
    usage();
    return 2;
  }
  const std::string command = argv[1], case_file = argv[2];
  std::string out_dir;
  bool overwrite = false;
  std::vector<std::string> overrides;
  for (int i = 3; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc && command == "run") out_dir = argv[++i];
    else if (arg == "--set" && i + 1 < argc)
      overrides.emplace_back(argv[++i]);
    else if (arg == "--overwrite" && command == "run")
      overwrite = true;
    else {
      std::cerr << "cosim: unknown or incomplete argument '" << arg << "'\n";
      usage();
      return 2;
    }
  }
  install_interrupt_handlers();
  try {
    return check_and_launch(Config::load(case_file, overrides), case_file, out_dir, overwrite, command == "validate",
                            false, "", overrides.empty() ? case_file : case_file + " with --set");
  } catch (const ConfigError& e) {
    std::cerr << "cosim: " << case_file << ": " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "cosim: " << e.what() << "\n";
  }
  return 2;
}
