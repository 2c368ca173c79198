"""scripts/compare_runs on made-up runs whose answers are known.

Run A's payload force is F_A = 200 + (20 + 4 t) sin(4 pi t) N, peaks near
t = 0.125 + 0.5 k; run B's is F_A + 1e-9 exp(8 t) sin(10 pi t) N on other
time steps from 0.5 s on (1.1e-3 s against 1e-3 s), so |dF| grows at 8 1/s
and its envelope first reaches a level L near ln(L / 1e-9) / 8 s.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "compare_runs")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from force_peaks import force_peaks  # noqa: E402

RATE, START = 8.0, 1e-9


def force_a(t):
    return 200 + (20 + 4 * t) * np.sin(4 * np.pi * t)


def write_run(directory, t, force):
    os.makedirs(directory)
    with h5py.File(os.path.join(directory, "structure.h5"), "w") as f:
        f["/time"] = t
        f["/payload/force"] = force


class CompareRuns(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.a, cls.b = os.path.join(cls.tmp.name, "a"), os.path.join(cls.tmp.name, "b")
        ta = np.arange(3001) * 1e-3
        tb = np.concatenate([ta[:501], 0.5 + np.arange(1, 2273) * 1.1e-3])
        write_run(cls.a, ta, force_a(ta))
        write_run(cls.b, tb, force_a(tb) + START * np.exp(RATE * tb) * np.sin(10 * np.pi * tb))
        cls.json = os.path.join(cls.tmp.name, "out.json")
        cls.out = subprocess.run([SCRIPT, cls.a, cls.b, "--json", cls.json], capture_output=True, text=True,
                                 check=True).stdout
        with open(cls.json) as f:
            cls.result = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_time_bases_part_where_the_steps_do(self):
        d = self.result["divergence"][0]
        self.assertEqual(d["same_time_base_steps"], 501)
        self.assertAlmostEqual(d["same_time_base_until_s"], 0.5)

    def test_levels_reached_on_the_exponential(self):
        for lv in self.result["divergence"][0]["levels"]:
            expected = math.log(lv["level_n"] / START) / RATE
            # The envelope of exp(8 t) |sin(10 pi t)| reaches L within a half-period (0.1 s) of that.
            self.assertGreaterEqual(lv["time_s"], expected - 1e-3, lv)
            self.assertLess(lv["time_s"], expected + 0.1, lv)
            self.assertLess(lv["interp_n"], 0.1 * lv["level_n"], lv)

    def test_growth_rate(self):
        d = self.result["divergence"][0]
        self.assertAlmostEqual(d["growth_rate_per_s"], RATE, delta=0.05 * RATE)
        self.assertAlmostEqual(d["tenfold_time_s"], math.log(10) / RATE, delta=0.05 * math.log(10) / RATE)

    def test_breathing_peaks(self):
        # Peaks of F_A after 1.2 s: near 1.625, 2.125, 2.625 s, about 200 + 20 + 4 t N.
        a = self.result["peaks"][0]
        self.assertEqual(a["count"], 3)
        times = np.array([p[0] for p in a["peaks_s_n"]])
        np.testing.assert_allclose(times, [1.625, 2.125, 2.625], atol=2e-3)
        expected = force_a(times)
        self.assertAlmostEqual(a["mean_n"], expected.mean(), delta=1e-9)
        self.assertAlmostEqual(a["std_n"], expected.std(ddof=1), delta=1e-9)
        self.assertAlmostEqual(a["std_n"], 2.0, delta=0.01)  # 220 + 4 t at 0.5 s apart
        self.assertAlmostEqual(a["largest_force_n"], force_a(np.arange(3001) * 1e-3).max())
        self.assertEqual(self.result["pooled"]["count"], 6)
        # Matched across the runs: the three peaks, once in each run; B's heights differ from A's by
        # at most its difference there (1e-9 exp(8 t) N, 1.3 N at 2.63 s).
        groups = self.result["matched_peaks"]
        self.assertEqual([g["runs"] for g in groups], [2, 2, 2])
        np.testing.assert_allclose([g["time_s"] for g in groups], [1.625, 2.125, 2.625], atol=6e-3)
        for g in groups:
            self.assertLess(g["max_n"] - g["min_n"], START * math.exp(RATE * (g["time_s"] + 0.01)))
            self.assertLess(g["time_spread_s"], 1e-2)
        largest = self.result["largest_force_over_runs"]
        self.assertAlmostEqual(largest["min_n"], a["largest_force_n"], delta=1.5)
        self.assertIn("breathing peaks (after 1.2 s, above 180 N)", self.out)

    def test_threshold_selects_peaks(self):
        out = os.path.join(self.tmp.name, "selected.json")
        subprocess.run([SCRIPT, self.a, self.b, "--after", "0", "--above", "226", "--json", out], capture_output=True,
                       check=True)
        with open(out) as f:
            a = json.load(f)["peaks"][0]
        t = np.arange(3001) * 1e-3
        expected = [p for p in force_peaks(t, force_a(t)) if p[1] >= 226]
        self.assertEqual(len(expected), 3)  # 226.5, 228.5, 230.5 N of 220.5 ... 230.5 N
        self.assertEqual(a["count"], 3)
        np.testing.assert_allclose([p[1] for p in a["peaks_s_n"]], [p[1] for p in expected])

    def test_missing_run_is_an_error(self):
        r = subprocess.run([SCRIPT, self.a, os.path.join(self.tmp.name, "none")], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("has no structure.h5", r.stderr)


if __name__ == "__main__":
    unittest.main()
