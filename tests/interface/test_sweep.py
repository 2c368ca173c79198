"""cosim sweep (coupler/launcher/sweep.hpp) on the C-9 structure in free fall
(configs/c9_free_fall.json, 0.05 s): three points run two at a time, one of
them invalid; the failed point does not stop the others, sweep.csv holds each
point's parameters and scripts/summarize's numbers, and a second sweep skips
the finished points."""
import csv
import json
import os
import signal
import subprocess
import time
import unittest

import h5py
import numpy as np

from harness import COSIM, ROOT, workdir

G = 9.80665


def sweep_file(d, masses):
    path = os.path.join(d, "masses.json")
    with open(path, "w") as f:
        json.dump({"description": "free fall of three payloads",
                   "base_case": os.path.join(ROOT, "configs", "c9_free_fall.json"),
                   "set": {"run.t_end_s": 0.05},
                   "parameters": [{"path": "structure.payload_mass_kg", "values": masses}]}, f)
    return path


def sweep(path, out):
    return subprocess.run([COSIM, "sweep", path, "--out", out, "--jobs", "2"], capture_output=True, text=True,
                          timeout=240)


def table(out):
    with open(os.path.join(out, "sweep.csv"), newline="") as f:
        return list(csv.DictReader(f))


class Sweep(unittest.TestCase):
    def test_points_failures_table_and_skip(self):
        d = workdir(self)
        out = os.path.join(d, "sweep")
        path = sweep_file(d, [10, 20, -5])
        done = sweep(path, out)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)  # one point failed
        self.assertIn("failed", done.stdout)
        self.assertRegex(done.stdout, r"sweep: \d+/3 done, \d+ running, \d+ failed, wall .*, ETA ")
        rows = table(out)
        self.assertEqual([r["point"] for r in rows], ["p000", "p001", "p002"])
        self.assertEqual([r["status"] for r in rows], ["done", "done", "failed"])
        self.assertEqual([float(r["structure.payload_mass_kg"]) for r in rows], [10, 20, -5])
        with open(os.path.join(out, "p002.log")) as f:
            self.assertIn("structure.payload_mass_kg", f.read())  # the participant's validation names the key
        for r in rows[:2]:
            run_dir = os.path.join(out, r["run_dir"])
            with open(os.path.join(run_dir, "summary.json")) as f:
                s = json.load(f)
            # the table carries the summary's numbers; 0.05 s of free fall has no terminal rate, so its
            # column is empty and the summary says why
            self.assertEqual(float(r["peak_force_n"]), float("%.10g" % s["peak_force_n"]))
            self.assertEqual(r["terminal_descent_rate_m_s"], "")
            self.assertIsNone(s["terminal_descent_rate_m_s"])
            self.assertIn("too short", s["terminal_note"])
            self.assertEqual(int(r["steps"]), 500)  # 0.05 s at run.dt_max_s 1e-4
            with open(os.path.join(run_dir, "case.json")) as f:
                case = json.load(f)
            self.assertEqual(case["structure"]["payload_mass_kg"], float(r["structure.payload_mass_kg"]))
            self.assertEqual(case["run"]["t_end_s"], 0.05)
            with h5py.File(os.path.join(run_dir, "structure.h5"), "r") as f:
                t, v = np.array(f["/time"]), np.array(f["/payload/velocity"])
            # free fall from rest: v = -g t at the payload while the lines stay slack
            self.assertAlmostEqual(v[-1], -G * t[-1], delta=1e-3 * G * t[-1])
            self.assertAlmostEqual(s["descent_rate_end_m_s"], -v[t >= t[-1] - 0.2].mean(), delta=1e-9)

        # Again: the finished points are skipped, the failed one is tried again.
        mtime = os.path.getmtime(os.path.join(out, "p000", "summary.json"))
        again = sweep(path, out)
        self.assertEqual(again.returncode, 1, again.stdout + again.stderr)
        self.assertIn("2 already done, 1 to run", again.stdout)
        self.assertEqual(os.path.getmtime(os.path.join(out, "p000", "summary.json")), mtime)
        self.assertEqual([r["status"] for r in table(out)], ["done", "done", "failed"])

        # --collect rebuilds the same table from the directory alone.
        with open(os.path.join(out, "sweep.csv")) as f:
            first = f.read()
        os.remove(os.path.join(out, "sweep.csv"))
        collected = subprocess.run([COSIM, "sweep", "--collect", out], capture_output=True, text=True, timeout=30)
        self.assertEqual(collected.returncode, 0, collected.stderr)
        with open(os.path.join(out, "sweep.csv")) as f:
            self.assertEqual(f.read(), first)
        # Slurm options without --slurm, or --jobs with it, are usage errors.
        for args in (["--partition", "x"], ["--slurm", "--jobs", "2"]):
            bad = subprocess.run([COSIM, "sweep", path, "--out", out, *args], capture_output=True, text=True,
                                 timeout=30)
            self.assertEqual(bad.returncode, 2, args)

        # Other values into the same directory are refused.
        changed = sweep(sweep_file(d, [10, 30, -5]), out)
        self.assertEqual(changed.returncode, 2)
        self.assertIn("another sweep", changed.stderr)

        # scripts/plot --sweep draws the table.
        plotted = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "plot"), "--sweep", out],
                                 capture_output=True, text=True, timeout=120)
        self.assertEqual(plotted.returncode, 0, plotted.stderr)
        self.assertTrue(os.path.getsize(os.path.join(out, "sweep.png")) > 10000)

    def test_ctrl_c_stops_the_running_points_and_exits_130(self):
        d = workdir(self)
        path = os.path.join(d, "long.json")
        with open(path, "w") as f:  # 0.5 s of free fall each: several seconds
            json.dump({"base_case": os.path.join(ROOT, "configs", "c9_free_fall.json"),
                       "parameters": [{"path": "structure.payload_mass_kg", "values": [10, 20, 30]}]}, f)
        out = os.path.join(d, "out")
        p = subprocess.Popen([COSIM, "sweep", path, "--out", out, "--jobs", "2"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        time.sleep(1.5)
        p.send_signal(signal.SIGINT)
        stdout, _ = p.communicate(timeout=30)
        self.assertEqual(p.returncode, 130, stdout)
        self.assertIn("interrupted", stdout)
        rows = table(out)
        self.assertEqual(len(rows), 3)
        self.assertNotIn("done", [r["status"] for r in rows[2:]])  # the third never started

    def test_bad_sweep_file_names_the_path(self):
        d = workdir(self)
        path = os.path.join(d, "bad.json")
        with open(path, "w") as f:
            json.dump({"base_case": os.path.join(ROOT, "configs", "c9_free_fall.json"),
                       "parameters": [{"path": "structure.payload_mass", "values": [1, 2]}]}, f)
        done = subprocess.run([COSIM, "sweep", path, "--out", os.path.join(d, "out")], capture_output=True,
                              text=True, timeout=30)
        self.assertEqual(done.returncode, 2)
        self.assertIn("parameters.0.path", done.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "out")))


if __name__ == "__main__":
    unittest.main()
