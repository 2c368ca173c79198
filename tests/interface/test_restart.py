"""Restart from a checkpoint (docs/restart.md): `cosim restart RUN_DIR`.

The coupled C-9 drop (fluid and structure, implicit IQN-ILS coupling) run to
0.3 s with a checkpoint at 0.15 s, the structure (and in a second run the
fluid) killed with SIGKILL at t = 0.2 s, restarted: every dataset and
attribute of both HDF5 files is bit for bit the uninterrupted run's, and
scripts/summarize reads the restarted run as one; so is the explicitly coupled
C-9 free fall, killed and restarted, and the C-9 on the second-order time scheme
(its level n-1 in the fluid's state). On the stub oscillator: a torn checkpoint is skipped
for the complete one before it, a finished run is extended with --t-end, and
a checkpoint of another case, protocol version or build, and --set of any key
but run.t_end_s, are refused naming what differs.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import h5py
import numpy as np

import harness

C9_CASE = os.path.join(harness.ROOT, "configs", "c9_half_scale.json")
# Differ between two runs of the same case, and only these (docs/OUTPUT.md).
WALL_CLOCK = {"wall_solver_s", "wall_coupling_s", "wall_other_s", "wall_total_s"}


def h5_contents(path):
    """Every dataset (bytes, dtype, shape) and every attribute of an HDF5 file, by path."""
    out = {}
    with h5py.File(path, "r") as f:
        def attributes(name, obj):
            for key, value in obj.attrs.items():
                if key not in WALL_CLOCK:
                    out["%s@%s" % (name, key)] = np.asarray(value).tobytes()
        attributes("/", f)

        def visit(name, obj):
            attributes(name, obj)
            if isinstance(obj, h5py.Dataset):
                data = np.asarray(obj[()])
                out[name] = (data.dtype.str, data.shape, data.tobytes())
        f.visititems(visit)
    return out


def assert_same_records(test, expected_dir, actual_dir, roles=("fluid", "structure")):
    """Bit for bit: the same datasets and attributes with the same bytes. Returns the count compared."""
    compared = 0
    for role in roles:
        expected = h5_contents(os.path.join(expected_dir, role + ".h5"))
        actual = h5_contents(os.path.join(actual_dir, role + ".h5"))
        test.assertEqual(sorted(expected), sorted(actual), role + ".h5: other datasets or attributes")
        different = [name for name in expected if expected[name] != actual[name]]
        test.assertEqual(different, [], role + ".h5: not bit-identical")
        compared += len(expected)
    return compared


def checkpoint_steps(run_dir, complete=True):
    d = os.path.join(run_dir, "checkpoints")
    if not os.path.isdir(d):
        return []
    steps = []
    for name in sorted(os.listdir(d)):
        if not complete or os.path.exists(os.path.join(d, name, "manifest.json")):
            steps.append(int(name[len("step-"):]))
    return steps


def cosim(*args, timeout=120):
    return subprocess.run([harness.COSIM, *args], capture_output=True, text=True, timeout=timeout)


def kill_after_checkpoints(test, run_args, broken, victim, checkpoints):
    """Runs `cosim run RUN_ARGS --out BROKEN`, kills `victim` once `checkpoints` are complete, restarts."""
    proc = subprocess.Popen([harness.COSIM, "run", *run_args, "--out", broken], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    test.addCleanup(lambda: proc.poll() is None and proc.kill())
    pids = harness.wait_for_processes(broken)
    deadline = time.time() + 60
    while len(checkpoint_steps(broken)) < checkpoints and proc.poll() is None and time.time() < deadline:
        time.sleep(0.002)
    os.kill(pids[victim]["pid"], signal.SIGKILL)
    proc.wait(timeout=30)
    if proc.returncode == 0:
        test.skipTest("the run finished before it could be killed")
    again = cosim("restart", broken)
    test.assertEqual(again.returncode, 0, again.stdout + again.stderr)


def stub_case(t_end=1.0, every=0.25, stiffness=10.0, dt=0.01):
    case = harness.oscillator_case(dt, t_end=t_end, stiffness=stiffness)
    case["run"]["checkpoint_every_s"] = every
    case["run"]["flush_every"] = 10
    return case


class RestartC9(unittest.TestCase):
    """The C-9 drop killed at about 0.2 s and restarted from its checkpoint at 0.15 s."""

    SETS = ["--set", "run.t_end_s=0.3", "--set", "run.checkpoint_every_s=0.15"]

    def run_killed(self, out, victim):
        proc = subprocess.Popen([harness.COSIM, "run", C9_CASE, "--out", out, *self.SETS], stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)
        self.addCleanup(lambda: proc.poll() is None and proc.kill())
        pids = harness.wait_for_processes(out, timeout=60)
        # The fluid rewrites fluid.xdmf at every field snapshot (every 0.025 s of the case): its last time says
        # where the run is to within a snapshot.
        killed_at, deadline = None, time.time() + 300
        while proc.poll() is None and time.time() < deadline:
            try:
                with open(os.path.join(out, "fluid.xdmf")) as f:
                    times = [float(t) for t in re.findall(r'<Time Value="([^"]+)"', f.read())]
            except (OSError, ValueError):
                times = []
            if times and max(times) >= 0.2 - 1e-9 and checkpoint_steps(out):
                killed_at = max(times)
                os.kill(pids[victim]["pid"], signal.SIGKILL)
                break
            time.sleep(0.005)
        proc.communicate(timeout=120)
        self.assertIsNotNone(killed_at, "the run ended before it reached t = 0.2 s and could be killed")
        self.assertLess(killed_at, 0.3)
        self.assertEqual(proc.returncode, 1)
        return killed_at

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="cosim-test-")
        cls.whole = os.path.join(cls.dir, "whole")
        start = time.time()
        done = cosim("run", C9_CASE, "--out", cls.whole, *cls.SETS, timeout=600)
        assert done.returncode == 0, done.stdout + done.stderr
        cls.whole_wall = time.time() - start

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, True)

    def kill_and_restart(self, victim):
        broken = os.path.join(harness.workdir(self), "broken")
        killed_at = self.run_killed(broken, victim)
        kept = checkpoint_steps(broken)
        self.assertEqual(len(kept), 1, "one complete checkpoint, at 0.15 s")
        with open(os.path.join(broken, "checkpoints", "step-%08d" % kept[0], "manifest.json")) as f:
            manifest = json.load(f)
        self.assertGreaterEqual(manifest["t"], 0.15)
        self.assertLess(manifest["t"], 0.16)
        # The survivor flushed rows after the checkpoint: the restart cuts them.
        survivor = "fluid" if victim == "structure" else "structure"
        with h5py.File(os.path.join(broken, survivor + ".h5"), "r") as f:
            self.assertGreater(f["/step"][-1], manifest["step"])
        if victim == "structure":
            with h5py.File(os.path.join(broken, "fluid.h5"), "r") as f:
                self.assertIn("/fields/0007", f)  # t = 0.175 s, after the checkpoint

        start = time.time()
        again = cosim("restart", broken, timeout=600)
        restart_wall = time.time() - start
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("continuing from", again.stdout)
        compared = assert_same_records(self, self.whole, broken)
        print("\nC-9 to 0.3 s: %.1f s whole; %s killed at t = %.3f s; restart from t = %.4f s (step %d): %.1f s; "
              "%d datasets and attributes bit-identical" % (self.whole_wall, victim, killed_at, manifest["t"],
                                                            manifest["step"], restart_wall, compared))
        return broken

    def test_structure_killed_and_restarted_is_bit_identical(self):
        broken = self.kill_and_restart("structure")
        # One run to the tools that read it.
        summary = subprocess.run([os.path.join(harness.ROOT, "scripts", "summarize"), broken, "--json",
                                  os.path.join(broken, "summary.json")], capture_output=True, text=True, timeout=120)
        self.assertEqual(summary.returncode, 0, summary.stdout + summary.stderr)
        with open(os.path.join(broken, "summary.json")) as f:
            self.assertEqual(json.load(f)["fluid_steps"], 150)

    def test_fluid_killed_and_restarted_is_bit_identical(self):
        self.kill_and_restart("fluid")


class RestartC9Bdf2(RestartC9):
    """The same with the second-order time scheme, whose state holds a second time level (u, v, volumes,
    swept volumes and fluxes of level n-1, and its step): the structure killed, restarted, bit for bit."""

    SETS = RestartC9.SETS + ["--set", "fluid.time_scheme=bdf2", "--set", "fluid.pressure.nonorthogonal_correction=true"]
    test_fluid_killed_and_restarted_is_bit_identical = None  # one victim serves: the fluid's state is what differs


class RestartC9Turbulent(RestartC9):
    """The same with the Spalart-Allmaras model, whose nu~ is part of the flow's state and whose wall distance
    is computed afresh from the loaded grid: the fluid killed, restarted, bit for bit."""

    SETS = RestartC9.SETS + ["--set", "fluid.turbulence=spalart_allmaras"]
    test_structure_killed_and_restarted_is_bit_identical = None  # one victim serves: the fluid's state is what differs


class RestartC9LinearLoads(RestartC9):
    """The same with the loads linear in time over each window: the next window's start loads (the scheme's
    load_interpolation/) are part of the checkpoint. At CFL 2, where the case runs stably with them."""

    SETS = RestartC9.SETS + ["--set", "coupling.implicit.load_interpolation=linear", "--set", "fluid.cfl=2"]
    test_fluid_killed_and_restarted_is_bit_identical = None  # the structure side holds the start loads

    def test_structure_killed_and_restarted_is_bit_identical(self):
        self.kill_and_restart("structure")


class RestartExplicitStructure(unittest.TestCase):
    """The C-9 structure in free fall, explicit coupling: CVODE restarts at each checkpoint, in both runs."""

    def test_killed_free_fall_restarted_is_bit_identical(self):
        case = os.path.join(harness.ROOT, "configs", "c9_free_fall.json")
        sets = ["--set", "run.t_end_s=0.2", "--set", "run.checkpoint_every_s=0.05"]
        d = harness.workdir(self)
        whole, broken = os.path.join(d, "whole"), os.path.join(d, "broken")
        done = cosim("run", case, "--out", whole, *sets)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        kill_after_checkpoints(self, [case, *sets], broken, "structure", 2)
        assert_same_records(self, whole, broken)


class RestartStubs(unittest.TestCase):
    """The rigid disk on a pressure spring (rigid-canopy, prescribed-pressure), 100 steps."""

    def finished_run(self, case=None, name="run"):
        d = harness.workdir(self)
        path = harness.write_case(d, case or stub_case())
        out = os.path.join(d, name)
        done = cosim("run", path, "--out", out)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        return out

    def copy(self, run_dir):
        d = harness.workdir(self)
        target = os.path.join(d, "copy")
        shutil.copytree(run_dir, target)
        return target

    def test_torn_checkpoint_is_skipped_for_the_complete_one_before_it(self):
        whole = self.finished_run()
        self.assertEqual(len(checkpoint_steps(whole)), 2, "the two newest complete checkpoints are kept")
        torn = self.copy(whole)
        older, newest = checkpoint_steps(torn)
        # A crash while the newest was written: its manifest (written last) is missing.
        os.remove(os.path.join(torn, "checkpoints", "step-%08d" % newest, "manifest.json"))
        # And one begun later still, with only the fluid's part.
        later = os.path.join(torn, "checkpoints", "step-%08d" % (newest + 50))
        os.makedirs(later)
        shutil.copy(os.path.join(torn, "checkpoints", "step-%08d" % newest, "fluid.state"), later)
        again = cosim("restart", torn)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("step-%08d" % older, again.stdout)
        self.assertFalse(os.path.exists(later), "a torn checkpoint after the one continued is removed")
        assert_same_records(self, whole, torn)

    def test_t_end_extends_a_finished_run(self):
        run = self.finished_run()
        with h5py.File(os.path.join(run, "structure.h5")) as f:
            before = {k: np.array(f[k]) for k in ("/time", "/step", "/interface/payload_velocity")}
        refused = cosim("restart", run)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("the run is finished at t = 1", refused.stderr)
        again = cosim("restart", run, "--t-end", "1.5")
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        with open(os.path.join(run, "case.json")) as f:
            self.assertEqual(json.load(f)["run"]["t_end_s"], 1.5)
        for role in ("fluid", "structure"):
            t = harness.Run(run, again).read(role, "/time")
            step = harness.Run(run, again).read(role, "/step")
            self.assertAlmostEqual(t[-1], 1.5, places=12)
            np.testing.assert_array_equal(step, np.arange(len(step)))  # one row a step, none twice
        after = harness.Run(run, again)
        n = len(before["/time"]) - 1  # the last row of the first run had dt = 0: it is the extension's first
        for k, v in before.items():
            np.testing.assert_array_equal(after.read("structure", k)[:n], v[:n])
        # The motion goes on: the exact oscillator x'' = -(k pi / m) x, to its first-order scheme's accuracy.
        v = after.read("structure", "/interface/payload_velocity")
        omega = np.sqrt(10.0 * np.pi / 2.0)
        self.assertAlmostEqual(v[-1], 0.5 * np.cos(omega * 1.5), delta=0.05)

    def test_set_is_refused_except_the_end_time(self):
        run = self.finished_run()
        refused = cosim("restart", run, "--set", "fluid.stiffness_pa_per_m=20")
        self.assertEqual(refused.returncode, 2)
        self.assertIn("--set fluid.stiffness_pa_per_m=20 is refused", refused.stderr)
        self.assertIn("run.t_end_s", refused.stderr)
        accepted = cosim("restart", run, "--set", "run.t_end_s=1.2")
        self.assertEqual(accepted.returncode, 0, accepted.stdout + accepted.stderr)
        self.assertAlmostEqual(harness.Run(run, accepted).read("fluid", "/time")[-1], 1.2, places=12)

    def test_checkpoint_of_another_case_is_refused(self):
        first = self.finished_run(stub_case(t_end=1.0))
        other = self.finished_run(stub_case(t_end=1.0, stiffness=20.0), name="other")
        shutil.rmtree(os.path.join(other, "checkpoints"))
        shutil.copytree(os.path.join(first, "checkpoints"), os.path.join(other, "checkpoints"))
        refused = cosim("restart", other, "--t-end", "2")
        self.assertEqual(refused.returncode, 2)
        self.assertIn("cannot continue this run", refused.stderr)
        self.assertIn("case:", refused.stderr)
        self.assertIn("a key other than run.t_end_s", refused.stderr)

    def edit_manifest(self, run, role, key, value):
        newest = checkpoint_steps(run)[-1]
        path = os.path.join(run, "checkpoints", "step-%08d" % newest, "manifest.json")
        with open(path) as f:
            manifest = json.load(f)
        manifest["parts"][role][key] = value
        with open(path, "w") as f:
            json.dump(manifest, f)

    def test_checkpoint_of_another_protocol_version_is_refused(self):
        run = self.finished_run()
        self.edit_manifest(run, "fluid", "protocol_version", 99)
        refused = cosim("restart", run, "--t-end", "2")
        self.assertEqual(refused.returncode, 2)
        self.assertIn("the fluid's part: protocol version: 99 in the checkpoint, 2 of this build", refused.stderr)

    def test_checkpoint_of_another_build_is_refused(self):
        run = self.finished_run()
        self.edit_manifest(run, "structure", "build", "fnv64:0000000000000000")
        refused = cosim("restart", run, "--t-end", "2")
        self.assertEqual(refused.returncode, 2)
        self.assertIn("the structure's part: build", refused.stderr)
        self.assertIn("fnv64:0000000000000000", refused.stderr)

    def test_participant_refuses_a_part_of_another_case(self):
        # Started by hand, not through cosim restart: the participant checks its part itself.
        first = self.finished_run(stub_case())
        newest = os.path.join(first, "checkpoints", "step-%08d" % checkpoint_steps(first)[-1])
        other = harness.write_case(harness.workdir(self), stub_case(t_end=2.0, stiffness=20.0))
        env = dict(os.environ, COSIM_RUN_TOKEN="0" * 32)
        p = subprocess.run([os.path.join(harness.BIN, "rigid-canopy"), "--case", other, "--endpoint",
                            "ipc:///tmp/cosim-restart-test-none", "--out", first, "--restart", newest],
                           capture_output=True, text=True, timeout=30, env=env)
        self.assertEqual(p.returncode, 2)
        self.assertIn("cannot continue this run: case:", p.stderr)

    def test_bad_interval_and_a_solver_that_cannot_save_are_errors(self):
        path = harness.write_case(harness.workdir(self), stub_case(every=-1.0))
        bad = cosim("validate", path)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("run.checkpoint_every_s", bad.stderr)
        case = stub_case()
        case["structure"] = {"executable": "prescribed-shape", "law": "inflating_cap", "length_m": 2.0, "nodes": 5,
                             "half_angle_start_deg": 10, "half_angle_end_deg": 80, "ramp_start_s": 0,
                             "ramp_end_s": 0.2}
        run = harness.run_case(self, case, timeout=60)
        self.assertEqual(run.returncode, 1)
        self.assertIn("this structure solver cannot save its state", run.stderr)

    def test_killed_stub_run_restarted_is_bit_identical(self):
        case = stub_case(t_end=3.0, every=0.5, dt=0.001)
        whole = self.finished_run(case)
        d = harness.workdir(self)
        path = harness.write_case(d, case)
        broken = os.path.join(d, "broken")
        kill_after_checkpoints(self, [path], broken, "fluid", 1)
        assert_same_records(self, whole, broken)


if __name__ == "__main__":
    unittest.main()
