"""Adds a reference-run plot, documentation/reference_run.png, to each packaged FMU.

    .venv/bin/python scripts/doc_plots.py [FMU.fmu ...]    (default: every build/fmus/*.fmu)

Run by scripts/build_fmus.sh after each FMU crate's package entry (`cargo run -p <crate> --example package -- package`); the page documentation/index.html the
packager writes shows the image (modelDescription/src/doc.rs). Each FMU is simulated with fmpy
(seatvib.cosim) with its default parameters and a 1 ms communication step:

* SeatedBody5DOF: a 4.8 Hz, 5 mm vertical seat sine for 3 s; z1, theta2, head_az, seat_Fz.
* PolePlacementController: the same seat sine with SeatedBody5DOF.fmu (from the same folder) in
  closed loop (seatvib.cosim.run_closed_loop); Fx, Fz, My and z1 open vs closed loop.
* QuarterCarSeat, HalfCarSeat: 10 s of their default road (ISO 8608 class C), alone; road_z_front,
  seat_z, seat_az (and seat_pitch for the half car).

The archive is rewritten beside itself and renamed over it, with its members sorted by name
(as the packager writes them): each member keeps its content, ZipInfo (date, mode) and
compression method. The PNG takes the date of documentation/index.html and carries no time
stamp or software name (metadata stripped; the font is matplotlib's own DejaVu Sans, so the
machine's fonts do not matter; matplotlib, numpy and Pillow are pinned by
scripts/requirements.txt), so the archives stay byte-reproducible under SOURCE_DATE_EPOCH.
"""

from __future__ import annotations

import argparse
import io
import math
import os
import sys
import time
import zipfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
# Reproducible pictures: matplotlib's bundled font, whatever fonts the machine has.
matplotlib.rcParams["font.family"] = "DejaVu Sans"
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from seatvib import cosim  # noqa: E402
from seatvib.interface import CONTROLLER_ID, PLANT_ID, VEHICLES  # noqa: E402

MEMBER = "documentation/reference_run.png"
INDEX = "documentation/index.html"
H = 1e-3
SINE_F, SINE_A, SINE_T = 4.8, 5e-3, 3.0  # Hz, m, s
ROAD_T = 10.0  # s
FIGSIZE, DPI = (9.0, 5.0), 100  # 900 x 500 px


def seat_sine():
    """(t, seat, seat at t + h/2): the vertical seat sine, with its exact rate."""
    n = int(round(SINE_T / H))
    t = np.arange(n) * H
    w = 2 * math.pi * SINE_F

    def motion(tt):
        return cosim.seat_from_displacement(tt, SINE_A * np.sin(w * tt), SINE_A * w * np.cos(w * tt), 1)

    return t, motion(t), motion(t + H / 2)


SINE_TITLE = f"seat_z = {SINE_A * 1e3:g} mm sin(2\u03c0 {SINE_F:g} Hz t), default parameters, h = {H * 1e3:g} ms"


def _figure(nrows, ncols, title):
    fig, axes = plt.subplots(nrows, ncols, figsize=FIGSIZE, dpi=DPI, sharex=True, squeeze=False)
    fig.suptitle(title, fontsize=10)
    return fig, axes.ravel()


def _panel(ax, t, curves, ylabel):
    for label, y in curves:
        ax.plot(t, y, lw=0.9, label=label)
    ax.set_ylabel(ylabel, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, lw=0.3, alpha=0.6)
    if len(curves) > 1:
        ax.legend(fontsize=7, loc="upper right")


def run_plant_reference(fmu: Path):
    """(t, record): the plant's reference run (the seat sine)."""
    t, seat, mid = seat_sine()
    return t, cosim.run_plant(fmu, seat, H, seat_mid=mid)


