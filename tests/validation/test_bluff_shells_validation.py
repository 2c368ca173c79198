"""Rigid bluff shells towed through still air at Re 1e5 with the fluid's
Spalart-Allmaras model (configs/validation/bluff_shells.json; CTest label
`validation`, about 2 min on 2 cores): the mean drag over a window where it has
settled, within 5 % of Hoerner's Fluid-Dynamic Drag (1965): the flat disk
broadside 1.17 (18-20 s), the hemispherical cup with its open side to the flow
1.42 (36-40 s; its wake takes longer to settle). docs/validation.md, "Turbulent
wake", gives these and the cup the other way round, which the model does not
yet meet (0.22 against 0.38).

    ctest --test-dir build -L validation -R bluff_shells
"""
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.environ.get("COSIM_BIN", os.path.join(ROOT, "build", "bin"))
CASE = os.path.join(ROOT, "configs", "validation", "bluff_shells.json")
CUP = '{"type": "cap", "length_m": %r, "half_angle_deg": 90, "nodes": 41}' % (math.pi / 2)


def mean_drag_coefficient(test, window, *sets):
    out = tempfile.mkdtemp(prefix="cosim-validation-")
    test.addCleanup(shutil.rmtree, out, True)
    args = [os.path.join(BIN, "cosim"), "run", CASE, "--out", out, "--overwrite"]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True, timeout=3000)
    test.assertEqual(done.returncode, 0, done.stderr[-2000:])
    with h5py.File(os.path.join(out, "fluid.h5"), "r") as f:
        t, cd = np.array(f["/time"]), np.array(f["/forces/drag_coefficient"])
    m = (t >= window[0]) & (t <= window[1])
    return float(np.mean(cd[m])), float(np.std(cd[m]))


class BluffShells(unittest.TestCase):
    def test_flat_disk(self):
        cd, sd = mean_drag_coefficient(self, (18.0, 20.0))
        print("disk: C_D %.4f (sd %.4f) against Hoerner's 1.17" % (cd, sd))
        self.assertAlmostEqual(cd, 1.17, delta=0.05 * 1.17)

    def test_cup_open_side_to_the_flow(self):
        cd, sd = mean_drag_coefficient(self, (36.0, 40.0), "run.t_end_s=40", "structure.shape=" + CUP)
        print("cup, open side to the flow: C_D %.4f (sd %.4f) against Hoerner's 1.42" % (cd, sd))
        self.assertAlmostEqual(cd, 1.42, delta=0.05 * 1.42)


if __name__ == "__main__":
    unittest.main()
