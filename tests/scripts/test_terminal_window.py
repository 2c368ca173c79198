"""scripts/terminal_window.py on made-up descents whose answers are known: a
canopy breathing at 0.8 Hz (its diameter once a breath, its descent rate twice),
one whose breathing has died away, one still speeding up, and a run that ends
too soon after its opening.
"""
import os
import sys
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from terminal_window import first_full_opening, terminal_window, window_mean  # noqa: E402

T = np.arange(0.0, 10.4 + 1e-9, 1e-3)
F = 0.8  # breaths per second


class TerminalWindow(unittest.TestCase):
    def test_breathing_takes_whole_periods(self):
        diameter = 2.9 + 0.3 * np.sin(2 * np.pi * F * T)
        rate = 5.5 + 0.4 * np.sin(4 * np.pi * F * T + 0.3)
        w = terminal_window(T, rate, diameter, 0.8)
        self.assertEqual(w["periods"], 6)
        self.assertAlmostEqual(w["period_s"], 1 / F, delta=1e-6)
        # upward crossings of the diameter's mean over the part after the opening + 1 s, near
        # k / F (that mean is not 2.9 to the last digit): the last six periods, from near 2.5 to near 10 s
        self.assertAlmostEqual(w["end_s"] - w["start_s"], 6 / F, delta=1e-6)
        self.assertAlmostEqual(w["start_s"], 2.5, delta=0.01)
        mean, sd = window_mean(T, rate, w)
        self.assertAlmostEqual(mean, 5.5, delta=1e-6)  # whole periods: the oscillation averages out
        self.assertAlmostEqual(sd, 0.4 / np.sqrt(2), delta=1e-4)

    def test_steady_descent_takes_the_last_two_seconds(self):
        rate = 6.0 - 1.5 * np.exp(-T / 0.5)  # breathing died away, within 1e-6 of 6 m/s by 8 s
        diameter = 2.9 + 0.3 * np.exp(-T) * np.sin(2 * np.pi * F * T)
        w = terminal_window(T, rate, diameter, 0.8)
        self.assertEqual(w["periods"], 0)
        self.assertAlmostEqual(w["start_s"], 8.4, delta=1e-9)
        self.assertAlmostEqual(window_mean(T, rate, w)[0], 6.0, delta=1e-5)

    def test_a_descent_still_changing_has_none(self):
        rate = 4.0 + 0.2 * T  # speeding up, no breathing
        w = terminal_window(T, rate, np.full_like(T, 2.9), 0.8)
        self.assertIn("still changing", w["reason"])

    def test_three_seconds_is_too_short(self):
        short = T <= 3.0
        diameter = 2.9 + 0.3 * np.sin(2 * np.pi * F * T[short])
        w = terminal_window(T[short], 5.5 + 0.4 * np.sin(4 * np.pi * F * T[short]), diameter, 0.77)
        self.assertIn("too short", w["reason"])

    def test_first_full_opening_is_the_first_volume_maximum_beyond_one_fifth_more(self):
        volume = 4.0 + 2.0 * np.sin(np.pi * T / 1.5) ** 2  # first maximum at 0.75 s, 6.0 > 1.2 x 4.0
        self.assertAlmostEqual(first_full_opening(T, volume), 0.75, delta=1e-3)
        self.assertIsNone(first_full_opening(T, np.full_like(T, 4.0)))


if __name__ == "__main__":
    unittest.main()