def run_controller_reference(fmu: Path):
    """(t, closed-loop record, open-loop record): the controller's reference run, with the
    SeatedBody5DOF.fmu beside it."""
    plant = fmu.parent / f"{PLANT_ID}.fmu"
    if not plant.is_file():
        raise FileNotFoundError(f"{plant} is needed for the closed-loop reference run")
    t, seat, mid = seat_sine()
    cl = cosim.run_closed_loop(plant, fmu, seat, H, seat_mid=mid)
    ol = cosim.run_plant(plant, seat, H, seat_mid=mid)
    return t, cl, ol


def run_vehicle_reference(fmu: Path, names):
    """(t, (N, len(names)) outputs): a vehicle's reference run (its default road, alone)."""
    n = int(round(ROAD_T / H))
    out = np.empty((n, len(names)))
    with cosim.Slave(fmu, "vehicle") as veh:
        veh.start()
        port = veh.port(names)
        for i in range(n):
            out[i] = veh.fetch(port)
            veh.step(i * H, H)
    return np.arange(n) * H, out


def reference_run(fmu: Path) -> dict[str, np.ndarray]:
    """Every recorded variable of `fmu`'s reference run (the one plotted), by name: what the
    tests compare between the shipped and the native build, bit for bit."""
    model_id = cosim.model_description(fmu).coSimulation.modelIdentifier
    if model_id == PLANT_ID:
        _, rec = run_plant_reference(fmu)
        return {n: rec[n] for n in rec.names}
    if model_id == CONTROLLER_ID:
        _, cl, ol = run_controller_reference(fmu)
        return {**{f"closed.{n}": cl[n] for n in cl.names}, **{f"open.{n}": ol[n] for n in ol.names},
                **{f"meta.{k}": np.asarray(v, dtype=float) for k, v in cl.meta.items()
                   if np.asarray(v).dtype.kind in "fi"}}
    outputs = [v.name for v in cosim.model_description(fmu).modelVariables
               if v.causality == "output" and v.type == "Real"]
    _, out = run_vehicle_reference(fmu, outputs)
    return {n: out[:, j] for j, n in enumerate(outputs)}


def plot_plant(fmu: Path):
    t, rec = run_plant_reference(fmu)
    fig, ax = _figure(2, 2, f"{PLANT_ID}: {SINE_TITLE}")
    _panel(ax[0], t, [("z1", rec["z1"] * 1e3), ("seat_z", rec["seat_z"] * 1e3)], "z1 [mm]")
    _panel(ax[1], t, [("theta2", np.degrees(rec["theta2"]))], "theta2 [deg]")
    _panel(ax[2], t, [("head_az", rec["head_az"])], "head_az [m/s²]")
    _panel(ax[3], t, [("seat_Fz", rec["seat_Fz"])], "seat_Fz [N]")
    return fig, ax[2:]


def plot_controller(fmu: Path):
    t, cl, ol = run_controller_reference(fmu)
    fig, ax = _figure(2, 2, f"{CONTROLLER_ID} with {PLANT_ID} in closed loop: {SINE_TITLE}")
    _panel(ax[0], t, [("Fx", cl["Fx"])], "Fx [N]")
    _panel(ax[1], t, [("Fz", cl["Fz"])], "Fz [N]")
    _panel(ax[2], t, [("My", cl["My"])], "My [N·m]")
    _panel(ax[3], t, [("open loop", ol["z1"] * 1e3), ("closed loop", cl["z1"] * 1e3)], "z1 [mm]")
    return fig, ax[2:]


def plot_vehicle(fmu: Path, model_id: str):
    names = ["road_z_front", "seat_z", "seat_az"] + (["seat_pitch"] if model_id == VEHICLES["half"] else [])
    t, out = run_vehicle_reference(fmu, names)
    d = cosim.start_values(fmu)
    road = f"ISO 8608 class {'ABCDEFGH'[int(d['road_class']) - 1]}" if d.get("road_mode") == 1 else "default road"
    title = f"{model_id} alone: {road} at {d.get('speed', float('nan')):g} m/s, default parameters, h = {H * 1e3:g} ms"
    fig, ax = _figure(len(names), 1, title)
    scale = {"road_z_front": (1e3, "road_z_front [mm]"), "seat_z": (1e3, "seat_z [mm]"),
             "seat_az": (1.0, "seat_az [m/s²]"), "seat_pitch": (180 / math.pi, "seat_pitch [deg]")}
    for j, name in enumerate(names):
        k, label = scale[name]
        _panel(ax[j], t, [(name, out[:, j] * k)], label)
    return fig, ax[-1:]


