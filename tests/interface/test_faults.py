"""Faults: each is a clear error and a non-zero exit, never a crash or a hang.

Real processes through cosim: a peer killed mid-run, a peer that never
answers, wrong version, wrong token, wrong interface size, wrong step index,
truncated frames, NaN in an array, a crashing peer, Ctrl-C; and what was
recorded up to the failure stays readable.
"""
import os
import signal
import subprocess
import time
import unittest

import h5py

import harness

FAULT_PEER = os.path.join(harness.HERE, "fault_peer.py")


def fault_case(mode, timeout=2.0):
    return {
        "run": {"t_end_s": 1.0, "dt_max_s": 0.01},
        "coupling": {"timeout_s": timeout, "handshake_timeout_s": timeout},
        "fluid": {"executable": "prescribed-pressure", "law": "uniform", "dp_pa": 1.0},
        "structure": {"executable": FAULT_PEER, "mode": mode},
    }


def long_case(timeout=3.0):
    case = harness.oscillator_case(1e-6, t_end=50.0)
    case["coupling"]["timeout_s"] = timeout
    case["run"]["flush_every"] = 20
    return case


class PeerFaults(unittest.TestCase):
    def expect_failure(self, mode, code, who="fluid"):
        start = time.time()
        run = harness.run_case(self, fault_case(mode), timeout=30)
        elapsed = time.time() - start
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        self.assertIn(code, run.stderr)
        self.assertIn("the %s" % who, run.stderr)
        self.assertLess(elapsed, 10.0)
        return run

    def test_wrong_version_is_refused_at_the_handshake(self):
        run = self.expect_failure("version", "VERSION_MISMATCH")
        self.assertIn("REJECT", run.log("structure"))

    def test_wrong_token_is_refused(self):
        run = self.expect_failure("token", "BAD_TOKEN")
        self.assertIn("BAD_TOKEN", run.log("structure"))

    def test_wrong_interface_size(self):
        self.expect_failure("size", "SIZE_MISMATCH")

    def test_wrong_step_index(self):
        self.expect_failure("step", "STEP_MISMATCH")

    def test_truncated_frame(self):
        run = self.expect_failure("truncated", "BAD_MESSAGE")
        self.assertIn("array 'x' has 37 bytes", run.stderr)

    def test_nan_in_an_array(self):
        run = self.expect_failure("nan", "NON_FINITE")
        self.assertIn("array 'v' element 0 is not finite", run.stderr)

    def test_peer_that_never_says_hello(self):
        run = self.expect_failure("silent", "TIMEOUT")
        self.assertIn("no HELLO", run.stderr)

    def test_peer_that_stops_answering(self):
        run = self.expect_failure("silent_running", "TIMEOUT")
        self.assertIn("no STATE of step 1", run.stderr)

    def test_crashing_peer(self):
        run = harness.run_case(self, fault_case("crash"), timeout=30)
        self.assertEqual(run.returncode, 1)
        self.assertIn("the structure (fault_peer.py) failed, exit status 3", run.stderr)


class KilledPeer(unittest.TestCase):
    def kill_and_watch(self, victim):
        timeout = 3.0
        proc, run_dir = harness.start_case(self, long_case(timeout))
        pids = harness.wait_for_processes(run_dir)
        time.sleep(1.0)  # let it run and flush some records
        killed_at = time.time()
        os.kill(pids[victim]["pid"], signal.SIGKILL)
        out, err = proc.communicate(timeout=timeout + 10)
        elapsed = time.time() - killed_at
        survivor = "fluid" if victim == "structure" else "structure"
        self.assertEqual(proc.returncode, 1, err)
        self.assertIn("the %s (%s) failed, killed by signal 9" % (victim, pids[victim]["program"]), err)
        self.assertLess(elapsed, timeout + 1.0)
        for role in ("fluid", "structure"):
            self.assertFalse(harness.alive(pids[role]["pid"]), role + " left behind")
        with open(os.path.join(run_dir, survivor + ".log")) as log:
            self.assertIn("PEER_LOST", log.read())
        with h5py.File(os.path.join(run_dir, survivor + ".h5"), "r") as f:
            t = f["/time"][:]
            self.assertGreater(len(t), 100)
            self.assertTrue((t[1:] > t[:-1]).all())
        # The victim's file holds what it flushed before it died.
        with h5py.File(os.path.join(run_dir, victim + ".h5"), "r") as f:
            self.assertGreater(len(f["/time"]), 0)

    def test_structure_killed(self):
        self.kill_and_watch("structure")

    def test_fluid_killed(self):
        self.kill_and_watch("fluid")

    def test_interrupt_stops_both_and_keeps_records(self):
        proc, run_dir = harness.start_case(self, long_case())
        pids = harness.wait_for_processes(run_dir)
        time.sleep(1.0)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=15)
        self.assertEqual(proc.returncode, 130, out + err)
        self.assertIn("interrupted", out)
        for role in ("fluid", "structure"):
            self.assertFalse(harness.alive(pids[role]["pid"]), role + " left behind")
            with h5py.File(os.path.join(run_dir, role + ".h5"), "r") as f:
                self.assertGreater(len(f["/time"]), 100)


class CaseErrors(unittest.TestCase):
    def validate(self, case, *extra):
        d = harness.workdir(self)
        path = harness.write_case(d, case)
        return subprocess.run([harness.COSIM, "validate", path, *extra], capture_output=True, text=True, timeout=30)

    def test_misspelt_key_names_its_path(self):
        case = harness.oscillator_case(0.01)
        case["structure"]["shape"]["nodez"] = 5
        path = harness.write_case(harness.workdir(self), case)
        r = subprocess.run([harness.COSIM, "validate", path], capture_output=True, text=True, timeout=30)
        self.assertEqual(r.returncode, 2)
        self.assertIn("structure.shape.nodez: unknown key", r.stderr)
        # The participant names the user's file, not the launcher's resolved copy of it.
        self.assertIn("case file " + path + ": structure.shape.nodez", r.stderr)
        self.assertNotIn("/case.json:", r.stderr.replace(path + ":", ""))

    def test_out_of_range_and_wrong_type(self):
        case = harness.oscillator_case(0.01)
        case["run"]["dt_max_s"] = -1
        r = self.validate(case)
        self.assertEqual(r.returncode, 2)
        self.assertIn("run.dt_max_s: value -1 is out of range", r.stderr)
        r = self.validate(harness.oscillator_case(0.01), "--set", "structure.mass_kg=heavy")
        self.assertEqual(r.returncode, 2)
        self.assertIn("structure.mass_kg: expected a number, got string", r.stderr)

    def test_override_is_validated_and_kept(self):
        r = self.validate(harness.oscillator_case(0.01), "--set", "fluid.law=bogus")
        self.assertEqual(r.returncode, 2)
        self.assertIn("fluid.law: 'bogus' is not one of", r.stderr)
        run = harness.run_case(self, harness.oscillator_case(0.01), ["--set", "run.t_end_s=0.5"])
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertAlmostEqual(run.read("fluid", "/time")[-1], 0.5, places=12)
        import json
        with open(os.path.join(run.dir, "case.json")) as f:
            self.assertEqual(json.load(f)["run"]["t_end_s"], 0.5)

    def test_unknown_executable(self):
        case = harness.oscillator_case(0.01)
        case["fluid"]["executable"] = "no-such-solver"
        r = self.validate(case)
        self.assertEqual(r.returncode, 2)
        self.assertIn("fluid.executable: 'no-such-solver' is not an executable", r.stderr)


if __name__ == "__main__":
    unittest.main()
