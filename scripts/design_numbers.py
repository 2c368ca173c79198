"""The parachute designer's numbers of a run, against the design manual.

Used by scripts/summarize and scripts/plot. Definitions (Knacke, Parachute
Recovery Systems Design Manual, NWC TP 6575, 1991, ch. 5; docs/design-cases.md):

* S0 = pi D0^2 / 4, the constructed area (D0 = structure.constructed_diameter_m).
* Projected diameter D_p = 2 max_k r_k, the canopy's largest radius [m].
* Fill time t_f: from line stretch (the run's start) to the first maximum of the
  projected area: the first record where S_p is the largest within 0.02 s either
  side and at least 90 % of the run's largest S_p [s]. Fill constant n = t_f V / D0
  with V the speed at line stretch (Knacke Table 5-6: n = 8 for flat circular).
* Towed (infinite mass, constant speed V): steady drag F_s = the mean load-cell
  force over the last 30 % of the run; C_x = F_max / F_s (Knacke Table 5-1: about
  1.7 for flat circular); C_D0 = F_s / (q S0), q = rho V^2 / 2.
* Released (a drop or a deployment at speed), runs with a terminal window
  (scripts/terminal_window.py: whole breathing periods after the first full
  opening, or a steady descent): terminal rate V_t = the mean descent rate over
  it; C_D0 = 2 W / (rho V_t^2 S0), W the whole system's weight (Knacke
  0.75-0.80); D_p / D0, its mean and standard deviation over the window (Knacke
  0.64-0.70); the time after which the descent rate stays within 10 % of V_t. For
  any run, the equilibrium rate of Knacke's C_D0 0.775, V_eq = sqrt(2 W / (rho
  0.775 S0)), and a deployment's first time within 10 % of it.
* Pflanz's finite-mass method (Knacke section 5.5): with the drag area growing as
  (t / t_f)^j over the fill (j = 2 for solid cloth) and gravity neglected,
  m dv/dt = -rho v^2 (C_D S)(t) / 2 integrates to v / V = 1 / (1 + tau^(j+1) / (A (j+1))),
  tau = t / t_f, with the ballistic parameter A = 2 m / (C_D0 S0 rho V t_f). The force
  ratio X(tau) = tau^j (v / V)^2 is largest at tau* = (j (j+1) A / (j+2))^(1/(j+1))
  when tau* < 1, where X1 = tau*^j ((j+2) / (2 j + 2))^2, else at tau = 1, where
  X1 = 1 / (1 + 1 / (A (j+1)))^2. The opening force F = C_D0 S0 q X1; the manual
  multiplies by C_x for the overinflation the method leaves out.
"""
import json
import os

import h5py
import numpy as np

from run_air import case_key
from terminal_window import first_full_opening, terminal_window, window_mean

KNACKE_FLAT_CIRCULAR = {"cd0": (0.75, 0.80), "dp_d0": (0.64, 0.70), "cx": 1.7, "n": 8.0}


def read_case(run_dir):
    with open(os.path.join(run_dir, "case.json")) as f:
        return json.load(f)


def pflanz_x1(A, j=2.0):
    """Pflanz's force reduction factor X1 for ballistic parameter A and growth exponent j."""
    tau = (j * (j + 1.0) * A / (j + 2.0)) ** (1.0 / (j + 1.0))
    if tau < 1.0:
        return tau ** j * ((j + 2.0) / (2.0 * j + 2.0)) ** 2
    return 1.0 / (1.0 + 1.0 / (A * (j + 1.0))) ** 2


def fill_time(t, projected_area, window=0.02):
    """First maximum of the projected area (module docstring); None if it never peaks."""
    target = 0.9 * projected_area.max()
    for k in range(1, len(t) - 1):
        if projected_area[k] < target:
            continue
        near = (t >= t[k] - window) & (t <= t[k] + window)
        if projected_area[k] >= projected_area[near].max() and t[k] + window <= t[-1]:
            return float(t[k] - t[0]), k
    return None, None