def reference_png(fmu: Path) -> bytes | None:
    """The reference-run PNG of `fmu`, or None (with a warning) for an unknown model."""
    model_id = cosim.model_description(fmu).coSimulation.modelIdentifier
    if model_id == PLANT_ID:
        fig, bottom = plot_plant(fmu)
    elif model_id == CONTROLLER_ID:
        fig, bottom = plot_controller(fmu)
    elif model_id in VEHICLES.values():
        fig, bottom = plot_vehicle(fmu, model_id)
    else:
        print(f"doc_plots: warning: no reference run defined for {model_id} ({fmu}); skipped", file=sys.stderr)
        return None
    for ax in bottom:
        ax.set_xlabel("time [s]", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    plt.close(fig)
    return small_png(buf.getvalue())


def small_png(png: bytes) -> bytes:
    """`png` reduced to a 64-colour palette (about half the size, no visible change for line
    plots; Pillow comes with matplotlib). Deterministic, no time stamp."""
    try:
        from PIL import Image
    except ImportError:
        return png
    im = Image.open(io.BytesIO(png)).convert("RGB").quantize(colors=64, method=Image.Quantize.MEDIANCUT)
    out = io.BytesIO()
    im.save(out, format="PNG", optimize=True)
    return out.getvalue()


def add_member(fmu: Path, png: bytes):
    """Writes `png` into `fmu` as MEMBER (replacing an earlier one), members sorted by name;
    atomic rename."""
    tmp = fmu.with_name(f".{fmu.name}.doc.tmp")
    try:
        with zipfile.ZipFile(fmu) as src:
            infos = [i for i in src.infolist() if i.filename != MEMBER]
            names = [i.filename for i in infos]
            ref = src.getinfo(INDEX) if INDEX in names else infos[0]
            info = zipfile.ZipInfo(MEMBER, date_time=ref.date_time)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.create_system = ref.create_system
            info.external_attr = (0o100644 << 16)
            members = [(i, src.read(i)) for i in infos] + [(info, png)]
            members.sort(key=lambda m: m[0].filename)
            with zipfile.ZipFile(tmp, "w") as dst:
                for i, data in members:
                    dst.writestr(i, data, compress_type=i.compress_type)
        with zipfile.ZipFile(tmp) as check:
            bad = check.testzip()
            if bad is not None:
                raise RuntimeError(f"{tmp}: corrupt member {bad}")
        os.replace(tmp, fmu)
    finally:
        if tmp.exists():
            tmp.unlink()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fmus", nargs="*", type=Path, help="FMU archives (default: build/fmus/*.fmu)")
    args = ap.parse_args(argv)
    fmus = args.fmus or sorted(cosim.fmu_dir().glob("*.fmu"))
    if not fmus:
        print(f"doc_plots: no .fmu in {cosim.fmu_dir()} ({cosim.BUILD_HINT})", file=sys.stderr)
        return 1
    failed = 0
    for fmu in fmus:
        t0 = time.perf_counter()
        try:
            png = reference_png(fmu)
            if png is not None:
                add_member(fmu, png)
                print(f"doc_plots: {fmu.name}: {MEMBER} ({len(png) // 1024} KiB, "
                      f"{time.perf_counter() - t0:.1f} s)")
        except Exception as e:  # noqa: BLE001 - report and go on with the next FMU
            print(f"doc_plots: error: {fmu}: {type(e).__name__}: {e}", file=sys.stderr)
            failed = 1
    return failed


if __name__ == "__main__":
    sys.exit(main())
