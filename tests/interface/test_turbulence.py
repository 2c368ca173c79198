"""The fluid's Spalart-Allmaras model through cosim (docs/fluid.md, "Turbulence"):
the Re 1e5 disk of configs/validation/bluff_shells.json settles to Hoerner's drag
within 5 % (the laminar wake's falls to 0.65 and goes on falling), its records
carry the model's series and eddy-viscosity snapshots, and a model the fluid does
not know is refused naming the key.
"""
import json
import os
import subprocess
import unittest

import numpy as np

import harness

CASE = os.path.join(harness.ROOT, "configs", "validation", "bluff_shells.json")
HOERNER_DISK = 1.17


def load_case(**fluid):
    with open(CASE) as f:
        case = json.load(f)
    case["fluid"].update(fluid)
    return case


class TurbulentWake(unittest.TestCase):
    def test_disk_drag_settles_at_hoerners(self):
        case = load_case(snapshot_times_s=[8.0])
        case["run"]["t_end_s"] = 8.0
        run = harness.run_case(self, case, timeout=240)
        self.assertEqual(run.returncode, 0, run.stderr)
        t, cd = run.read("fluid", "/time"), run.read("fluid", "/forces/drag_coefficient")
        window = (t >= 6.0) & (t <= 8.0)
        mean = float(np.mean(cd[window]))
        self.assertAlmostEqual(mean, HOERNER_DISK, delta=0.05 * HOERNER_DISK)
        self.assertLess(float(np.std(cd[window])), 0.02 * mean)  # settled, not shedding
        ratio = run.read("fluid", "/fluid/max_eddy_viscosity_ratio")
        self.assertGreater(float(ratio[-1]), 100.0)  # a turbulent wake, nu_t >> nu
        self.assertTrue(np.all(run.read("fluid", "/fluid/turbulence_sweeps")[1:] >= 2))  # row 0: the initial state
        nu_t = run.read("fluid", "/fields/0000/eddy_viscosity")
        self.assertTrue(np.all(nu_t >= 0.0) and np.all(np.isfinite(nu_t)))

    def test_unknown_model_is_refused_naming_the_key(self):
        d = harness.workdir(self)
        path = harness.write_case(d, load_case(turbulence="k_epsilon"))
        done = subprocess.run([harness.COSIM, "validate", path], capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("fluid.turbulence", done.stderr)
        self.assertIn("spalart_allmaras", done.stderr)

    def test_negative_freestream_ratio_is_refused_naming_the_key(self):
        d = harness.workdir(self)
        path = harness.write_case(d, load_case(turbulence_freestream_ratio=-1.0))
        done = subprocess.run([harness.COSIM, "validate", path], capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("fluid.turbulence_freestream_ratio", done.stderr)


if __name__ == "__main__":
    unittest.main()
