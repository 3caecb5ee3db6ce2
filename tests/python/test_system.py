"""The coupled system vehicle -> plant <-> controller (issue 4): the vehicle FMUs, the SSP
packages, the masters, the convergence of the co-simulation to the monolithic model, the demo.

* Both vehicle FMUs validate clean with fmpy and implement the seat port (seat motion without
  direct feedthrough from the loads, declared).
* h-convergence (quarter car, closed loop, a half-cosine bump at 10 m/s): the Gauss-Seidel fmpy
  master (seatvib.system) against the monolithic state space of seatvib.monolithic (quarter-car
  equations and the FMU's start values, reference.json's A, Bu, Bw, the controller's reported
  K; scipy at 0.1 ms). Error = max over the channels of max_k |y(t_k) - y_ref(t_k)| /
  max |y_ref| (channels: seat and sprung-mass motion, the body's displacements, the actuator
  forces, the vertical seat load), at h = 4e-3, 2e-3, 1e-3, 5e-4: it must decrease
  monotonically with an observed order log2(e(h) / e(h/2)) in [0.8, 1.25] (zero-order-hold
  coupling of a Gauss-Seidel scheme is first order) and be below 10 % at 5e-4 (the worst
  channel is the seat load, a small difference of large spring, damper and actuator forces).
  The Jacobi scheme (what libcosim and ecos run, below) is checked the same way. Written to
  build/test-results/system_results.json.
* The masters agree. libcosim (libcosimpy, reading the .ssp), ecos (ecospy, reading the .ssp)
  and fmpy's own SSP runner (fmpy.ssp.simulation.simulate_ssp, with the workarounds documented
  in seatvib.ssp) are Jacobi masters: every FMU steps from the values the others had after the
  previous step (the plant gets the controller's force one step late). Each is compared with
  the fmpy master run with the same scheme (seatvib.system, scheme="jacobi"): the states agree
  to 1e-9 relative (round-off). The Gauss-Seidel and Jacobi schemes differ by their coupling
  delays, an O(h) difference (both converge to the monolithic model at first order, above):
  measured at h = 1e-3 and 5e-4 it must halve with h (order in [0.8, 1.25]) and be below 10 %
  at 1 ms (the Jacobi scheme's extra delay is one step on the actuator path; measured about
  4 %).
  (fmpy.simulate.simulate_fmu itself does not accept an .ssp: it reads it as an FMU and fails
  with "The FMU cannot be simulated on the current platform".)
* The demo runs in its short form (5 s of road) and writes its table and plots.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmpy
from fmpy.validation import validate_fmu

from support import REPO, RESULTS_DIR, STATES, merge_json, rel_err, require_fmu
from seatvib import monolithic, ssp, system
from seatvib.interface import SEAT_ACCELERATIONS, SEAT_MOTION
from seatvib.interface import VEHICLES as VEHICLE_IDS
# the convergence case: a 5 cm, 1 m half-cosine bump 5 m ahead at 10 m/s (t = 0.5 ... 0.6 s)
BUMP = {"road_mode": 3, "speed": 10.0, "bump_height": 0.05, "bump_length": 1.0, "bump_position": 5.0}
CONVERGENCE_H = [4e-3, 2e-3, 1e-3, 5e-4]
CONVERGENCE_T = 1.6
CHANNELS = ["seat_z", "seat_vz", "sprung_z", "z1", "theta1", "theta2", "s3", "z1_dot", "Fz", "Fx", "My",
            "seat_Fz"]
ORDER_BAND = (0.8, 1.25)


def path_of(key: str) -> Path:
    return require_fmu(VEHICLE_IDS[key])


@pytest.fixture(scope="module")
def plant_ctrl(plant_fmu, controller_fmu):
    return plant_fmu, controller_fmu


def write_result(key: str, value):
    merge_json(RESULTS_DIR / "system_results.json", {key: value})


# ---- the vehicle FMUs --------------------------------------------------------------------------


@pytest.mark.timeout(60)
@pytest.mark.parametrize("key", list(VEHICLE_IDS))
def test_vehicle_fmu_validates_clean_and_implements_the_seat_port(key):
    path = path_of(key)
    problems = validate_fmu(str(path))
    assert problems == [], f"fmpy.validation.validate_fmu({path.name}): {problems}"
    port = system.check_seat_port(path)
    assert port.model_identifier == VEHICLE_IDS[key]
    assert port.warnings == [], port.warnings
    assert port.accelerations == SEAT_ACCELERATIONS
    md = fmpy.read_model_description(str(path))
    deps = {u.variable.name: u.dependencies for u in md.outputs}
    for n in SEAT_MOTION:
        # No direct feedthrough from any input (an ME FMU lists its continuous states too).
        inputs = [d.name for d in deps[n] if d.causality == "input"]
        assert inputs == [], f"{n} must be declared without direct feedthrough, got {inputs}"
    # and it runs on its own in fmpy's simulate_fmu (its default: ISO 8608 class C, 20 m/s)
    res = fmpy.simulate_fmu(str(path), stop_time=1.0, step_size=1e-3, output=["seat_z", "seat_az"])
    assert np.all(np.isfinite(res["seat_z"])) and np.max(np.abs(res["seat_z"])) > 1e-4


@pytest.mark.timeout(30)
def test_a_fmu_without_the_seat_port_is_refused_naming_the_problem(plant_ctrl):
    plant, _ = plant_ctrl
    with pytest.raises(system.SeatPortError, match="seat_z has causality input, need output"):
        system.simulate(plant, 0.01)
    with pytest.raises(ValueError, match="no variables"):
        system.simulate("quarter", 0.01, vehicle_params={"no_such_parameter": 1.0})


# ---- SSP packages -----------------------------------------------------------------------------


@pytest.mark.timeout(60)
def test_ssp_files_for_each_vehicle_and_a_custom_one(tmp_path, plant_ctrl):
    plant, ctrl = plant_ctrl
    from fmpy.ssp.ssd import read_ssd

    for key in VEHICLE_IDS:
        path_of(key)
    assert ssp.main(["--out", str(tmp_path / "std")]) == 0
    custom_src = tmp_path / "MyVehicle.fmu"
    shutil.copy(path_of("quarter"), custom_src)
    assert ssp.main(["--vehicle", str(custom_src), "--out", str(tmp_path / "custom.ssp"), "--open-loop",
                     "--param", "vehicle.speed=15"]) == 0
    files = {"QuarterCarSeat": tmp_path / "std" / "QuarterCarSeat.ssp",
             "HalfCarSeat": tmp_path / "std" / "HalfCarSeat.ssp", "custom": tmp_path / "custom.ssp"}
    for label, f in files.items():
        assert f.is_file(), f
        ssd = read_ssd(str(f))  # validates against the SSP 1.0 schema
        comps = {c.name: c for c in ssd.system.elements}
        assert set(comps) == {"vehicle", "plant", "controller"}
        conns = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]
        assert sorted(conns) == sorted(ssp.connections()) and len(conns) == 25
        kinds = {(e.name, c.name): c.kind for e in ssd.system.elements for c in e.connectors}
        for a, b, c, d in conns:
            assert kinds[(a, b)] == "output" and kinds[(c, d)] == "input", (a, b, c, d)
        with zipfile.ZipFile(f) as z:
            names = set(z.namelist())
            src = comps["vehicle"].source
            assert src.startswith("resources/") and src in names
            assert z.read(comps["plant"].source) == plant.read_bytes()
            assert z.read(comps["controller"].source) == ctrl.read_bytes()
    assert ssp.read_parameters(files["custom"]) == {"vehicle": {"speed": 15.0}, "plant": {},
                                                    "controller": {"enabled": False}}
    assert ssp.read_parameters(files["HalfCarSeat"])["controller"] == {"enabled": True}
    # fmpy's simulate_fmu is no SSP runner: it takes the .ssp for an FMU without binaries
    # ("The FMU cannot be simulated on the current platform"); fmpy.ssp.simulation.simulate_ssp
    # is (test_three_masters_agree)
    with pytest.raises(Exception, match="cannot be simulated"):
        fmpy.simulate_fmu(str(files["QuarterCarSeat"]), stop_time=0.01)


# ---- convergence to the monolithic model ------------------------------------------------------


@pytest.mark.timeout(120)
def test_quarter_car_closed_loop_converges_to_the_monolithic_model_first_order(plant_ctrl):
    _, ctrl = plant_ctrl
    vfmu = path_of("quarter")
    mono = monolithic.quarter_car_system(vfmu, closed_loop=True, vehicle_params=BUMP, controller_fmu=ctrl)
    assert np.all(np.linalg.eigvals(mono.matrices()[0]).real < 0), "the coupled closed loop is stable"
    ref = mono.simulate(CONVERGENCE_T, dt=1e-4)
    tables = {}
    for scheme in system.SCHEMES:
        table = []
        for h in CONVERGENCE_H:
            run = system.simulate(vfmu, CONVERGENCE_T, h, closed_loop=True, vehicle_params=BUMP, scheme=scheme)
            s = monolithic.sample(ref, run.t)
            errs = {n: rel_err(run[n], s[n]) for n in CHANNELS}
            worst = max(errs, key=errs.get)
            table.append({"h": h, "error": errs[worst], "worst_channel": worst, "errors": errs})
        for a, b in zip(table, table[1:]):
            b["order"] = math.log2(a["error"] / b["error"])
        lines = [f"h = {r['h']:.0e}: error {r['error']:.3e} ({r['worst_channel']}; z1 {r['errors']['z1']:.3e})"
                 + (f", order {r['order']:.3f}" if "order" in r else "") for r in table]
        print(f"\nquarter car closed loop, {scheme} vs monolithic:\n  " + "\n  ".join(lines))
        tables[scheme] = table
    write_result("convergence_quarter_car_closed_loop", tables)
    for scheme, table in tables.items():
        errors = [r["error"] for r in table]
        assert all(b < a for a, b in zip(errors, errors[1:])), f"{scheme}: not monotone: {errors}"
        for r in table[1:]:
            assert ORDER_BAND[0] <= r["order"] <= ORDER_BAND[1], f"{scheme}: order {r['order']:.3f} at h = {r['h']}"
        assert errors[-1] < 0.1, f"{scheme}: {errors[-1]} at h = {CONVERGENCE_H[-1]}"


# ---- the masters agree ------------------------------------------------------------------------


OBSERVE = [f"plant.{n}" for n in STATES] + [f"vehicle.{n}" for n in SEAT_MOTION]


def require_masters():
    """libcosimpy and ecospy must be installed (scripts/requirements.txt); ecos's library needs
    Debian's libtbb12 (scripts/setup.sh)."""
    try:
        import libcosimpy.CosimExecution  # noqa: F401
    except ImportError as e:
        pytest.fail(f"libcosimpy is not installed ({e}): run `bash scripts/setup.sh`")
    try:
        import ecospy  # noqa: F401
    except ImportError as e:
        pytest.fail(f"ecospy is not installed ({e}): add `ecospy==0.7.2` to scripts/requirements.txt")
    except OSError as e:
        pytest.fail(f"ecospy's native library does not load ({e}): install Debian's libtbb12 "
                    "(scripts/setup.sh APT_PACKAGES)")


