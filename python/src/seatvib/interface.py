"""The FMUs' interface by name: model identifiers, variable names in the order the masters use
them, and the vehicle FMUs' enumeration items. The one definition of these lists for the
package (and for the Python tests, which import them from here); nothing in this module needs
fmpy.
"""

from __future__ import annotations

import json
from importlib import resources


def _data(name: str) -> dict:
    """A JSON file of seatvib/data/, generated from the Rust sources (see its generated_by)."""
    return json.loads(resources.files("seatvib").joinpath("data", name).read_text(encoding="utf-8"))


# the seat port and the actuator port, defined once in crates/fmu-shared/src/ports.rs
_PORTS = _data("ports.json")


def _names(key: str) -> list[str]:
    return [m["name"] for m in _PORTS[key]]


def _shipped_fmus() -> list[tuple[str, str, str]]:
    """(model identifier, cargo package, role) of every shipped FMU, from seatvib/data/fmus.json:
    generated from modelDescription/fmus.txt, the one list of FMUs (the Rust packager and
    scripts/build_fmus.sh read it too); the test-only FMUs of the list are left out."""
    return [(f["id"], f["crate"], f["role"]) for f in _data("fmus.json")["fmus"] if f["shipped"]]


SHIPPED = _shipped_fmus()
FMU_IDS = tuple(fid for fid, _, _ in SHIPPED)
PLANT_ID = next(fid for fid, _, role in SHIPPED if role == "plant")
CONTROLLER_ID = next(fid for fid, _, role in SHIPPED if role == "controller")
VEHICLES = {role.split(":", 1)[1]: fid for fid, _, role in SHIPPED if role.startswith("vehicle:")}

# ---- the plant, SeatedBody5DOF ----------------------------------------------------------------
# its 26 parameters, in the order of its modelDescription (and of reference.json's parameters)
PARAMETERS = (
    "m1 m2 m3 J1 J2 d1x d1z nx nz hx hz vx vz ex ez kx kz ktheta kh kv cx cz ctheta ch cv g"
).split()
# two more parameters that change no dynamics, only where head_ax and head_az are taken: the head
# measurement point's forward and upward offsets from the head centre G2 in head axes (m; default
# 0 = G2). Declared after the outputs in the modelDescription.
HEAD_POINT_PARAMETERS = ["head_point_x", "head_point_z"]
MASS_PARAMETERS = ["m1", "m2", "m3", "J1", "J2"]
STIFFNESS_PARAMETERS = ["kx", "kz", "ktheta", "kh", "kv"]
DAMPING_PARAMETERS = ["cx", "cz", "ctheta", "ch", "cv"]

# inputs: seat motion w = [xs zs thetas xs' zs' thetas'] and actuator loads u = [Fx Fz My], in
# the order of the state-space input vector v = [w; u] (reference.json's Bw, Bu columns)
SEAT_INPUTS = _names("seat_motion")
SEAT_POSITIONS = SEAT_INPUTS[:3]
ACTUATORS = _names("actuator")
INPUTS = SEAT_INPUTS + ACTUATORS

# outputs: x = [q; q'] (no direct feedthrough), q'', head accelerations, seat loads
Q = ["x1", "z1", "theta1", "theta2", "s3"]
QD = [n + "_dot" for n in Q]
STATES = Q + QD
ACCELERATIONS = [n + "_ddot" for n in Q]
HEAD = ["head_ax", "head_az"]
LOADS = _names("seat_loads")
PLANT_OUTPUTS = STATES + ACCELERATIONS + HEAD + LOADS

# ---- the controller, PolePlacementController --------------------------------------------------
# inputs: the plant's ten states and the seat displacements; outputs: ACTUATORS and these flags
CONTROLLER_INPUTS = STATES + SEAT_POSITIONS
SATURATED = [n + "_saturated" for n in ACTUATORS]
# calculated parameters: the designed gain K (3 x 10, row-major) and the achieved poles
GAIN_NAMES = [f"K[{r + 1},{c + 1}]" for r in range(3) for c in range(10)]
POLE_RE_NAMES = [f"cl_pole_re[{i + 1}]" for i in range(10)]
POLE_IM_NAMES = [f"cl_pole_im[{i + 1}]" for i in range(10)]

# ---- the seat port of a vehicle FMU (QuarterCarSeat, HalfCarSeat, any other) -------------------
SEAT_MOTION = SEAT_INPUTS  # its outputs: the plant's seat inputs, by the same names
SEAT_ACCELERATIONS = _names("seat_accelerations")  # optional outputs
SEAT_LOADS = LOADS  # its inputs: the plant's seat-load outputs
SEAT_PORT_UNITS = {
    m["name"]: m["unit"]
    for key in ("seat_motion", "seat_accelerations", "seat_loads")
    for m in _PORTS[key]
}
# relative strokes body - seat: name -> (plant output, seat displacement)
STROKES = {"stroke_x": ("x1", "seat_x"), "stroke_z": ("z1", "seat_z"),
           "stroke_pitch": ("theta1", "seat_pitch")}

# the road parameters of QuarterCarSeat and HalfCarSeat: Enumeration items, numbered from 1
ROAD_MODES = {1: "iso8608", 2: "sine", 3: "bump", 4: "external"}
ROAD_CLASSES = "ABCDEFGH"  # road_class item i + 1 is ISO 8608 class ROAD_CLASSES[i]


def road_class_item(road_class: str) -> int:
    """The `road_class` Enumeration item (1 ... 8) of an ISO 8608 class letter A ... H."""
    letter = str(road_class).strip().upper()
    if len(letter) != 1 or letter not in ROAD_CLASSES:
        raise ValueError(f"ISO 8608 road class must be one of {', '.join(ROAD_CLASSES)}, got {road_class!r}")
    return ROAD_CLASSES.index(letter) + 1


def iso8608_road(road_class: str = "C", speed: float = 20.0, seed: int = 0) -> dict:
    """The vehicle FMUs' road parameters for an ISO 8608 road of `road_class` at `speed` m/s."""
    return {"road_mode": 1, "road_class": road_class_item(road_class), "speed": float(speed),
            "seed": int(seed)}
