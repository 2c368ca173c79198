"""Misuse by a careless user or an attacker: each is a clear error naming what
was wrong and a non-zero exit, or no effect at all, and nothing already
computed is lost.

Real processes through cosim: strangers connecting to the fluid's endpoint,
participants killed before their first flush, a frozen peer, run and coupling
ranges, case-file syntax, hostile messages, unsafe output directories.
"""
import json
import os
import signal
import socket
import subprocess
import time
import unittest

import h5py
import numpy as np
import zmq

import harness

CONFIGS = os.path.join(harness.ROOT, "configs")


def demo_case(t_end, transport="ipc"):
    with open(os.path.join(CONFIGS, "demo_stubs.json")) as f:
        case = json.load(f)
    case["run"]["t_end_s"] = t_end
    case["coupling"]["transport"] = transport
    case["coupling"]["timeout_s"] = 10
    return case


def datasets(path):
    """Every dataset of an HDF5 file, by name."""
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, np.array(obj)) if isinstance(obj, h5py.Dataset) else None)
    return out


def assert_bit_identical(test, run_dir, reference_dir):
    for role in ("fluid", "structure"):
        got = datasets(os.path.join(run_dir, role + ".h5"))
        want = datasets(os.path.join(reference_dir, role + ".h5"))
        test.assertEqual(sorted(got), sorted(want), role)
        for name in want:
            test.assertEqual(got[name].shape, want[name].shape, role + " " + name)
            test.assertTrue(np.array_equal(got[name].view(np.uint8), want[name].view(np.uint8)), role + " " + name)


def connect_when_bound(s, address, timeout=10.0):
    deadline = time.time() + timeout
    while True:
        try:
            return s.connect(address)
        except (FileNotFoundError, ConnectionRefusedError):
            if time.time() > deadline:
                raise
            time.sleep(0.02)


def wait_for_rows(path, rows=1, timeout=20.0):
    """Waits until the HDF5 file a running participant writes shows `rows` records."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            with h5py.File(path, "r", locking=False) as f:
                if "time" in f and len(f["time"]) >= rows:
                    return
        except (OSError, KeyError, RuntimeError):
            # Read while the writer is between flushes (no SWMR): the metadata on disk can be half-written,
            # which h5py reports as OSError or RuntimeError ("addr overflow"). Try again.
            pass
        time.sleep(0.02)
    raise AssertionError("%s shows no %d records within %g s" % (path, rows, timeout))


def stranger(context, endpoint, token, count, curve_keys=None):
    """A ZeroMQ PAIR client of its own (with CURVE keys (server, public, secret)
    when given) that sends a HELLO."""
    s = context.socket(zmq.PAIR)
    s.setsockopt(zmq.LINGER, 0)
    if curve_keys:
        s.curve_serverkey, s.curve_publickey, s.curve_secretkey = curve_keys
    s.connect(endpoint)
    s.send(json.dumps({"type": "HELLO", "version": 1, "role": "structure", "name": "stranger", "token": token,
                       "count": count}).encode(), zmq.NOBLOCK)
    return s


def pause(pid, seconds):
    """Stops a process for `seconds`: its peer waits longer than its 100 ms slices."""
    os.kill(pid, signal.SIGSTOP)
    time.sleep(seconds)
    os.kill(pid, signal.SIGCONT)


def finish_bit_identical(test, proc, run_dir, reference_dir):
    out, err = proc.communicate(timeout=120)
    test.assertEqual(proc.returncode, 0, out + err)
    test.assertIn("results in", out)
    assert_bit_identical(test, run_dir, reference_dir)
    return out


class StrangerConnections(unittest.TestCase):
    """Only the peer's own connection is the peer: anyone else who connects to
    the fluid's endpoint, sends bytes or hangs up leaves the run bit-identical."""

    T_END = 12.0  # a few seconds of wall time

    @classmethod
    def setUpClass(cls):
        cls.reference = harness.run_case(unittest.TestCase(), demo_case(cls.T_END), timeout=120)

    def disturb(self, transport):
        self.assertEqual(self.reference.returncode, 0, self.reference.stderr)
        proc, run_dir = harness.start_case(self, demo_case(self.T_END, transport))
        pids = harness.wait_for_processes(run_dir)
        endpoint = pids["endpoint"]
        wait_for_rows(os.path.join(run_dir, "structure.h5"))  # the handshake is done and the run under way
        if transport == "tcp":
            host, port = endpoint[len("tcp://"):].rsplit(":", 1)
            address, family = (host, int(port)), socket.AF_INET
        else:
            address, family = endpoint[len("ipc://"):], socket.AF_UNIX
        for payload in (b"", b"\xff" * 64 + b"junk", b"\xff\x00\x00\x00\x00\x00\x00\x00\x01\x7f\x03\x00NULL"):
            s = socket.socket(family, socket.SOCK_STREAM)
            connect_when_bound(s, address)
            if payload:
                s.sendall(payload)
            time.sleep(0.05)
            s.close()
        # A ZeroMQ PAIR client of its own, with a forged HELLO.
        context = zmq.Context()
        s = stranger(context, endpoint, "forged", 5)
        time.sleep(0.1)
        s.close()
        context.term()
        pause(pids["structure"]["pid"], 0.5)
        finish_bit_identical(self, proc, run_dir, self.reference.dir)

    def test_strangers_on_tcp_leave_the_run_bit_identical(self):
        self.disturb("tcp")

    def test_strangers_on_ipc_leave_the_run_bit_identical(self):
        self.disturb("ipc")


