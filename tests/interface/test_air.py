"""The case's "air" section through the launcher and both participants
(common/include/cosim/common/air_settings.hpp, docs/case-file.md "air").

* Two sides that would see different air (their deprecated keys disagree, no
  "air" section) are refused by `cosim validate` and `cosim run` (exit 2),
  naming both JSON paths.
* A deprecated key that disagrees with the "air" section is refused naming
  its path; an altitude outside the standard atmosphere names air.altitude_m.
* "air": {"altitude_m": 3000} reaches the prescribed-pressure stub's
  quadratic drag: the rigid canopy falls to the terminal velocity
  sqrt(2 m g / (rho C pi R^2)) with the standard's rho(3000 m) = 0.90925 kg/m^3
  (Table I), and both files record the air under /air.
"""
import json
import math
import os
import subprocess
import unittest

import h5py

import harness

G = 9.80665


def load(name):
    """A shipped case without its "air" section (the tests give their own)."""
    with open(os.path.join(harness.ROOT, "configs", name)) as f:
        case = json.load(f)
    case.pop("air", None)
    return case


def demo():
    return load("demo_stubs.json")  # the rigid canopy under the quadratic-drag stub


def free_fall():
    return load("c9_free_fall.json")  # the MSD structure under a uniform 0 Pa


def quadratic_drag_fluid(density=None):
    fluid = {"executable": "prescribed-pressure", "law": "quadratic_drag", "pressure_coefficient": 0.8}
    if density is not None:
        fluid["density_kg_per_m3"] = density
    return fluid


class AirChecks(unittest.TestCase):
    def cosim(self, command, case, *extra):
        d = harness.workdir(self)
        path = harness.write_case(d, case)
        args = [harness.COSIM, command, path, *extra]
        if command == "run":
            args += ["--out", os.path.join(d, "run")]
        return subprocess.run(args, capture_output=True, text=True, timeout=60)

    def test_sides_that_would_see_different_air_are_refused(self):
        case = free_fall()
        case["structure"]["air_density_kg_per_m3"] = 1.0
        case["fluid"] = quadratic_drag_fluid(1.225)
        for command in ("validate", "run"):
            r = self.cosim(command, case)
            self.assertEqual(r.returncode, 2, command + ": " + r.stderr)
            self.assertIn("the participants would see different air", r.stderr)
            self.assertIn("fluid.density_kg_per_m3", r.stderr)
            self.assertIn("structure.air_density_kg_per_m3", r.stderr)
        # One side's key against the other's default (the standard sea level, 1.225) as well.
        del case["structure"]["air_density_kg_per_m3"]
        case["fluid"]["density_kg_per_m3"] = 1.0
        r = self.cosim("validate", case)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("fluid.density_kg_per_m3", r.stderr)
        self.assertIn("default: standard sea level", r.stderr)
        # Agreeing keys pass, with a warning naming each deprecated key.
        case["fluid"]["density_kg_per_m3"] = 1.225
        case["structure"]["air_density_kg_per_m3"] = 1.225
        r = self.cosim("validate", case)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("fluid.density_kg_per_m3 is deprecated", r.stderr)
        self.assertIn("structure.air_density_kg_per_m3 is deprecated", r.stderr)

    def test_deprecated_unit_spellings_are_read_with_a_warning(self):
        # The spelling before the "_per_" convention (docs/case-file.md), in the file and in --set.
        case = demo()
        case["air"] = {"density_kg_m3": 1.1, "kinematic_viscosity_m2_s": 1.6e-5}
        r = self.cosim("validate", case, "--set", "structure.initial_velocity_m_s=-3")
        self.assertEqual(r.returncode, 0, r.stderr)
        for old, new in (("air.density_kg_m3", "air.density_kg_per_m3"),
                         ("air.kinematic_viscosity_m2_s", "air.kinematic_viscosity_m2_per_s"),
                         ("structure.initial_velocity_m_s", "structure.initial_velocity_m_per_s")):
            self.assertIn(old + " is deprecated: write " + new, r.stderr)
        # Both spellings of one key could disagree: refused, naming the deprecated one.
        r = self.cosim("validate", case, "--set", "air.density_kg_per_m3=1.2")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("air.density_kg_m3: given together with its current spelling air.density_kg_per_m3", r.stderr)

    def test_key_disagreeing_with_the_air_section_names_its_path(self):
        case = free_fall()
        case["air"] = {"altitude_m": 3000}
        case["structure"]["air_density_kg_per_m3"] = 1.225  # sea level
        r = self.cosim("validate", case)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("structure.air_density_kg_per_m3: disagrees with the \"air\" section", r.stderr)
        del case["structure"]["air_density_kg_per_m3"]
        self.assertEqual(self.cosim("validate", case).returncode, 0)

    def test_air_section_errors_name_their_path(self):
        case = demo()
        for air, path in (({"altitude_m": 86001}, "air.altitude_m: value 86001 is out of range [-5000, 86000]"),
                          ({"altitude_m": 3000, "density_kg_per_m3": 1.0}, "air.density_kg_per_m3: give either"),
                          ({"density_kg_per_m3": 1.0}, "air.kinematic_viscosity_m2_per_s: missing"),
                          ({"altitude_m": 3000, "altitude_ft": 9843}, "air.altitude_ft: unknown key")):
            case["air"] = air
            r = self.cosim("validate", case)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(path, r.stderr)

    def test_altitude_reaches_the_quadratic_drag(self):
        case = demo()
        case["air"] = {"altitude_m": 3000}
        case["run"].update({"t_end_s": 8.0, "dt_max_s": 5e-3, "flush_every": 1000})
        run = harness.run_case(self, case)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertNotIn("deprecated", run.log("fluid"))
        rho = 0.90925  # U.S. Standard Atmosphere 1976, Table I, 3000 m
        structure = case["structure"]
        length, half_angle = structure["shape"]["length_m"], math.radians(structure["shape"]["half_angle_deg"])
        radius = length / half_angle * math.sin(half_angle)  # the cap's skirt radius
        terminal = math.sqrt(2 * structure["mass_kg"] * G / (rho * 0.8 * math.pi * radius ** 2))
        v = run.read("structure", "/interface/payload_velocity")[-1]
        self.assertAlmostEqual(-v, terminal, delta=1e-5 * terminal)  # table rho: 4e-6
        for role in ("fluid", "structure"):
            with h5py.File(os.path.join(run.dir, role + ".h5"), "r") as f:
                air = f["/air"].attrs
                self.assertAlmostEqual(air["density_kg_m3"], rho, delta=0.5e-5)
                self.assertEqual(air["altitude_m"], 3000.0)
                self.assertAlmostEqual(air["temperature_k"], 268.66, delta=0.005)
                self.assertAlmostEqual(air["dynamic_viscosity_pa_s"], 1.6938e-5, delta=0.5e-9)


if __name__ == "__main__":
    unittest.main()