def jacobi_columns(run) -> dict[str, np.ndarray]:
    """The fmpy master's Jacobi run in the observers' layout (rows t_1 ... t_n)."""
    return {o: run[o.split(".", 1)[1]][1:] for o in OBSERVE}


@pytest.mark.timeout(150)
@pytest.mark.parametrize("key", list(VEHICLE_IDS))
def test_three_masters_agree(key, tmp_path, plant_ctrl):
    require_masters()
    vfmu = path_of(key)
    h, n = 1e-3, 1000  # 1 s of the default ISO 8608 class-C road at 20 m/s
    report = {}
    for closed in ([True, False] if key == "quarter" else [True]):
        label = "closed loop" if closed else "open loop"
        f = ssp.write_ssp(tmp_path / f"{key}_{closed}.ssp", vfmu,
                          params={"controller": {"enabled": closed}}, step=h, stop_time=n * h)
        jac = jacobi_columns(system.simulate(vfmu, n * h, h, closed_loop=closed, scheme="jacobi"))
        runs = {"libcosim": ssp.run_libcosim(f, h, n, OBSERVE), "ecos": ssp.run_ecos(f, h, n, OBSERVE)}
        runs["fmpy.ssp"] = ssp.run_fmpy_ssp(f, h, n, OBSERVE)
        for master, cols in runs.items():
            errs = {o: rel_err(cols[o], jac[o]) for o in OBSERVE if np.max(np.abs(jac[o])) > 0}
            worst = max(errs.values())
            report[f"{label}: {master} vs fmpy master (jacobi)"] = worst
            assert worst < 1e-9, f"{master} ({label}) differs from the Jacobi fmpy master: {errs}"
    # Gauss-Seidel vs Jacobi: an O(h) difference
    diffs = {}
    for hh in (1e-3, 5e-4):
        m = int(round(1.0 / hh))
        gs = system.simulate(vfmu, m * hh, hh)
        jac = system.simulate(vfmu, m * hh, hh, scheme="jacobi")
        diffs[hh] = max(rel_err(gs[c], jac[c]) for c in ["z1", "theta1", "theta2", "s3", "seat_z", "Fz"])
    order = math.log2(diffs[1e-3] / diffs[5e-4])
    report["gauss-seidel vs jacobi at h = 1e-3"] = diffs[1e-3]
    report["gauss-seidel vs jacobi at h = 5e-4"] = diffs[5e-4]
    report["gauss-seidel vs jacobi order"] = order
    print(f"\n{VEHICLE_IDS[key]}: " + "; ".join(f"{k} {v:.3e}" for k, v in report.items()))
    write_result(f"masters_{key}", report)
    assert ORDER_BAND[0] <= order <= ORDER_BAND[1], f"GS - Jacobi difference order {order:.3f}"
    assert diffs[1e-3] < 0.1, "the schemes' delays differ by one step: a few percent at 1 ms"