class KilledBeforeFirstFlush(unittest.TestCase):
    """A participant killed at any step, even before its first block of
    records was due, leaves a file readable up to what it flushed."""

    def kill_early(self, victim, after_s):
        case = demo_case(30.0)
        case["run"]["flush_every"] = 1000000  # no block of records is due before the kill
        proc, run_dir = harness.start_case(self, case)
        pids = harness.wait_for_processes(run_dir)
        if after_s > 0:
            wait_for_rows(os.path.join(run_dir, victim + ".h5"))
        time.sleep(after_s)
        os.kill(pids[victim]["pid"], signal.SIGKILL)
        out, err = proc.communicate(timeout=30)
        self.assertEqual(proc.returncode, 1, out + err)
        rows = {}
        for role in ("fluid", "structure"):
            path = os.path.join(run_dir, role + ".h5")
            if not os.path.exists(path):  # killed before it created its file
                self.assertEqual(role, victim)
                continue
            with h5py.File(path, "r") as f:  # readable: raises otherwise
                rows[role] = len(f["/time"]) if "time" in f else 0
        return rows

    def test_structure_killed_mid_run(self):
        rows = self.kill_early("structure", 0.3)
        self.assertGreaterEqual(rows["structure"], 1)  # the first record is written at once
        self.assertGreaterEqual(rows["fluid"], rows["structure"])  # the survivor writes all it has

    def test_fluid_killed_mid_run(self):
        rows = self.kill_early("fluid", 0.3)
        self.assertGreaterEqual(rows["fluid"], 1)
        self.assertGreaterEqual(rows["structure"], rows["fluid"])

    def test_killed_at_the_handshake(self):
        for victim in ("fluid", "structure"):
            self.kill_early(victim, 0.0)


def long_oscillator(timeout):
    case = harness.oscillator_case(1e-5, t_end=100.0)
    case["coupling"]["timeout_s"] = timeout
    case["run"]["flush_every"] = 20
    return case


class FrozenPeer(unittest.TestCase):
    """A stopped (SIGSTOP) participant: the other times out, cosim names the
    frozen side and has cleared both within the timeout + 1 s."""

    TIMEOUT = 2.0

    def freeze(self, victim):
        proc, run_dir = harness.start_case(self, long_oscillator(self.TIMEOUT))
        pids = harness.wait_for_processes(run_dir)
        time.sleep(1.0)
        frozen_at = time.time()
        os.kill(pids[victim]["pid"], signal.SIGSTOP)
        out, err = proc.communicate(timeout=30)
        elapsed = time.time() - frozen_at
        survivor = "fluid" if victim == "structure" else "structure"
        self.assertEqual(proc.returncode, 1, out + err)
        self.assertIn("the %s (%s) stopped answering" % (victim, pids[victim]["program"]), err)
        self.assertIn("the %s timed out waiting for it" % survivor, err)
        self.assertLess(elapsed, self.TIMEOUT + 1.0, err)
        rows = {}
        for role in ("fluid", "structure"):
            self.assertFalse(harness.alive(pids[role]["pid"]), role + " left behind")
            with h5py.File(os.path.join(run_dir, role + ".h5"), "r") as f:
                rows[role] = len(f["/time"])
        # The frozen side, let run to act on SIGTERM, wrote all it had computed:
        # a record a step, so within one of the survivor's (not a block of 20 short).
        self.assertGreater(rows[survivor], 20)
        self.assertLessEqual(abs(rows[victim] - rows[survivor]), 1, rows)
        self.assertNotIn("SIGKILL", err)
        return elapsed

    def test_frozen_structure(self):
        self.freeze("structure")

    def test_frozen_fluid(self):
        self.freeze("fluid")


