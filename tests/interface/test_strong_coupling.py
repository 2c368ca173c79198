"""Strong coupling and added-mass stabilisation against a fluid of known added mass.

A flat rigid disk (rigid-canopy: radius 1 m, area A = pi, mass m = 1 kg) on a
spring, in a "fluid" (prescribed-pressure, law added_mass) whose pressure is
dp = -(m_a / A) a - k y: the monolithic problem is (m + m_a) y'' + K y = 0
with K = k A. With m_a / m = 10 and 100:
* explicit coupling diverges (the fluid's answer to the last acceleration,
  amplified by m_a / m each step);
* implicit coupling with Aitken and IQN-ILS converges, each step, to the
  monolithic discrete solution (m + m_a) a_n = -K y_{n+1}, and so to the
  continuous one at first order in dt; IQN-ILS needs fewer iterations;
* the added-mass stabilised explicit scheme with the exact added mass gives
  the monolithic explicit response, with twice the added mass it stays stable
  and converges as dt shrinks;
* checkpoint/restore makes a repeated step bit-identical (repeat_peer.py).
"""
import math
import os
import unittest

import numpy as np

import harness

M, V0, PERIOD = 1.0, 0.5, 1.0
AREA = math.pi
REPEAT_PEER = os.path.join(harness.HERE, "repeat_peer.py")
REPEAT_STRUCTURE_PEER = os.path.join(harness.HERE, "repeat_structure_peer.py")


def case(ratio, dt, scheme="explicit", acceleration=None, added_mass=None, t_end=1.0):
    m_a = ratio * M
    K = (M + m_a) * (2 * math.pi / PERIOD) ** 2
    c = harness.oscillator_case(dt, t_end=t_end, mass=M, v0=V0, fluid={
        "executable": "prescribed-pressure", "law": "added_mass", "added_mass_kg": m_a,
        "reference_area_m2": AREA, "stiffness_pa_per_m": K / AREA})
    c["coupling"]["scheme"] = scheme
    if scheme == "implicit":
        c["coupling"]["implicit"] = {"relative_tolerance": 1e-10, "absolute_tolerance_pa": 1e-12,
                                     "max_iterations": 100, "acceleration": acceleration}
    if added_mass is not None:
        c["coupling"]["added_mass"] = {"mass_per_area_kg_per_m2": added_mass}
    return c, m_a, K


def implicit_recurrence(m_a, K, dt, steps):
    y, v, out = 0.0, V0, [0.0]
    for _ in range(steps):
        a = -K * (y + v * dt) / (M + m_a + 0.5 * K * dt * dt)
        y, v = y + v * dt + 0.5 * a * dt * dt, v + a * dt
        out.append(y)
    return np.array(out)


def explicit_recurrence(m_a, K, dt, steps):
    y, v, out = 0.0, V0, [0.0]
    for _ in range(steps):
        a = -K * y / (M + m_a)
        y, v = y + v * dt + 0.5 * a * dt * dt, v + a * dt
        out.append(y)
    return np.array(out)


def continuous(m_a, K, t):
    omega = math.sqrt(K / (M + m_a))
    return V0 / omega * np.sin(omega * t)


class ExplicitDiverges(unittest.TestCase):
    def test_explicit_coupling_is_unstable(self):
        for ratio in (10, 100):
            c, _, _ = case(ratio, 0.01)
            run = harness.run_case(self, c)
            # It runs away by a factor ~ m_a/m a step; when the numbers overflow
            # the run stops and says so.
            if run.returncode != 0:
                self.assertEqual(run.returncode, 1)
                self.assertIn("not finite", run.stderr)
            y = run.read("structure", "/interface/payload_position")
            amplitude = V0 / (2 * math.pi / PERIOD)
            self.assertGreater(np.max(np.abs(y[np.isfinite(y)])), 1e6 * amplitude, "ratio %g" % ratio)


class Implicit(unittest.TestCase):
    def run_implicit(self, ratio, dt, kind):
        c, m_a, K = case(ratio, dt, "implicit", {"type": kind, "relaxation": 0.05})
        run = harness.run_case(self, c)
        self.assertEqual(run.returncode, 0, run.stderr)
        return run, m_a, K

    def test_converges_to_the_monolithic_solution(self):
        for kind in ("aitken", "iqn-ils"):
            for ratio in (10, 100):
                run, m_a, K = self.run_implicit(ratio, 0.01, kind)
                y = run.read("structure", "/interface/payload_position")
                exact = implicit_recurrence(m_a, K, 0.01, 100)
                self.assertLess(np.max(np.abs(y - exact)), 1e-8 * np.max(np.abs(exact)), (kind, ratio))
                np.testing.assert_array_equal(y, run.read("fluid", "/interface/payload_position"))

    def test_first_order_in_dt(self):
        for kind in ("aitken", "iqn-ils"):
            errors = []
            for dt in (0.01, 0.005, 0.0025):
                run, m_a, K = self.run_implicit(100, dt, kind)
                t = run.read("structure", "/time")
                y = run.read("structure", "/interface/payload_position")
                errors.append(np.max(np.abs(y - continuous(m_a, K, t))))
            orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
            print(kind, "errors", errors, "orders", orders)
            for p in orders:
                self.assertGreater(p, 0.9)
                self.assertLess(p, 1.1)

    def test_iqn_ils_needs_fewer_iterations_than_aitken(self):
        means = {}
        for kind in ("aitken", "iqn-ils"):
            run, _, _ = self.run_implicit(100, 0.01, kind)
            iterations = run.read("fluid", "/coupling/iterations")[1:]
            means[kind] = float(np.mean(iterations))
            self.assertTrue((iterations >= 1).all())
        print("mean iterations per step at m_a/m = 100:", means)
        self.assertLess(means["iqn-ils"], means["aitken"])

    def test_extrapolated_first_iterate_saves_iterations(self):
        # coupling.implicit.extrapolation_order 1 starts each step from the loads
        # extrapolated linearly: the same converged solution, fewer iterations.
        # Order 2 and the "accepted_loads" base change only the first iterate:
        # the same converged solution too.
        means = {}
        for order, base in ((0, "fluid_loads"), (1, "fluid_loads"), (2, "fluid_loads"), (1, "accepted_loads")):
            c, m_a, K = case(10, 0.01, "implicit", {"type": "constant", "relaxation": 0.05})
            c["coupling"]["implicit"]["extrapolation_order"] = order
            c["coupling"]["implicit"]["extrapolation_base"] = base
            run = harness.run_case(self, c)
            self.assertEqual(run.returncode, 0, run.stderr)
            y = run.read("structure", "/interface/payload_position")
            exact = implicit_recurrence(m_a, K, 0.01, 100)
            self.assertLess(np.max(np.abs(y - exact)), 1e-8 * np.max(np.abs(exact)), (order, base))
            means[(order, base)] = float(np.mean(run.read("fluid", "/coupling/iterations")[1:]))
        print("mean iterations per step by extrapolation order and base:", means)
        self.assertLess(means[(1, "fluid_loads")], means[(0, "fluid_loads")])


