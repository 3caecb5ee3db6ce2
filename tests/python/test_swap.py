"""Swapping the vehicle: a tiny seat-port FMU from another exporter (PythonFMU, from PyPI) drives
the unchanged plant and controller FMUs.

The vehicle (tests/python/swap_vehicle/sine_seat.py, built at test time with
``pythonfmu build -f``) is a single seat mass on a spring-damper over a sine road, the
occupant's vertical load acting on the mass. Checks:

* it passes the seat-port check (its outputs' dependencies are undeclared: a warning);
* the demo accepts it as ``--vehicle PATH.fmu`` and runs (no road parameters: its own sine);
* the two-way coupling is right: the co-simulation (seatvib.system, Gauss-Seidel) of that seat
  + the body (+ the controller) converges at first order in h to the same system assembled as
  one state space in scipy (seatvib.monolithic), and that reference differs from the one with
  the seat load cut (the seat driven by the road alone) by far more than the co-simulation
  error, so the plant's load does reach the vehicle, with the right sign.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from support import REPO, rel_err
from seatvib import monolithic, system

SWAP_DIR = Path(__file__).resolve().parent / "swap_vehicle"
SCRIPT = SWAP_DIR / "sine_seat.py"
# the tiny vehicle's parameters (its defaults; 10 RK4 sub-steps are plenty at h <= 1 ms)
SEAT = {"seat_mass": 20.0, "seat_stiffness": 20000.0, "seat_damping": 800.0,
        "road_amplitude": 0.01, "road_frequency": 2.0}
PARAMS = dict(SEAT, substeps=10)
CHANNELS = ["seat_z", "seat_vz", "z1", "theta1", "theta2", "s3", "seat_Fz", "Fz"]
DURATION = 2.0


@pytest.fixture(scope="module")
def swap_fmu(tmp_path_factory, plant_fmu, controller_fmu) -> Path:
    try:
        import pythonfmu  # noqa: F401
    except ImportError:
        pytest.fail("pythonfmu is not installed: add `pythonfmu==0.7.0` to scripts/requirements.txt "
                    "and run `bash scripts/setup.sh`")
    out = tmp_path_factory.mktemp("swap_fmu")
    proc = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(SCRIPT), "-d", str(out)],
                          capture_output=True, text=True, timeout=120)
    fmu = out / "SineSeat.fmu"
    assert proc.returncode == 0 and fmu.is_file(), f"pythonfmu build failed:\n{proc.stdout}\n{proc.stderr}"
    return fmu


def tiny_vehicle() -> monolithic.Vehicle:
    """The SineSeat equations (sine_seat.py's docstring) as a monolithic.Vehicle: state
    [z, z'], road input [r, r']."""
    m, k, c = SEAT["seat_mass"], SEAT["seat_stiffness"], SEAT["seat_damping"]
    a, w = SEAT["road_amplitude"], 2 * math.pi * SEAT["road_frequency"]
    C_s = np.zeros((6, 2))
    C_s[1, 0] = 1.0  # seat_z = z
    C_s[4, 1] = 1.0  # seat_vz = z'
    return monolithic.Vehicle(
        A=np.array([[0.0, 1.0], [-k / m, -c / m]]),
        B_r=np.array([[0.0, 0.0], [k / m, c / m]]),
        B_L=np.array([[0.0, 0.0, 0.0], [0.0, 1.0 / m, 0.0]]),
        C_s=C_s, state_names=["z", "z_dot"],
        road=lambda t: np.column_stack([a * np.sin(w * np.asarray(t)), a * w * np.cos(w * np.asarray(t))]))


def errors(run, ref) -> dict[str, float]:
    s = monolithic.sample(ref, run.t)
    return {n: rel_err(run[n], s[n]) for n in CHANNELS if np.max(np.abs(s[n])) > 0}


@pytest.mark.timeout(60)
def test_the_pythonfmu_vehicle_implements_the_seat_port(swap_fmu):
    port = system.check_seat_port(swap_fmu)
    assert port.model_identifier == "SineSeat"
    assert port.accelerations == ["seat_ax", "seat_az", "seat_pitch_acc"]
    # PythonFMU writes no dependencies: accepted, with a warning per seat-motion output
    assert len(port.warnings) == 6, port.warnings
    import fmpy

    md = fmpy.read_model_description(str(swap_fmu))
    assert md.generationTool.startswith("PythonFMU"), md.generationTool


@pytest.mark.timeout(120)
def test_the_demo_accepts_it_as_vehicle_path(swap_fmu, tmp_path):
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "demo.py"), "--vehicle", str(swap_fmu),
                           "--duration", "2", "--out", str(tmp_path), "--no-plots"],
                          capture_output=True, text=True, timeout=110, cwd=REPO)
    print(proc.stdout[-3000:])
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "SineSeat" in proc.stdout and "own excitation" in proc.stdout
    summary = json.loads((tmp_path / "demo_summary.json").read_text())
    assert summary["finite"] and summary["vehicle"] == "SineSeat"
    rows = {r["signal"]: r for r in summary["rows"]}
    assert rows["seat_az"]["rms_open"] > 0.1  # the sine road moves the seat
    assert rows["Fz"]["rms_closed"] > 1.0 and rows["Fz"]["rms_open"] == 0.0


@pytest.mark.timeout(150)
@pytest.mark.parametrize("closed_loop", [False, True], ids=["open_loop", "closed_loop"])
def test_coupling_converges_to_the_monolithic_tiny_system(swap_fmu, controller_fmu, closed_loop):
    body = monolithic.Body.from_reference()
    K = monolithic.controller_gain(controller_fmu) if closed_loop else np.zeros((3, 10))
    coupled = monolithic.Monolithic(tiny_vehicle(), body, K)
    ref = coupled.simulate(DURATION, dt=1e-4)
    cut_vehicle = tiny_vehicle()
    cut_vehicle.B_L = np.zeros_like(cut_vehicle.B_L)  # seat driven by the road only
    ref_cut = monolithic.Monolithic(cut_vehicle, body, K).simulate(DURATION, dt=1e-4)

    errs = {}
    for h in (1e-3, 5e-4):
        run = system.simulate(swap_fmu, DURATION, h, closed_loop=closed_loop, vehicle_params=PARAMS)
        assert all(np.all(np.isfinite(run[n])) for n in run.names)
        errs[h] = errors(run, ref)
        print(f"h = {h:g}: " + ", ".join(f"{k} {v:.2e}" for k, v in errs[h].items()))
    worst = {h: max(e.values()) for h, e in errs.items()}
    order = math.log2(worst[1e-3] / worst[5e-4])
    # the load lag on the 20 kg seat (c_z / m = 108 /s) dominates: about 11 % at 1 ms, 5 % at 0.5 ms
    print(f"worst relative error {worst}, observed order {order:.3f}")
    assert worst[5e-4] < 0.08
    assert 0.85 < order < 1.2, "Gauss-Seidel with zero-order-hold coupling is first order"
    # the plant's seat load reaches the vehicle: cutting it changes the answer far more than the
    # co-simulation error (z1 and the seat motion of the coupled reference vs the cut one)
    s = monolithic.sample(ref, ref["time"])
    cut_effect = max(float(np.max(np.abs(ref_cut[n] - s[n])) / np.max(np.abs(s[n])))
                     for n in ("seat_z", "z1", "seat_Fz"))
    print(f"effect of cutting the seat load: {cut_effect:.3f}")
    assert cut_effect > 5 * worst[5e-4]
    # direction: in the coupled system the body's load makes the seat move less than the road
    # alone would (the occupant's mass loads the seat spring): check the co-simulation sides
    # with the coupled reference, not with the cut one
    run = system.simulate(swap_fmu, DURATION, 5e-4, closed_loop=closed_loop, vehicle_params=PARAMS)
    c = monolithic.sample(ref_cut, run.t)
    k = monolithic.sample(ref, run.t)
    assert np.max(np.abs(run["seat_z"] - k["seat_z"])) < 0.2 * np.max(np.abs(run["seat_z"] - c["seat_z"]))
    # energy: the work the body's load does on the seat over the run (negative: the seat feeds
    # the body, whose dampers dissipate it) has the reference's sign and size; it is phase
    # sensitive, so the one-step load lag shows more here than in the displacements
    w_run = float(np.sum(run["seat_Fz"][:-1] * np.diff(run["seat_z"])))
    w_ref = float(np.sum(k["seat_Fz"][:-1] * np.diff(k["seat_z"])))
    print(f"work of the seat load on the seat: co-simulation {w_run:.4f} J, reference {w_ref:.4f} J")
    assert abs(w_ref) > 1e-3 and np.sign(w_run) == np.sign(w_ref)
    assert abs(w_run - w_ref) < 0.4 * abs(w_ref)
