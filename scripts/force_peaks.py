"""Force peaks of a coupled run's payload force (scripts/summarize, scripts/compare_runs).

A peak is a local maximum standing `prominence` [N] above the lowest force within
`window` [s] on either side: the first opening and the breathing peaks, not the
step-to-step ripple of the coupled force.
"""
import os

import h5py
import numpy as np


def force_peaks(t, force, prominence=10.0, window=0.15):
    """Local maxima standing `prominence` [N] above the lowest force within `window` [s] each side."""
    peaks = []
    for k in range(1, len(t) - 1):
        if not (force[k] >= force[k - 1] and force[k] > force[k + 1]):
            continue
        left = force[(t >= t[k] - window) & (t <= t[k])]
        right = force[(t >= t[k]) & (t <= t[k] + window)]
        if force[k] - left.min() >= prominence and force[k] - right.min() >= prominence:
            peaks.append((float(t[k]), float(force[k])))
    return peaks


def payload_force(run_dir):
    """/time [s] and /payload/force [N] of RUN_DIR/structure.h5, cut to their common length (a live file)."""
    with h5py.File(os.path.join(run_dir, "structure.h5"), "r") as f:
        t = np.array(f["/time"])
        force = np.array(f["/payload/force"])
    n = min(len(t), len(force))
    return t[:n], force[:n]
