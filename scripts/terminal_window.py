"""The window of a released drop's terminal numbers (scripts/summarize,
scripts/design_numbers.py; docs/design-cases.md, "Terminal numbers").

A breathing canopy's descent rate, drag and diameter oscillate; their values
at one instant, or over a fraction of a breath, are samples of that
oscillation, not terminal values. The window:

* starts no earlier than SETTLE_S after the first full opening (the first
  maximum of the canopy volume beyond 1.2 times the initial; the run's start
  where there is none);
* steady: the last STEADY_S, when the descent rate over it varies by less
  than STEADY_TOLERANCE of its mean (a breathing that has died away);
* breathing: otherwise, the last MAX_PERIODS (at least MIN_PERIODS) whole periods of the
  canopy's projected diameter, each from one upward crossing of its mean to the
  next (a crossing counts once the diameter has left a band of a quarter of its
  standard deviation about the mean, so that noise does not count as breaths;
  the descent rate and the force swing twice a breath, the diameter once);
* otherwise there is no terminal value: the run is too short, or still
  changing, and the reason says which.
"""
import numpy as np

SETTLE_S = 1.0
MIN_PERIODS = 3
MAX_PERIODS = 6
STEADY_S = 2.0
STEADY_TOLERANCE = 0.01


def first_full_opening(t, volume):
    """The time of the first maximum of the canopy volume beyond 1.2 times the initial, or None."""
    for i in range(1, len(t) - 1):
        if volume[i] >= volume[i - 1] and volume[i] > volume[i + 1] and volume[i] > 1.2 * volume[0]:
            return float(t[i])
    return None


def upward_crossings(t, x):
    """Times where x - mean(x) rises through zero after having been below -h, h = sd / 4."""
    d = x - x.mean()
    h = 0.25 * d.std()
    crossings, armed = [], False
    for i in range(1, len(d)):
        if d[i] < -h:
            armed = True
        if armed and d[i - 1] < 0.0 <= d[i]:
            # linear interpolation of the crossing between the two records
            crossings.append(t[i - 1] + (t[i] - t[i - 1]) * (-d[i - 1]) / (d[i] - d[i - 1]))
            armed = False
    return np.array(crossings)


def terminal_window(t, rate, diameter, t_open):
    """{"start_s", "end_s", "periods", "period_s"} of the window over which the terminal
    numbers are means, or {"reason": text} when the run has none (module docstring).
    rate: the descent rate (positive down) [m/s], diameter: the canopy's projected
    diameter [m], at times t [s]; t_open: the first full opening [s] or None."""
    t, rate, diameter = np.asarray(t, float), np.asarray(rate, float), np.asarray(diameter, float)
    start = (t_open if t_open is not None else float(t[0])) + SETTLE_S
    after = t >= start
    if after.sum() < 3:
        return {"reason": "too short: the run ends %.2f s after the first full opening; a terminal value needs "
                          "%d breathing periods or %.0f s of steady descent after %.0f s more" %
                          (t[-1] - start + SETTLE_S, MIN_PERIODS, STEADY_S, SETTLE_S)}
    ts, rs = t[after], rate[after]
    steady = None
    if ts[-1] - ts[0] >= STEADY_S:
        last = ts >= ts[-1] - STEADY_S
        mean = abs(rs[last].mean())
        steady = np.ptp(rs[last]) / mean if mean > 0 else np.inf
        if steady < STEADY_TOLERANCE:
            return {"start_s": float(ts[-1] - STEADY_S), "end_s": float(ts[-1]), "periods": 0, "period_s": None}
    up = upward_crossings(ts, diameter[after])
    if len(up) > MIN_PERIODS:
        k = min(MAX_PERIODS, len(up) - 1)
        return {"start_s": float(up[-1 - k]), "end_s": float(up[-1]), "periods": k,
                "period_s": float((up[-1] - up[-1 - k]) / k)}
    if steady is not None:
        return {"reason": "still changing: fewer than %d breathing periods after the first full opening + %.0f s, "
                          "and the descent rate varies by %.1f %% over the last %.0f s" %
                          (MIN_PERIODS, SETTLE_S, 100 * steady, STEADY_S)}
    return {"reason": "too short: %.2f s after the first full opening + %.0f s, fewer than %d breathing periods "
                      "and less than %.0f s of descent" % (ts[-1] - ts[0], SETTLE_S, MIN_PERIODS, STEADY_S)}


def window_mean(t, x, window):
    """Time-weighted mean and standard deviation of x over the window's [start_s, end_s]."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    m = (t >= window["start_s"]) & (t <= window["end_s"])
    tm, xm = t[m], x[m]
    if len(tm) < 2:
        return float(xm.mean()), 0.0
    w = np.gradient(tm)
    mean = float(np.sum(w * xm) / np.sum(w))
    return mean, float(np.sqrt(np.sum(w * (xm - mean) ** 2) / np.sum(w)))