class Validation(unittest.TestCase):
    def validate(self, case, *extra, text=None):
        d = harness.workdir(self)
        if text is None:
            path = harness.write_case(d, case)
        else:
            path = os.path.join(d, "case.json")
            with open(path, "w") as f:
                f.write(text)
        start = time.time()
        r = subprocess.run([harness.COSIM, "validate", path, *extra], capture_output=True, text=True, timeout=30)
        self.assertLess(time.time() - start, 10.0)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        return r.stderr


class RunRanges(Validation):
    """Ranges of the run and coupling keys are checked at validation, naming the key."""

    def test_step_that_does_not_advance_time(self):
        err = self.validate(harness.oscillator_case(0.01), "--set", "run.t_start_s=1e9", "--set",
                            "run.t_end_s=1000000001", "--set", "run.dt_max_s=1e-9")
        self.assertIn("run.dt_max_s: value 1e-09 s does not advance the time", err)

    def test_step_count_limit(self):
        err = self.validate(harness.oscillator_case(0.01), "--set", "run.t_end_s=1000", "--set", "run.dt_max_s=2e-6")
        self.assertIn("run.dt_max_s: the run needs at least", err)
        self.assertIn("5e+08 steps, more than the limit 1e+08", err)

    def test_step_longer_than_the_run(self):
        err = self.validate(demo_case(3.0), "--set", "run.dt_max_s=1e300")
        self.assertIn("run.dt_max_s: value 1e+300 is longer than the run", err)

    def test_timeouts(self):
        err = self.validate(harness.oscillator_case(0.01), "--set", "coupling.timeout_s=2147484")
        self.assertIn("coupling.timeout_s: value 2147484 is out of range [0.001, 86400]", err)
        err = self.validate(harness.oscillator_case(0.01), "--set", "coupling.handshake_timeout_s=1e300")
        self.assertIn("coupling.handshake_timeout_s: value 1e+300 is out of range", err)


class CaseFileSyntax(Validation):
    """What the JSON parser finds is reported with the file, the line and the key."""

    BODY = ('{\n"run": {"t_end_s": 1.0,\n        "dt_max_s": %s},\n'
            '"fluid": {"executable": "prescribed-pressure", "law": "uniform", "dp_pa": 1.0},\n'
            '"structure": {"executable": "rigid-canopy", "shape": {"type": "cap", "length_m": 1.0, '
            '"half_angle_deg": 0, "nodes": 5}, "motion": "free", "mass_kg": 1.0}%s\n}\n')

    def test_number_too_large(self):
        err = self.validate(None, text=self.BODY % ("1e999", ""))
        self.assertIn("run.dt_max_s: ", err)
        self.assertIn("case.json line 3: number overflow parsing '1e999'", err)

    def test_number_too_large_in_an_override(self):
        err = self.validate(harness.oscillator_case(0.01), "--set", "run.dt_max_s=1e999")
        self.assertIn("run.dt_max_s: --set: '1e999' is not a finite binary64 number", err)

    def test_duplicate_key(self):
        err = self.validate(None, text=self.BODY % ('0.01, "t_end_s": 2.0', ""))
        self.assertIn("run.t_end_s: given twice in", err)
        self.assertIn("at lines 2 and 3", err)

    def test_duplicate_section(self):
        err = self.validate(None, text=self.BODY % ("0.01", ',\n"run": {"t_end_s": 5.0, "dt_max_s": 0.1}'))
        self.assertIn("run: given twice in", err)
        self.assertIn("at lines 2 and 6", err)

    def test_bad_host_and_endpoint(self):
        case = harness.oscillator_case(0.01, transport="tcp")
        err = self.validate(case, "--set", "coupling.host=localhost:5")
        self.assertIn("coupling.host: 'localhost:5' is not an IPv4 address", err)
        err = self.validate(case, "--set", "coupling.endpoint=tcp://127.0.0.1:99999")
        self.assertIn("coupling.endpoint: 'tcp://127.0.0.1:99999': port '99999' is not in [1, 65535]", err)
        err = self.validate(case, "--set", "coupling.endpoint=tcp://127.0.0.1")
        self.assertIn("coupling.endpoint: 'tcp://127.0.0.1' is not tcp://HOST:PORT", err)
        err = self.validate(harness.oscillator_case(0.01), "--set", "coupling.endpoint=ipc:///no/such/dir/socket")
        self.assertIn("coupling.endpoint: 'ipc:///no/such/dir/socket': directory '/no/such/dir' does not exist", err)