def design_numbers(run_dir):
    case = read_case(run_dir)
    st = case.get("structure", {})
    if "constructed_diameter_m" not in st:
        return {}
    d0 = float(st["constructed_diameter_m"])
    s0 = np.pi * d0 * d0 / 4.0
    with h5py.File(os.path.join(run_dir, "structure.h5"), "r") as f:
        t = np.array(f["/time"])
        force = np.array(f["/payload/force"])
        v = np.array(f["/payload/velocity"])
        cx = np.array(f["/structure/canopy/x"])
        volume = np.array(f["/structure/canopy/volume"])
        mass = float(np.array(f["/structure/model/node_mass"]).sum() * st.get("gores", 28))
        gravity = float(case_key(st, "gravity_m_per_s2", 9.80665))
    rho = None
    fluid_file = os.path.join(run_dir, "fluid.h5")
    if os.path.exists(fluid_file):
        with h5py.File(fluid_file, "r") as f:
            if "/forces" in f and "density_kg_m3" in f["/forces"].attrs:
                rho = float(f["/forces"].attrs["density_kg_m3"])
    if rho is None:
        rho = float(case_key(case.get("fluid", {}), "density_kg_per_m3", 1.225))
    n = min(len(t), len(force), len(cx), len(volume))
    t, force, v, cx, volume = t[:n], force[:n], v[:n], cx[:n], volume[:n]
    towed = st.get("support") == "towed"
    speed = abs(float(case_key(st, "tow_velocity_m_per_s", case_key(st, "initial_velocity_m_per_s", 0.0))))
    dp = 2.0 * cx.max(axis=1)
    out = {"constructed_area_m2": s0, "system_mass_kg": mass, "air_density_kg_m3": rho,
           "speed_at_line_stretch_m_s": speed}
    k = int(np.argmax(force))
    out["opening_force_n"], out["opening_force_time_s"] = float(force[k]), float(t[k] - t[0])
    tf, kf = fill_time(t, np.pi * dp ** 2 / 4.0)
    out["fill_time_s"] = tf
    if tf is not None and speed > 0:
        out["fill_constant_n"] = tf * speed / d0
    if towed and speed > 0:
        q = 0.5 * rho * speed * speed
        steady = t >= t[0] + 0.7 * (t[-1] - t[0])
        f_s = float(force[steady].mean())
        out["steady_drag_n"] = f_s
        out["cd0_towed"] = f_s / (q * s0)
        out["opening_force_coefficient_cx"] = float(force[k]) / f_s
        out["dp_d0_steady"] = float(dp[steady].mean() / d0)
        return out
    window = terminal_window(t, -v, dp, first_full_opening(t, volume))
    vt = window_mean(t, -v, window)[0] if "reason" not in window else 0.0
    # The run's own terminal numbers need a window of whole breaths or steady descent.
    if vt > 0:
        out["terminal_rate_m_s"] = vt
        out["cd0_terminal"] = 2.0 * mass * gravity / (rho * vt * vt * s0)
        out["dp_d0_terminal"], out["dp_d0_terminal_sd"] = (x / d0 for x in window_mean(t, dp, window))
        off = np.where(np.abs(-v / vt - 1.0) > 0.1)[0]
        if len(off) and off[-1] + 1 < n:
            out["time_to_within_10pct_of_terminal_s"] = float(t[off[-1] + 1] - t[0])
    # The equilibrium rate of Knacke's C_D0 (0.775), for a run too short to settle.
    v_eq = np.sqrt(2.0 * mass * gravity / (rho * np.mean(KNACKE_FLAT_CIRCULAR["cd0"]) * s0))
    out["equilibrium_rate_knacke_m_s"] = float(v_eq)
    below = np.where(-v <= 1.1 * v_eq)[0]
    if speed > 1.1 * v_eq and len(below):
        out["time_to_within_10pct_of_equilibrium_s"] = float(t[below[0]] - t[0])
    if speed > 0 and tf:
        q = 0.5 * rho * speed * speed
        cd0 = out.get("cd0_terminal", np.mean(KNACKE_FLAT_CIRCULAR["cd0"]))
        a_model = 2.0 * mass / (cd0 * s0 * rho * speed * tf)
        out["pflanz_ballistic_parameter"] = a_model
        out["pflanz_x1"] = pflanz_x1(a_model)
        out["pflanz_force_n"] = cd0 * s0 * q * pflanz_x1(a_model)
        # The manual's own inputs: C_D0 0.775, t_f = 8 D0 / V, force x C_x 1.7.
        cd0_k, tf_k = np.mean(KNACKE_FLAT_CIRCULAR["cd0"]), KNACKE_FLAT_CIRCULAR["n"] * d0 / speed
        a_k = 2.0 * mass / (cd0_k * s0 * rho * speed * tf_k)
        out["pflanz_knacke_inputs_x1"] = pflanz_x1(a_k)
        out["pflanz_knacke_force_n"] = cd0_k * s0 * q * pflanz_x1(a_k) * KNACKE_FLAT_CIRCULAR["cx"]
    return out
