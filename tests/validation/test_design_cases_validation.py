"""The design cases run whole (CTest label `validation`, about 10 min on 2 cores):
their numbers against the values docs/design-cases.md reports, within the
tolerances stated there, and against Knacke's flat-circular data where the
model is meant to reproduce it (C_D0, D_p/D0 at terminal descent).

    ctest --test-dir build -L validation -R design    # the towed and deployment cases
    ctest --test-dir build -L validation -R c9_headline   # the C-9 drop's README numbers
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.environ.get("COSIM_BIN", os.path.join(ROOT, "build", "bin"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from design_numbers import design_numbers  # noqa: E402


def run(test, config, *sets):
    out = tempfile.mkdtemp(prefix="cosim-validation-")
    args = [os.path.join(BIN, "cosim"), "run", os.path.join(ROOT, "configs", config), "--out", out, "--overwrite"]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True, timeout=3000)
    test.assertEqual(done.returncode, 0, done.stderr[-2000:])
    return out


def summary(run_dir):
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "summarize"), run_dir, "--json",
                    os.path.join(run_dir, "summary.json")], capture_output=True, text=True, check=True)
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)


class C9HeadlineNumbers(unittest.TestCase):
    """The README's headline numbers of the 3 s C-9 drop (configs/c9_half_scale.json,
    about 1 min): each within the tolerance the README states for it (the step study:
    force at first opening and opening time to 3 %, the descent rate at 3 s to 3 %; the
    swept-mass rate equal to rho V S_mouth within 10 %, the paper's requirement). 3 s
    hold less than two breaths after the first full opening: no terminal numbers
    (scripts/terminal_window.py), and summarize says so.

        ctest --test-dir build -L validation -R c9_headline
    """

    def test_c9_drop_porous_without_damper(self):
        s = summary(run(self, "c9_half_scale.json"))
        # first full opening (first maximum of the canopy volume): 0.77 s
        self.assertAlmostEqual(s["first_full_opening_time_s"], 0.766, delta=0.03)
        # payload force at first opening: 193.7 N at 0.62 s (the largest force peak up to
        # 0.1 s past the first full opening)
        peaks = [tuple(map(float, p.split(":"))) for p in s["force_peaks_s_n"].split()]
        t_first, first = max(((t, f) for t, f in peaks if t <= s["first_full_opening_time_s"] + 0.1),
                             key=lambda p: p[1])
        self.assertAlmostEqual(first, 193.7, delta=0.03 * 193.7)
        self.assertAlmostEqual(t_first, 0.62, delta=0.03)
        # descent rate at the end (mean over 2.8-3 s): 5.46 m/s; the paper's test 18 ft/s within 15 %
        self.assertAlmostEqual(s["descent_rate_end_m_s"], 5.46, delta=0.03 * 5.46)
        self.assertAlmostEqual(s["descent_rate_end_m_s"], 18 * 0.3048, delta=0.15 * 5.49)
        self.assertIsNone(s["terminal_descent_rate_m_s"])
        self.assertIn("too short", s["terminal_note"])
        # swept-mass rate at the end: 47.5 kg/s (as the late included mass, to 3 %), equal to
        # rho V S_mouth within 10 %
        self.assertAlmostEqual(s["swept_mass_rate_end_kg_s"], 47.5, delta=0.03 * 47.5)
        self.assertAlmostEqual(s["swept_mass_rate_end_kg_s"] / s["rho_v_s_mouth_end_kg_s"], 1.0, delta=0.1)
        self.assertNotIn("design_cd0_terminal", s)


class DesignCasesValidation(unittest.TestCase):
    def test_towed_15_and_30_m_s(self):
        d15 = design_numbers(run(self, "c9_towed.json"))
        self.assertAlmostEqual(d15["opening_force_coefficient_cx"], 2.08, delta=0.1 * 2.08)
        self.assertAlmostEqual(d15["fill_constant_n"], 1.85, delta=0.1 * 1.85)
        self.assertGreater(d15["dp_d0_steady"], 0.62)
        d30 = design_numbers(run(self, "c9_towed.json", "structure.tow_velocity_m_per_s=-30", "run.t_end_s=0.7"))
        self.assertAlmostEqual(d30["opening_force_coefficient_cx"], 1.52, delta=0.1 * 1.52)
        self.assertAlmostEqual(d30["fill_constant_n"], 2.20, delta=0.1 * 2.20)

    def test_deployment_at_30_m_s_at_3000_m(self):
        d = design_numbers(run(self, "c9_deploy_speed.json"))
        self.assertAlmostEqual(d["air_density_kg_m3"], 0.90925, delta=1e-5)
        self.assertAlmostEqual(d["opening_force_n"], 2837.0, delta=0.05 * 2837.0)
        self.assertAlmostEqual(d["time_to_within_10pct_of_equilibrium_s"], 0.41, delta=0.03)


if __name__ == "__main__":
    unittest.main()
