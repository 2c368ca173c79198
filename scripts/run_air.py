"""The air density of a run, for scripts/plot and scripts/summarize.

The density the fluid recorded (fluid.h5, /air density_kg_m3; docs/OUTPUT.md),
else the case's (case.json: air.density_kg_per_m3, then the deprecated
fluid.density_kg_per_m3), else the standard sea level 1.225 kg/m^3. Case keys
are read in their current spelling or the deprecated one (case_key).
"""
import json
import os

import h5py

SEA_LEVEL = 1.225  # kg/m^3


# current spelling -> spelling before the "_per_" convention (common/src/key_spellings.cpp)
OLD_SPELLING = {"density_kg_per_m3": "density_kg_m3", "initial_velocity_m_per_s": "initial_velocity_m_s",
                "tow_velocity_m_per_s": "tow_velocity_m_s", "gravity_m_per_s2": "gravity_m_s2"}


def case_key(section, key, default=None):
    """section[key] in its current spelling, else in its deprecated one, else default."""
    if key in section:
        return section[key]
    return section.get(OLD_SPELLING.get(key, key), default)


def run_density(run_dir):
    try:
        with h5py.File(os.path.join(run_dir, "fluid.h5"), "r") as f:
            return float(f["/air"].attrs["density_kg_m3"])
    except (OSError, KeyError):
        pass
    try:
        with open(os.path.join(run_dir, "case.json")) as f:
            case = json.load(f)
    except (OSError, ValueError):
        return SEA_LEVEL
    return float(case_key(case.get("air", {}), "density_kg_per_m3",
                          case_key(case.get("fluid", {}), "density_kg_per_m3", SEA_LEVEL)))