FAULT_PEER = os.path.join(harness.HERE, "fault_peer.py")


class HostileMessages(unittest.TestCase):
    """Sizes on the wire are bounded: refused as BAD_MESSAGE, never buffered or allocated."""

    def run_peer(self, mode):
        case = {"run": {"t_end_s": 1.0, "dt_max_s": 0.01},
                "coupling": {"timeout_s": 30.0, "handshake_timeout_s": 30.0},
                "fluid": {"executable": "prescribed-pressure", "law": "uniform", "dp_pa": 1.0},
                "structure": {"executable": FAULT_PEER, "mode": mode}}
        start = time.time()
        run = harness.run_case(self, case, timeout=90)
        # Refused on arrival, not after a timeout (30 s): well under it even on a loaded machine.
        self.assertLess(time.time() - start, 15.0)
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        return run

    def test_interface_size_is_bounded(self):
        for mode, count in (("huge_count", 2 ** 40), ("overflow_count", 2 ** 61)):
            run = self.run_peer(mode)
            self.assertIn("BAD_MESSAGE", run.stderr)
            self.assertIn("'count' is %d, more than the protocol's limit of 1048576 nodes" % count, run.stderr)

    def test_oversized_frame_is_refused_unread(self):
        run = self.run_peer("huge_frame")
        self.assertIn("PEER_LOST", run.stderr)
        self.assertIn("or sent a frame larger than the protocol's 8388608 bytes", run.stderr)


class OutputSafety(unittest.TestCase):
    def setUp(self):
        self.d = harness.workdir(self)
        self.case = harness.write_case(self.d, harness.oscillator_case(0.01, t_end=0.2))

    def cosim_run(self, out, *extra):
        return subprocess.run([harness.COSIM, "run", self.case, "--out", out, *extra], capture_output=True, text=True,
                              timeout=60)

    def test_non_empty_directory_without_a_run_is_refused(self):
        out = os.path.join(self.d, "mine")
        os.mkdir(out)
        with open(os.path.join(out, "fluid.h5"), "w") as f:
            f.write("the user's own file")
        for extra in ((), ("--overwrite",)):
            r = self.cosim_run(out, *extra)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("is not empty and holds no run (no case.json)", r.stderr)
            with open(os.path.join(out, "fluid.h5")) as f:
                self.assertEqual(f.read(), "the user's own file")
        empty = os.path.join(self.d, "empty")
        os.mkdir(empty)
        self.assertEqual(self.cosim_run(empty).returncode, 0)

    def test_overwrite_never_follows_a_symlink(self):
        out = os.path.join(self.d, "run")
        self.assertEqual(self.cosim_run(out).returncode, 0)
        target = os.path.join(self.d, "precious.txt")
        with open(target, "w") as f:
            f.write("precious")
        for name in ("case.json", "fluid.log", "fluid.h5"):
            os.remove(os.path.join(out, name))
            os.symlink(target, os.path.join(out, name))
        r = self.cosim_run(out, "--overwrite")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(target) as f:
            self.assertEqual(f.read(), "precious")
        for name in ("case.json", "fluid.log", "fluid.h5"):
            self.assertFalse(os.path.islink(os.path.join(out, name)), name)

    def test_run_directory_removed_mid_run(self):
        case = harness.oscillator_case(1e-4, t_end=5.0)
        proc, run_dir = harness.start_case(self, case)
        harness.wait_for_processes(run_dir)
        time.sleep(0.3)
        subprocess.run(["rm", "-rf", run_dir], check=True)
        out, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 1, out + err)
        self.assertIn("the run directory %s was removed during the run" % run_dir, err)
        self.assertIn("are lost", err)
        self.assertNotIn("results in", out)



def environment_of(pid):
    with open("/proc/%d/environ" % pid, "rb") as f:
        return dict(item.split(b"=", 1) for item in f.read().split(b"\0") if b"=" in item)


