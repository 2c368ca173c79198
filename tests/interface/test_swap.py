"""Swap test: the same case with one side swapped for an equivalent program
gives the same interface data.

* structure side: rigid-canopy at a prescribed velocity against
  prescribed-shape with a constant cap translating at the same velocity,
  under a table pressure law that depends on time and arc length;
* fluid side: the C++ prescribed-pressure stub against the Python participant
  written from proto/PROTOCOL.md alone (tests/python/), on the oscillator.
"""
import os
import unittest

import numpy as np

import harness

FIELDS = ["/time", "/interface/x", "/interface/y", "/interface/u", "/interface/v", "/interface/dp",
          "/interface/payload_position", "/interface/payload_velocity"]
PY_FLUID = os.path.join(harness.ROOT, "tests", "python", "py_prescribed_pressure.py")


def table_fluid():
    return {"executable": "prescribed-pressure", "law": "table", "times_s": [0.0, 0.5, 1.0],
            "arc_fractions": [0.0, 0.5, 1.0],
            "dp_pa_table": [[10.0, 5.0, 0.0], [20.0, 15.0, -5.0], [0.0, 30.0, 10.0]]}


def base_case(structure):
    return {"run": {"t_end_s": 1.0, "dt_max_s": 0.01}, "coupling": {"timeout_s": 10},
            "fluid": table_fluid(), "structure": structure}


class Swap(unittest.TestCase):
    def assert_same_interface(self, a, b, role, fields=FIELDS):
        for name in fields:
            np.testing.assert_array_equal(a.read(role, name), b.read(role, name), err_msg=name)

    def test_structure_stubs_are_interchangeable(self):
        rigid = harness.run_case(self, base_case({
            "executable": "rigid-canopy", "motion": "prescribed", "velocity_m_per_s": -2.0,
            "shape": {"type": "cap", "length_m": 2.1336, "half_angle_deg": 40, "nodes": 25}}))
        shape = harness.run_case(self, base_case({
            "executable": "prescribed-shape", "law": "inflating_cap", "length_m": 2.1336, "nodes": 25,
            "half_angle_start_deg": 40, "half_angle_end_deg": 40, "ramp_start_s": 0, "ramp_end_s": 1,
            "descent_velocity_m_per_s": -2.0}))
        self.assertEqual(rigid.returncode, 0, rigid.stderr)
        self.assertEqual(shape.returncode, 0, shape.stderr)
        # What the fluid received and what it sent.
        self.assert_same_interface(rigid, shape, "fluid")
        dp = rigid.read("fluid", "/interface/dp")
        self.assertGreater(np.ptp(dp), 10.0)  # the table law really varies

    @unittest.skipUnless(os.path.exists(PY_FLUID), "tests/python participant not present")
    def test_fluid_stub_and_python_participant_are_interchangeable(self):
        cpp = harness.run_case(self, harness.oscillator_case(0.01))
        py = harness.run_case(self, harness.oscillator_case(0.01, fluid={
            "executable": PY_FLUID, "law": "spring", "stiffness_pa_per_m": 10.0}))
        self.assertEqual(cpp.returncode, 0, cpp.stderr)
        self.assertEqual(py.returncode, 0, py.stderr + py.log("fluid"))
        self.assert_same_interface(cpp, py, "structure")
        np.testing.assert_array_equal(cpp.read("structure", "/interface/payload_position"),
                                      py.read("fluid", "/interface/payload_position"))


if __name__ == "__main__":
    unittest.main()
