"""ISO 2631-1 comfort on a road run, shared by `seatvib comfort` / `report` and `seatvib sweep`:
the evaluated channels and the actuator and stroke summary of a closed-loop record
(docs/controller.md section 6, bars B6 and B7)."""

from __future__ import annotations

import numpy as np

from .interface import ACTUATORS

# (label, signal, ISO 2631-1 weighting, key of the B6 channels in the sweep table or None)
CHANNELS = [
    ("seat (sprung mass)", "seat_az", "Wk", None),
    ("seat contact vertical", "z1_ddot", "Wk", "seat_z"),
    ("seat contact fore-aft", "x1_ddot", "Wd", "seat_x"),
    ("seat contact pitch", "theta1_ddot", "We", None),
    ("head vertical", "head_az", "Wk", "head_z"),
    ("head fore-aft", "head_ax", "Wd", "head_x"),
    ("head pitch", "theta2_ddot", "We", "head_pitch"),
]
# the channels of bar B6: (key, plant output, weighting)
B6_CHANNELS = [(key, signal, weighting) for _, signal, weighting, key in CHANNELS if key]


def actuator_summary(closed, i0: int) -> dict:
    """Bar B7's quantities of a closed-loop record from sample i0 on: peak and rms of |Fx|, |Fz|,
    |My| ({"Fz": {"peak", "rms"}, ...}) and the peak relative vertical stroke |z1 - seat_z| in m
    ("stroke_z_peak_m")."""
    out = {}
    for k in ACTUATORS:
        x = closed[k][i0:]
        out[k] = {"peak": float(np.max(np.abs(x))), "rms": float(np.sqrt(np.mean(x * x)))}
    out["stroke_z_peak_m"] = float(np.max(np.abs(closed["z1"][i0:] - closed["seat_z"][i0:])))
    return out
