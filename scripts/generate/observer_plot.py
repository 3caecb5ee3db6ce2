#!/usr/bin/env python3
"""Observer mode of the PolePlacementController (feedback = observer): the transmissibility plot
and the B6 comfort table of the README.

1. docs/observer_transmissibility.png: seat-to-head transmissibility (head fore-aft and vertical
   acceleration per seat acceleration, head pitch per seat displacement) for each seat input,
   open loop, full-state feedback, the observer loop and the skyhook damper of docs/controller.md
   section 5; curves: the sampled loops at h = 1 ms computed from seatvib/data/reference.json, the
   gain the controller FMU reports and the observer rebuilt with scipy
   (python/src/seatvib/observer.py); dots: the observer loop measured through the FMUs in
   fmpy (seat sines of 5 mm / 5 mrad, steady state fitted after 4 s).
2. The B6 table (class-C road at 20 m/s through the QuarterCarSeat FMU, 30 s, h = 1 ms,
   statistics from 2 s, ISO 2631-1 weighted rms, seeds 0-4): reductions against open loop for
   full state, observer and skyhook, and the B7 actuator figures; printed as markdown and
   written to build/results/observer_b6.md.

Usage: .venv/bin/python scripts/generate/observer_plot.py [--fmu-dir build/fmus] [--out docs]
(about 30 s once the FMUs are built).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

import numpy as np  # noqa: E402

from seatvib import lti as rl  # noqa: E402
from seatvib.observer import (  # noqa: E402
    NOISE_NAMES,
    SENSOR_SWITCHES,
    ObserverLoop,
    observer_params,
    run_observer_loop,
    run_skyhook,
)
from seatvib import cosim, iso2631  # noqa: E402
from seatvib.comfort import B6_CHANNELS  # noqa: E402

H = 1e-3
SKYHOOK = np.zeros((3, 10))
SKYHOOK[0, 5], SKYHOOK[1, 6], SKYHOOK[2, 7] = 564.0, 2285.0, 72.5
ROWS = [("head_ax", 5, "head fore-aft acc / seat acc"), ("head_az", 6, "head vertical acc / seat acc"),
        ("theta2", 3, "head pitch / seat displacement")]
MEASURED_HZ = [0.6, 0.95, 1.5, 2.45, 3.8, 5.0, 6.2, 9.0]


def design(fmu_dir: Path) -> tuple[rl.Lti, np.ndarray, ObserverLoop]:
    plant, ctrl_fmu = cosim.plant_and_controller(fmu_dir)
    with cosim.Slave(ctrl_fmu, "gain") as ctrl:
        ctrl.start()
        gain = cosim.controller_gain(ctrl)
    defaults = cosim.start_values(ctrl_fmu)
    lti = rl.load()
    loop = ObserverLoop.design(lti, gain, H, {n: defaults[n] for n in NOISE_NAMES},
                               [bool(defaults[s]) for s in SENSOR_SWITCHES])
    return lti, gain, loop


def magnitudes(resp: np.ndarray, f: np.ndarray) -> np.ndarray:
    mag = np.abs(resp)
    mag[:, 5:] /= ((2 * np.pi * f) ** 2)[:, None, None]
    return mag


def measure(fmu_dir: Path, direction: int, f_hz: float) -> np.ndarray:
    """(7,) |amplitude| per unit seat displacement of the observer loop through the FMUs."""
    plant_fmu, ctrl_fmu = cosim.plant_and_controller(fmu_dir)
    amp = 5e-3
    n = int(round(max(10.0, 4.0 + 8.0 / f_hz) / H))
    t = np.arange(n) * H
    w = 2 * np.pi * f_hz
    seat = np.zeros((n, 6))
    acc = np.zeros((n, 3))
    seat[:, direction] = amp * np.sin(w * t)
    seat[:, 3 + direction] = amp * w * np.cos(w * t)
    acc[:, direction] = -amp * w * w * np.sin(w * t)
    with cosim.Slave(plant_fmu, "plant") as plant, cosim.Slave(ctrl_fmu, "ctrl") as ctrl:
        plant.start()
        ctrl.start(observer_params())
        rec = run_observer_loop(plant, ctrl, seat, acc, H)
    m = rl.last_periods(rec.t, f_hz, 4.0)
    out = []
    for name in rl.DOFS + ["head_ax", "head_az"]:
        y = rec[name][m]
        ph = rl.fit_sinusoid(rec.t[m], y, f_hz)
        out.append(abs(ph) / amp / (w * w if name.startswith("head") else 1.0))
    return np.array(out)


def plot(fmu_dir: Path, lti, gain, loop, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f = rl.band(1200)
    curves = {
        "open loop": (magnitudes(lti.discrete_response(None, f, H), f), dict(color="0.55", lw=1.2)),
        "skyhook damper": (magnitudes(lti.discrete_response(SKYHOOK, f, H), f),
                           dict(color="tab:green", lw=1.0, ls=":")),
        "full-state feedback": (magnitudes(lti.discrete_response(gain, f, H), f),
                                dict(color="tab:blue", lw=1.4)),
        "observer (accelerometers + load cells)": (loop.transmissibility(f),
                                                   dict(color="tab:orange", lw=1.2, ls="--")),
    }
    measured = {j: np.array([measure(fmu_dir, j, fm) for fm in MEASURED_HZ]) for j in range(3)}
    fig, axes = plt.subplots(len(ROWS), 3, figsize=(12, 8.2), sharex=True)
    for r, (name, k, label) in enumerate(ROWS):
        for j in range(3):
            ax = axes[r, j]
            for key, (mag, style) in curves.items():
                ax.loglog(f, mag[:, k, j], label=key, **style)
            ax.loglog(MEASURED_HZ, measured[j][:, k], "o", ms=3.5, color="tab:red",
                      label="observer, measured through the FMUs")
            ax.grid(True, which="both", lw=0.3)
            if r == 0:
                ax.set_title(f"seat input {rl.SEAT[j]}")
            if j == 0:
                ax.set_ylabel(label, fontsize=8)
            if r == len(ROWS) - 1:
                ax.set_xlabel("frequency [Hz]")
    axes[0, 0].legend(fontsize=7, loc="lower left")
    fig.suptitle("PolePlacementController, feedback = observer: sampled loops at h = 1 ms "
                 "(curves: reference model; dots: fmpy through the FMUs)", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90, metadata={"Software": None})
    plt.close(fig)


def b6_table(fmu_dir: Path, seeds=range(5)) -> str:
    plant_fmu, ctrl_fmu = cosim.plant_and_controller(fmu_dir)
    loops = ["full", "observer", "skyhook"]
    red = {loop: {key: [] for key, _, _ in B6_CHANNELS} for loop in loops}
    aw_open = {key: [] for key, _, _ in B6_CHANNELS}
    act = {loop: [] for loop in loops}
    i0 = int(round(2.0 / H))
    for seed in seeds:
        seat, _, seat_az = cosim.road_seat_motion(30.0, H, seed=seed, fmus=fmu_dir)
        acc = np.zeros((len(seat), 3))
        acc[:, 1] = seat_az
        recs = {"open": cosim.run_plant(plant_fmu, seat, H),
                "full": cosim.run_closed_loop(plant_fmu, ctrl_fmu, seat, H)}
        with cosim.Slave(plant_fmu, "plant") as plant, cosim.Slave(ctrl_fmu, "c") as ctrl:
            plant.start()
            ctrl.start(observer_params())
            recs["observer"] = run_observer_loop(plant, ctrl, seat, acc, H)
        with cosim.Slave(plant_fmu, "plant") as plant:
            plant.start()
            recs["skyhook"] = run_skyhook(plant, seat, H)
        for key, sig, w in B6_CHANNELS:
            o = iso2631.weighted_rms(recs["open"][sig], 1 / H, w, skip_s=2.0)
            aw_open[key].append(o)
            for loop in loops:
                red[loop][key].append(1 - iso2631.weighted_rms(recs[loop][sig], 1 / H, w, skip_s=2.0) / o)
        for loop in loops:
            u = recs[loop].columns(["Fx", "Fz", "My"])[i0:]
            stroke = np.abs(recs[loop]["z1"][i0:] - recs[loop]["seat_z"][i0:]).max()
            act[loop].append((np.abs(u[:, 1]).max(), np.sqrt(np.mean(u[:, 1] ** 2)),
                              np.abs(u[:, 0]).max(), np.abs(u[:, 2]).max(), 1e3 * stroke))
    labels = {"seat_z": "seat contact vertical", "seat_x": "seat contact fore-aft",
              "head_z": "head vertical", "head_x": "head fore-aft", "head_pitch": "head pitch"}
    lines = ["| channel | weighting | a_w open loop | full state | observer | skyhook damper |",
             "|---|---|---:|---:|---:|---:|"]
    for key, _, w in B6_CHANNELS:
        cells = [f"{np.mean(aw_open[key]):.3f}"]
        for loop in loops:
            v = -100 * np.array(red[loop][key])
            cells.append(f"{v.mean():+.1f} % ({v.min():+.1f} .. {v.max():+.1f})")
        lines.append(f"| {labels[key]} | {w} | " + " | ".join(cells) + " |")
    lines.append("| B7: peak / rms \\|Fz\\| [N], peak \\|Fx\\| [N], \\|My\\| [N m], stroke [mm] (worst seed) | | | "
                 + " | ".join("{:.0f} / {:.0f}, {:.1f}, {:.1f}, {:.1f}".format(*np.max(act[loop], axis=0))
                              for loop in loops) + " |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fmu-dir", type=Path, default=ROOT / "build" / "fmus")
    ap.add_argument("--out", type=Path, default=ROOT / "docs")
    ap.add_argument("--no-table", action="store_true", help="only the plot")
    args = ap.parse_args()
    lti, gain, loop = design(args.fmu_dir)
    png = args.out / "observer_transmissibility.png"
    plot(args.fmu_dir, lti, gain, loop, png)
    print(f"wrote {png}")
    if not args.no_table:
        table = b6_table(args.fmu_dir)
        out = ROOT / "build" / "results" / "observer_b6.md"
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(table + "\n")
        print(table)
        print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