class AddedMassStabilisation(unittest.TestCase):
    def test_exact_added_mass_gives_the_monolithic_response(self):
        for ratio in (10, 100):
            c, m_a, K = case(ratio, 0.01, added_mass=ratio * M / AREA)
            run = harness.run_case(self, c)
            self.assertEqual(run.returncode, 0, run.stderr)
            y = run.read("structure", "/interface/payload_position")
            exact = explicit_recurrence(m_a, K, 0.01, 100)
            self.assertLess(np.max(np.abs(y - exact)), 1e-9 * np.max(np.abs(exact)))

    def test_overestimate_is_stable_and_converges(self):
        errors = []
        for dt in (0.01, 0.005, 0.0025):
            c, m_a, K = case(100, dt, added_mass=2 * 100 * M / AREA, t_end=2.0)
            run = harness.run_case(self, c)
            self.assertEqual(run.returncode, 0, run.stderr)
            t = run.read("structure", "/time")
            y = run.read("structure", "/interface/payload_position")
            errors.append(np.max(np.abs(y - continuous(m_a, K, t))))
        orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
        print("overestimated added mass: errors", errors, "orders", orders)
        amplitude = V0 / math.sqrt(K / (M + m_a))
        self.assertLess(errors[-1], 0.25 * amplitude)  # bounded: no growth, no blow-up
        for p in orders:  # the consistency error is first order in dt
            self.assertGreater(p, 0.8)


class Checkpoint(unittest.TestCase):
    def check(self, structure, t_end=0.2, dt=0.01):
        c = {"run": {"t_end_s": t_end, "dt_max_s": dt}, "coupling": {"scheme": "implicit", "timeout_s": 30},
             "fluid": {"executable": REPEAT_PEER, "amplitude_pa": 20.0}, "structure": structure}
        run = harness.run_case(self, c)
        self.assertEqual(run.returncode, 0, run.stderr + run.log("fluid"))
        self.assertIn("got BYE after %d steps" % round(t_end / dt), run.log("fluid"))

    def test_rigid_canopy_repeats_a_step_bit_for_bit(self):
        self.check(harness.oscillator_case(0.01)["structure"])

    def test_msd_structure_repeats_a_step_bit_for_bit(self):
        import json
        with open(os.path.join(harness.ROOT, "configs", "c9_free_fall.json")) as f:
            structure = json.load(f)["structure"]
        self.check(structure, t_end=0.05, dt=1e-3)

    def test_prescribed_shape_repeats_a_step_bit_for_bit(self):
        self.check({"executable": "prescribed-shape", "law": "inflating_cap", "length_m": 2.0, "nodes": 9,
                    "half_angle_start_deg": 10, "half_angle_end_deg": 80, "ramp_start_s": 0, "ramp_end_s": 0.2})

    def test_fluid_repeats_a_step_bit_for_bit(self):
        # The fluid (grid, flow, loads) against a structure peer that repeats its
        # STATE; constant relaxation 1 hands the fluid's answers on unchanged.
        c = {"run": {"t_end_s": 0.002, "dt_max_s": 2e-4},
             "coupling": {"scheme": "implicit", "timeout_s": 60,
                          "implicit": {"min_iterations": 5, "max_iterations": 5, "on_max_iterations": "warn",
                                       "acceleration": {"type": "constant", "relaxation": 1.0}}},
             "fluid": {"executable": "fluid", "density_kg_per_m3": 1.225, "kinematic_viscosity_m2_per_s": 1.5e-5,
                       "grid": {"cells_around": 40, "cells_out": 30, "first_cell_m": 0.02,
                                "far_field_radius_m": 20}},
             "structure": {"executable": REPEAT_STRUCTURE_PEER, "length_m": 2.1336, "half_angle_deg": 60,
                           "nodes": 25, "velocity_m_per_s": -2.0}}
        run = harness.run_case(self, c)
        self.assertEqual(run.returncode, 0, run.stderr + run.log("structure"))
        self.assertIn("10 steps, repeats identical", run.log("structure"))


if __name__ == "__main__":
    unittest.main()
