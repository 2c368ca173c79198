"""The programs' command lines (CLI11, common/include/cosim/common/command_line.hpp).

Every program answers --help with its options (exit 0), and a bad, missing or
unknown option is named on stderr with exit status 2, the status of a bad case;
the documented spellings (README.md, docs/*.md) are accepted.
"""
import json
import os
import subprocess
import unittest

from harness import BIN, COSIM, ROOT, workdir


def run(*argv, env=None):
    return subprocess.run(list(argv), capture_output=True, text=True, timeout=60, env=env)


def exe(name):
    return os.path.join(BIN, name)


STUB_CASE = os.path.join(ROOT, "configs", "demo_stubs.json")


class CosimCommandLine(unittest.TestCase):
    def test_help_lists_the_commands_and_their_options(self):
        top = run(COSIM, "--help")
        self.assertEqual(top.returncode, 0, top.stderr)
        for command in ("run", "validate", "restart", "sweep"):
            self.assertIn(command, top.stdout)
        for command, options in (("run", ["--out", "--overwrite", "--set", "PATH=VALUE"]),
                                 ("validate", ["--set"]),
                                 ("restart", ["--t-end", "[s]", "--set"]),
                                 ("sweep", ["--out", "--jobs", "--point", "--slurm", "--partition", "--time",
                                            "--sbatch-arg", "--collect"])):
            h = run(COSIM, command, "--help")
            self.assertEqual(h.returncode, 0, command + ": " + h.stderr)
            for o in options:
                self.assertIn(o, h.stdout, command)

    def test_bad_usage_names_the_option_and_exits_2(self):
        d = workdir(self)
        sweep = os.path.join(d, "sweep.json")
        with open(sweep, "w") as f:
            json.dump({"base_case": STUB_CASE, "parameters": [{"path": "run.t_end_s", "values": [0.1]}]}, f)
        for argv, named in ((["run"], "CASE.json"),
                            (["run", STUB_CASE, "--bogus"], "--bogus"),
                            (["run", STUB_CASE, "--out"], "--out"),
                            (["run", STUB_CASE, "--set"], "--set"),
                            (["run", STUB_CASE, "--set", "run.t_end_s=1", "fluid.x=2"], "fluid.x=2"),
                            (["validate", STUB_CASE, "--out", d], "--out"),
                            (["validate", STUB_CASE, "--overwrite"], "--overwrite"),
                            (["restart"], "RUN_DIR"),
                            (["restart", d, "--t-end"], "--t-end"),
                            (["sweep", sweep, "--jobs", "0"], "--jobs"),
                            (["sweep", sweep, "--jobs", "two"], "--jobs"),
                            (["sweep", sweep, "--partition", "x"], "--slurm"),
                            (["sweep", sweep, "--slurm", "--point", "p000"], "--slurm"),
                            (["sweep", sweep, "--collect", d], "--collect"),
                            (["sweep"], "SWEEP.json"),
                            (["bogus", STUB_CASE], "bogus"),
                            ([], "a command is required")):
            r = run(COSIM, *argv)
            self.assertEqual(r.returncode, 2, argv)
            self.assertIn(named, r.stderr, argv)
            self.assertIn("cosim: ", r.stderr, argv)
            self.assertFalse(os.path.exists(os.path.join(d, "fluid.h5")))

    def test_documented_spellings_are_accepted(self):
        r = run(COSIM, "validate", STUB_CASE, "--set", "run.t_end_s=0.5", "--set", "fluid.cfl=0.4")
        # the stub fluid has no cfl: the case's own error (exit 2, naming the path), not a usage error
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("fluid.cfl", r.stderr)
        self.assertNotIn("--help", r.stderr)
        r = run(COSIM, "validate", STUB_CASE, "--set", "run.t_end_s=0.5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("is valid", r.stdout)


class ParticipantCommandLine(unittest.TestCase):
    def test_help_and_bad_usage(self):
        for program in ("structure", "fluid", "rigid-canopy", "prescribed-pressure"):
            h = run(exe(program), "--help")
            self.assertEqual(h.returncode, 0, program + ": " + h.stderr)
            for o in ("--case", "--endpoint", "--out", "--restart", "--set", "--validate"):
                self.assertIn(o, h.stdout, program)
            for argv, named in (([], "--case"),
                                (["--case", STUB_CASE], "--endpoint"),
                                (["--case", STUB_CASE, "--validate", "--bogus"], "--bogus"),
                                (["--case"], "--case")):
                r = run(exe(program), *argv)
                self.assertEqual(r.returncode, 2, (program, argv))
                self.assertIn(named, r.stderr, (program, argv))

    def test_validate_reports_the_air(self):
        r = run(exe("rigid-canopy"), "--case", STUB_CASE, "--validate", "--set", "run.t_end_s=0.5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("cosim-air-used:", r.stdout)


class ToolCommandLine(unittest.TestCase):
    def test_cgrid_and_sphere_wake(self):
        for program, argv, named in (("cgrid", [], "SHAPES.h5"),
                                     ("cgrid", [os.path.join(ROOT, "configs", "shapes", "c9_inflation.h5")], "--out"),
                                     ("sphere_wake", ["fluid.h5", "1"], "DIAMETER_M"),
                                     ("sphere_wake", ["fluid.h5", "1", "2", "--check-cd", "1.0"], "--check-cd"),
                                     ("sphere_wake", ["fluid.h5", "fast", "2"], "BODY_SPEED_M_S")):
            r = run(exe(program), *argv)
            self.assertEqual(r.returncode, 2, (program, argv))
            self.assertIn(named, r.stderr, (program, argv))
        for program in ("cgrid", "sphere_wake"):
            h = run(exe(program), "--help")
            self.assertEqual(h.returncode, 0, program)
            self.assertIn("--", h.stdout)


class BenchmarkCommandLine(unittest.TestCase):
    """The benchmark programs (README "Benchmarks") take their sizes as positionals, checked."""
    PROGRAMS = {"bench/coupling_latency": "ROUND_TRIPS", "bench/fluid_kernels_bench": "REPEATS",
                "bench/fluid_step_bench": "STEPS", "bench/grid_update_bench": "SHAPES_H5",
                "bench/structure_step_bench": "STEPS"}

    def test_help_names_the_positionals(self):
        for program, first in self.PROGRAMS.items():
            h = run(exe(program), "--help")
            self.assertEqual(h.returncode, 0, program + ": " + h.stderr)
            self.assertIn(first, h.stdout, program)

    def test_bad_values_are_named_before_any_work(self):
        for program, argv, named in (("bench/coupling_latency", ["10"], "ROUND_TRIPS"),
                                     ("bench/fluid_kernels_bench", ["many"], "REPEATS"),
                                     ("bench/fluid_kernels_bench", ["10", "0"], "THREADS"),
                                     ("bench/fluid_step_bench", ["10", "9"], "LEVELS"),
                                     ("bench/grid_update_bench", ["no-such.h5"], "SHAPES_H5"),
                                     ("bench/structure_step_bench", ["5"], "STEPS"),
                                     ("bench/structure_step_bench", ["300", "2"], "2")):
            r = run(exe(program), *argv)
            self.assertEqual(r.returncode, 2, (program, argv, r.stderr))
            self.assertIn(named, r.stderr, (program, argv))
            self.assertEqual(r.stdout, "", (program, argv))

    def test_a_file_that_is_not_a_shape_sequence_is_an_error(self):
        r = run(exe("bench/grid_update_bench"), os.path.join(ROOT, "README.md"))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("README.md", r.stderr)


if __name__ == "__main__":
    unittest.main()