class CurveOnTcp(unittest.TestCase):
    """Over tcp the two sides authenticate with CURVE keys cosim makes for the
    run: a client without the structure's key is refused, the run unaffected."""

    T_END = 12.0

    def test_client_without_the_key_is_refused(self):
        if not zmq.has("curve"):
            self.skipTest("this libzmq has no CURVE")
        reference = harness.run_case(self, demo_case(self.T_END), timeout=120)
        self.assertEqual(reference.returncode, 0, reference.stderr)
        case = demo_case(self.T_END, "tcp")
        case["coupling"]["host"] = "127.0.0.2"  # a second loopback address: the fluid's "host"
        proc, run_dir = harness.start_case(self, case)
        pids = harness.wait_for_processes(run_dir)
        wait_for_rows(os.path.join(run_dir, "structure.h5"))
        endpoint = pids["endpoint"]
        self.assertTrue(endpoint.startswith("tcp://127.0.0.2:"), endpoint)
        fluid_env = environment_of(pids["fluid"]["pid"])
        server_key = fluid_env[b"COSIM_CURVE_PUBLIC_KEY"]
        structure_env = environment_of(pids["structure"]["pid"])
        self.assertEqual(structure_env[b"COSIM_CURVE_PEER_KEY"], server_key)
        context = zmq.Context()
        # With the server's public key but a key pair of its own; without CURVE at all.
        public, secret = zmq.curve_keypair()
        token = fluid_env[b"COSIM_RUN_TOKEN"].decode()
        strangers = [stranger(context, endpoint, token, 25, keys) for keys in ((server_key, public, secret), None)]
        time.sleep(0.3)
        for s in strangers:
            self.assertEqual(s.poll(200), 0)  # no ACCEPT, no REJECT: never admitted
            s.close()
        context.term()
        pause(pids["structure"]["pid"], 0.5)
        out = finish_bit_identical(self, proc, run_dir, reference.dir)
        self.assertIn("(CURVE)", out)
        # The secret keys are in no file of the run.
        for name in os.listdir(run_dir):
            with open(os.path.join(run_dir, name), "rb") as f:
                text = f.read()
            for key in (fluid_env[b"COSIM_CURVE_SECRET_KEY"], structure_env[b"COSIM_CURVE_SECRET_KEY"]):
                self.assertNotIn(key, text, name)


    def test_participants_started_by_hand(self):
        """The two-host procedure of docs/coupling.md on two loopback addresses:
        a client that has the run token but not the structure's key, and that
        comes first, is refused; the real structure then couples."""
        if not zmq.has("curve"):
            self.skipTest("this libzmq has no CURVE")
        d = harness.workdir(self)
        case = harness.write_case(d, demo_case(0.5, "tcp"))
        probe = socket.socket()
        probe.bind(("127.0.0.2", 0))
        endpoint = "tcp://127.0.0.2:%d" % probe.getsockname()[1]
        probe.close()
        fluid_public, fluid_secret = zmq.curve_keypair()
        structure_public, structure_secret = zmq.curve_keypair()
        token = "0123456789abcdef0123456789abcdef"
        def start(exe, secret, public, peer, out):
            env = dict(os.environ, COSIM_RUN_TOKEN=token, COSIM_CURVE_SECRET_KEY=secret.decode(),
                       COSIM_CURVE_PUBLIC_KEY=public.decode(), COSIM_CURVE_PEER_KEY=peer.decode())
            os.mkdir(out)
            p = subprocess.Popen([os.path.join(harness.BIN, exe), "--case", case, "--endpoint", endpoint, "--out", out],
                                 env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            self.addCleanup(lambda: p.poll() is None and p.kill())
            return p
        fluid = start("prescribed-pressure", fluid_secret, fluid_public, structure_public, os.path.join(d, "host1"))
        context = zmq.Context()
        for keys in (None, (fluid_public,) + zmq.curve_keypair()):  # without CURVE; with a key pair of its own
            s = stranger(context, endpoint, token, 25, keys)
            self.assertEqual(s.poll(1000), 0, "curve %s" % bool(keys))  # never admitted, so never answered
            s.close()
        context.term()
        structure = start("rigid-canopy", structure_secret, structure_public, fluid_public, os.path.join(d, "host2"))
        self.assertEqual(structure.wait(timeout=60), 0, structure.stdout.read())
        self.assertEqual(fluid.wait(timeout=60), 0, fluid.stdout.read())
        with h5py.File(os.path.join(d, "host1", "fluid.h5"), "r") as f:
            self.assertAlmostEqual(f["/time"][-1], 0.5, places=12)


if __name__ == "__main__":
    unittest.main()
