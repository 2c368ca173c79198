#include "cosim/coupler/participant_main.hpp"

#include "checkpoints.hpp"
#include "cosim/common/command_line.hpp"
#include "cosim/common/interrupt.hpp"
#include "cosim/common/log.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/coupling_engine.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/coupler/restart.hpp"
#include "cosim/coupler/run_status.hpp"
#include "wall_clock.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>

namespace cosim {
namespace {

struct Arguments {
  std::string case_file, endpoint, out_dir;
  std::string restart_dir;  // a checkpoint directory to continue from
  std::vector<std::string> overrides;
  bool validate = false;
};

// Returns -1 to go on, else the exit status (0 after --help, 2 for bad usage).
int parse_arguments(int argc, char** argv, const std::string& program, Arguments& a) {
  CLI::App app{"A participant of a co-simulation. Normally started by `cosim run`, which supplies the endpoint\n"
               "and the run token (environment variable COSIM_RUN_TOKEN).",
               program};
  app.add_option("--case", a.case_file, "the case file (docs/case-file.md)")->type_name("CASE.json")->required();
  app.add_option("--endpoint", a.endpoint, "the ZeroMQ endpoint of the coupling (proto/PROTOCOL.md)")
      ->type_name("ENDPOINT");
  app.add_option("--out", a.out_dir, "the run directory: the records go to RUN_DIR/ROLE.h5")->type_name("RUN_DIR");
  app.add_option("--restart", a.restart_dir, "go on from this checkpoint (docs/restart.md)")
      ->type_name("CHECKPOINT_DIR");
  app.add_option("--set", a.overrides, "override a value of the case by its JSON path (fluid.cfl=0.4)")
      ->type_name("PATH=VALUE")
      ->expected(1)
      ->take_all()
      ->allow_extra_args(false);
  app.add_flag("--validate", a.validate, "only check this participant's section of the case and report its air");
  if (const int status = parse_command_line(app, argc, argv); status >= 0) return status;
  if (!a.validate && (a.endpoint.empty() || a.out_dir.empty()))
    return bad_usage(app, "--endpoint and --out are required (or --validate)");
  return -1;
}

template <class Adapter, class Factory, class Run>
int participant_main(int argc, char** argv, const std::string& program, Role role, const Factory& make,
                     const Run& run_scheme) {
  const std::string role_name = to_string(role);
  log::set_prefix(role_name + ":" + program);
  Arguments args;
  if (const int status = parse_arguments(argc, argv, program, args); status >= 0) return status;
  install_interrupt_handlers();
  std::unique_ptr<Adapter> solver;
  RunSettings run;
  CouplingSettings coupling;
  Config root = Config::from_json(nlohmann::json::object());
  std::optional<ParticipantAir> air;
  try {
    root = Config::load(args.case_file, args.overrides);
    run = RunSettings::parse(root.section("run"));
    air.emplace(CaseAir::parse(root));
    coupling = CouplingSettings::parse(root.optional_section("coupling"), *air);
    Config section = root.section(role_name);
    std::string executable = section.string("executable");
    solver = make(section, run, *air);
    section.check_unknown();
    root.optional_section("coupling").check_unknown();
    root.section("run").check_unknown();
  } catch (const std::exception& e) {
    // The launcher names the user's case file (it hands over a resolved copy).
    const char* shown = std::getenv("COSIM_CASE_NAME");
    log::error("case file " + (shown && *shown ? std::string(shown) : args.case_file) + ": " + e.what());
    return 2;
  }
  if (args.validate) {
    std::cout << ParticipantAir::report_prefix << air->report().dump() << std::endl;
    return 0;
  }

  const char* token = std::getenv("COSIM_RUN_TOKEN");
  if (!token || !*token) {
    log::error("no run token: COSIM_RUN_TOKEN is not set (participants are started by `cosim run`)");
    return 2;
  }
  ProgressReporter progress(role_name, run.t_end);
  RunStatus report;
  report.role = role_name;
  report.program = program;
  int status = 0;
  auto failed = [&](int exit_status, proto::ErrorCode code, const std::string& text, bool caused_by_peer) {
    status = exit_status;
    report.error_code = code;
    report.error_text = text;
    report.caused_by_peer = caused_by_peer;
  };
  RestartPlan restart{args.out_dir, RestartIdentity::of_this_process(role_name, program, root.document()), nullptr};
  std::optional<StateArchive> resume;
  if (!args.restart_dir.empty()) {
    // A part of another build, case or protocol version is refused before
    // anything is touched (cosim restart checks the same first).
    try {
      resume.emplace(StateArchive::load(checkpoint_part(args.restart_dir, role_name)));
      const std::string why = restart_mismatch(resume->header(), restart.identity);
      if (!why.empty())
        throw std::runtime_error("checkpoint " + args.restart_dir + " cannot continue this run: " + why);
      restart.resume = &*resume;
    } catch (const std::exception& e) {
      log::error(e.what());
      return 2;
    }
  }
  try {
    const std::string records = args.out_dir + "/" + role_name + ".h5";
    std::unique_ptr<Recorder> record_file =
        resume ? std::make_unique<Recorder>(records, run.flush_every, checkpoint_rows(*resume))
               : std::make_unique<Recorder>(records, run.flush_every);
    Recorder& recorder = *record_file;
    recorder.write_attribute("/", "case", root.document().dump());
    recorder.write_attribute("/", "program", program);
    air->record(recorder);
    ParticipantOptions options;
    options.role = role;
    options.endpoint = args.endpoint;
    options.token = token;
    options.name = program;
    options.timeout = coupling.timeout;
    options.handshake_timeout = coupling.handshake_timeout;
    options.spin_wait = role == Role::Fluid ? coupling.spin_wait_fluid : coupling.spin_wait_structure;
    curve_keys_from_environment(options);
    Participant link(options);
    try {
      const auto started = WallClock::Clock::now();
      report.summary = run_scheme(EngineContext{link, run, coupling, recorder, progress, &restart}, *solver);
      report.wall_total = WallClock::seconds_since(started);
      report.scheme = coupling.scheme;
      report.values = solver->final_values();
      log::info("done: " + report.summary_line());
      write_timing_attributes(recorder, report);
      solver->finish();
    } catch (const CouplingError& e) {
      if (!e.from_peer()) link.send_error(e.code(), e.text());
      // A cause or the consequence of the peer's failure (the launcher reads it
      // from the status): its ERROR, its lost connection, or its silence.
      bool consequence =
          e.from_peer() || e.code() == proto::ErrorCode::PeerLost || e.code() == proto::ErrorCode::Timeout;
      log::error(std::string(consequence ? "caused by the peer: " : "") + e.what());
      failed(e.code() == proto::ErrorCode::Interrupted ? 130 : 1, e.code(), e.text(), consequence);
      solver->finish();
    } catch (const std::exception& e) {
      link.send_error(proto::ErrorCode::SolverFailure, e.what());
      log::error(std::string("solver failure: ") + e.what());
      failed(1, proto::ErrorCode::SolverFailure, e.what(), false);
      solver->finish();
    }
    // What was computed is on disk before the link closes: the launcher may
    // end this process (SIGKILL) while the link lingers.
    try {
      recorder.flush();
    } catch (const std::exception& e) {
      log::error(e.what());
    }
  } catch (const CouplingError& e) {
    log::error(e.what());
    failed(1, e.code(), e.text(), false);
  } catch (const std::exception& e) {
    log::error(e.what());
    failed(1, proto::ErrorCode::SolverFailure, e.what(), false);
  }
  report.exit_status = status;
  report.outcome = status == 0 ? Outcome::Done : status == 130 ? Outcome::Interrupted : Outcome::Failed;
  progress.final_status(report.to_json());
  if (status != 0) log::error("records written so far are in " + args.out_dir + "/" + role_name + ".h5");
  return status;
}

}  // namespace

int structure_main(int argc, char** argv, const std::string& program, const StructureFactory& make) {
  return participant_main<StructureAdapter>(argc, argv, program, Role::Structure, make,
                                            [](const EngineContext& c, StructureAdapter& solver) {
                                              solver.start(c.recorder);
                                              return run_structure_side(c, solver);
                                            });
}

int fluid_main(int argc, char** argv, const std::string& program, const FluidFactory& make) {
  return participant_main<FluidAdapter>(
      argc, argv, program, Role::Fluid, make,
      [](const EngineContext& c, FluidAdapter& solver) { return run_fluid_side(c, solver); });
}

}  // namespace cosim