# ---- the demo ---------------------------------------------------------------------------------


@pytest.mark.timeout(150)
def test_demo_short_form_writes_table_and_plots(tmp_path, plant_ctrl):
    path_of("half")
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "demo.py"), "--duration", "5",
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=140, cwd=REPO)
    print(proc.stdout[-4000:])
    assert proc.returncode == 0, proc.stderr[-4000:]
    table = (tmp_path / "demo_table.txt").read_text()
    for word in ("HalfCarSeat", "head vertical", "seat contact fore-aft", "actuator Fz", "stroke z1 - seat_z",
                 "Wk", "Wd", "We"):
        assert word in table, word
    for png in ("demo_time_histories.png", "demo_psd.png"):
        data = (tmp_path / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000, png
    summary = json.loads((tmp_path / "demo_summary.json").read_text())
    assert summary["finite"] and summary["vehicle"] == "HalfCarSeat" and summary["duration_s"] == 5
    rows = {r["signal"]: r for r in summary["rows"]}
    assert rows["head_az"]["aw_closed"] < rows["head_az"]["aw_open"]
    assert rows["Fz"]["rms_open"] == 0 and rows["Fz"]["rms_closed"] > 0
    assert rows["seat_ax"]["rms_open"] > 0, "the half car moves the seat fore-and-aft"
