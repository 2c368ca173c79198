"""Helpers for the interface-level tests: write a case, run cosim, read HDF5.

The tests start real processes over real sockets through the `cosim`
launcher in $COSIM_BIN (default build/bin).
"""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.environ.get("COSIM_BIN", os.path.join(ROOT, "build", "bin"))
COSIM = os.path.join(BIN, "cosim")


class Run:
    def __init__(self, directory, completed):
        self.dir = directory
        self.returncode = completed.returncode
        self.stdout = completed.stdout
        self.stderr = completed.stderr

    def read(self, role, name):
        with h5py.File(os.path.join(self.dir, role + ".h5"), "r") as f:
            return np.array(f[name])

    def log(self, role):
        with open(os.path.join(self.dir, role + ".log")) as f:
            return f.read()


def workdir(test):
    d = tempfile.mkdtemp(prefix="cosim-test-")
    test.addCleanup(shutil.rmtree, d, True)
    return d


def write_case(directory, case, name="case.json"):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        json.dump(case, f, indent=1)
    return path


def run_case(test, case, extra_args=(), timeout=120):
    d = workdir(test)
    path = write_case(d, case)
    out = os.path.join(d, "run")
    completed = subprocess.run([COSIM, "run", path, "--out", out, *extra_args], capture_output=True, text=True,
                               timeout=timeout)
    return Run(out, completed)


def start_case(test, case):
    """Starts cosim in the background; returns (process, run directory)."""
    d = workdir(test)
    path = write_case(d, case)
    out = os.path.join(d, "run")
    proc = subprocess.Popen([COSIM, "run", path, "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    test.addCleanup(lambda: proc.poll() is None and proc.kill())
    return proc, out


def wait_for_processes(run_dir, timeout=10.0):
    path = os.path.join(run_dir, "processes.json")
    deadline = time.time() + timeout
    while time.time() < deadline:
        if os.path.exists(path):
            try:
                with open(path) as f:
                    return json.load(f)
            except ValueError:
                pass
        time.sleep(0.02)
    raise AssertionError("cosim wrote no processes.json within %g s" % timeout)


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie is dead for our purposes.
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def oscillator_case(dt, t_end=1.0, transport="ipc", stiffness=10.0, mass=2.0, v0=0.5, fluid=None):
    """A flat rigid disk of radius 1 m on a pressure spring: x'' = -(k pi / m) x."""
    return {
        "description": "rigid disk on a pressure spring: a harmonic oscillator",
        "run": {"t_end_s": t_end, "dt_max_s": dt, "flush_every": 50},
        "coupling": {"transport": transport, "timeout_s": 10},
        "fluid": fluid or {"executable": "prescribed-pressure", "law": "spring", "stiffness_pa_per_m": stiffness},
        "structure": {"executable": "rigid-canopy",
                      "shape": {"type": "cap", "length_m": 1.0, "half_angle_deg": 0, "nodes": 5},
                      "motion": "free", "mass_kg": mass, "gravity_m_per_s2": 0.0, "initial_velocity_m_per_s": v0},
    }
