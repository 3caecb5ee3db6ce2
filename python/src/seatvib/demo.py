"""The seatvib demo: an ISO 8608 class-C road at 20 m/s through a vehicle FMU, the seated body on
its seat, open loop and closed loop (the pole-placement controller), coupled both ways.

    seatvib demo                               # 30 s, half car, into build/results/
    seatvib demo --vehicle quarter --duration 5 --out results
    bash scripts/demo.sh                       # a source checkout: builds everything, then this

Runs `seatvib.system.simulate` twice (controller disabled, enabled; Gauss-Seidel, h = 1 ms),
prints a table (rms and peak of the seat, seat-contact and head accelerations and their
ISO 2631-1 weighted values: Wk vertical, Wd fore-and-aft, We pitch; actuator rms and peak; the
relative strokes z1 - seat_z, x1 - seat_x, theta1 - seat_pitch; the vertical seat load) and
writes into --out: demo_table.txt, demo_summary.json, demo_time_histories.png, demo_psd.png.
Statistics skip the first --skip seconds (default 2 s, at most a fifth of the run; the road
fades in over its first 10 m). It builds nothing: it runs the installed FMUs (the wheel's, or
a source checkout's build/fmus after bash scripts/build_fmus.sh; --fmu-dir or $SEATVIB_FMU_DIR
choose others).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from . import cosim, iso2631, system
from .interface import ROAD_CLASSES, iso8608_road

# (label, signal, unit, ISO 2631-1 weighting)
ACCELERATIONS = [
    ("seat (vehicle) vertical", "seat_az", "m/s2", "Wk"),
    ("seat (vehicle) fore-aft", "seat_ax", "m/s2", "Wd"),
    ("seat (vehicle) pitch", "seat_pitch_acc", "rad/s2", "We"),
    ("seat contact vertical z1''", "z1_ddot", "m/s2", "Wk"),
    ("seat contact fore-aft x1''", "x1_ddot", "m/s2", "Wd"),
    ("trunk pitch theta1''", "theta1_ddot", "rad/s2", "We"),
    ("head vertical", "head_az", "m/s2", "Wk"),
    ("head fore-aft", "head_ax", "m/s2", "Wd"),
    ("head pitch theta2''", "theta2_ddot", "rad/s2", "We"),
]
ACTUATOR_ROWS = [("actuator Fx", "Fx", "N", 1.0), ("actuator Fz", "Fz", "N", 1.0),
                 ("actuator My", "My", "N m", 1.0)]
STROKE_ROWS = [("stroke z1 - seat_z", "stroke_z", "mm", 1e3), ("stroke x1 - seat_x", "stroke_x", "mm", 1e3),
               ("stroke theta1 - seat_pitch", "stroke_pitch", "mrad", 1e3)]
LOAD_ROWS = [("seat load seat_Fz", "seat_Fz", "N", 1.0), ("seat load seat_Fx", "seat_Fx", "N", 1.0),
             ("seat load seat_My", "seat_My", "N m", 1.0)]


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `seatvib demo`."""
    ap.add_argument("--vehicle", default="half", help="quarter | half | PATH.fmu (default half)")
    ap.add_argument("--duration", type=float, default=30.0, help="seconds of road (default 30)")
    ap.add_argument("--out", default="build/results", help="output folder (default build/results)")
    ap.add_argument("--h", type=float, default=1e-3, help="communication step [s] (default 1e-3)")
    ap.add_argument("--road-class", default="C", choices=list(ROAD_CLASSES), help="ISO 8608 class")
    ap.add_argument("--speed", type=float, default=20.0, help="vehicle speed [m/s] (default 20)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the road profile (default 1)")
    ap.add_argument("--skip", type=float, default=2.0, help="seconds left out of the statistics")
    ap.add_argument("--fmu-dir", default=None,
                    help="folder of the packaged FMUs (default $SEATVIB_FMU_DIR, the installed ones, "
                         "a checkout's build/fmus)")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    return ap


class Progress:
    """One line per run, redrawn in place on a terminal, every 25 % otherwise."""

    def __init__(self):
        self.tty = sys.stdout.isatty()
        self.last = {}

    def __call__(self, label: str, fraction: float):
        pct = int(round(100 * fraction))
        if self.tty:
            bar = "#" * (pct // 4) + "." * (25 - pct // 4)
            print(f"\r[demo] {label:12s} [{bar}] {pct:3d} %", end="" if pct < 100 else "\n", flush=True)
        elif pct // 25 > self.last.get(label, -1):
            self.last[label] = pct // 25
            print(f"[demo] {label:12s} {pct:3d} %", flush=True)


def vehicle_parameters(fmu, args) -> tuple[dict, list[str]]:
    """The road settings for a vehicle that has seatvib's road parameters (others: none)."""
    have = cosim.start_values(fmu)
    wanted = iso8608_road(args.road_class, args.speed, args.seed)
    params = {k: v for k, v in wanted.items() if k in have}
    notes = []
    missing = [k for k in wanted if k not in have]
    if missing:
        notes.append(f"vehicle has no parameters {missing}: it runs its own excitation")
    return params, notes


def stats(x: np.ndarray, i0: int) -> tuple[float, float]:
    seg = np.asarray(x[i0:], float)
    return float(np.sqrt(np.mean(seg * seg))), float(np.max(np.abs(seg)))


def weighted(x: np.ndarray, fs: float, name: str, skip: float):
    return float(iso2631.weighted_rms(x, fs, name, skip_s=skip))


def metrics(ol, cl, skip: float) -> list[dict]:
    fs = ol.fs
    i0 = int(round(skip * fs))
    rows = []
    for label, sig, unit, w in ACCELERATIONS:
        if sig not in ol:
            continue
        (ro, po), (rc, pc) = stats(ol[sig], i0), stats(cl[sig], i0)
        ao, ac = weighted(ol[sig], fs, w, skip), weighted(cl[sig], fs, w, skip)
        rows.append({"group": "acceleration", "label": label, "signal": sig, "unit": unit, "weighting": w,
                     "rms_open": ro, "rms_closed": rc, "peak_open": po, "peak_closed": pc,
                     "aw_open": ao, "aw_closed": ac,
                     "change_pct": (100.0 * (ac / ao - 1.0) if ao else None) if ao is not None
                     else (100.0 * (rc / ro - 1.0) if ro else None)})
    for group, table in (("actuator", ACTUATOR_ROWS), ("stroke", STROKE_ROWS), ("seat load", LOAD_ROWS)):
        for label, sig, unit, scale in table:
            if sig not in ol:
                continue
            (ro, po), (rc, pc) = stats(ol[sig] * scale, i0), stats(cl[sig] * scale, i0)
            rows.append({"group": group, "label": label, "signal": sig, "unit": unit, "weighting": None,
                         "rms_open": ro, "rms_closed": rc, "peak_open": po, "peak_closed": pc,
                         "aw_open": None, "aw_closed": None,
                         "change_pct": 100.0 * (rc / ro - 1.0) if ro > 1e-12 else None})
    return rows


def _f(v, nd=4) -> str:
    if v is None:
        return "-"
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 1e4 or a < 1e-3:
        return f"{v:.3e}"
    return f"{v:.{nd}g}"


def text_table(rows: list[dict], header: str) -> str:
    cols = ["quantity", "unit", "W", "rms open", "rms closed", "peak open", "peak closed",
            "a_w open", "a_w closed", "change %"]
    body = []
    for r in rows:
        body.append([r["label"], r["unit"], r["weighting"] or "", _f(r["rms_open"]), _f(r["rms_closed"]),
                     _f(r["peak_open"]), _f(r["peak_closed"]), _f(r["aw_open"]), _f(r["aw_closed"]),
                     "-" if r["change_pct"] is None else f"{r['change_pct']:+.1f}"])
    widths = [max(len(c), *(len(b[i]) for b in body)) for i, c in enumerate(cols)]
    line = lambda cells: "  ".join(c.ljust(w) if i < 3 else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths)))  # noqa: E731
    sep = "  ".join("-" * w for w in widths)
    out = [header, line(cols), sep]
    group = None
    for r, b in zip(rows, body):
        if group is not None and r["group"] != group:
            out.append(sep)
        group = r["group"]
        out.append(line(b))
    out.append("change %: of a_w where weighted (ISO 2631-1), else of the rms; open loop = controller "
               "disabled (enabled = false)")
    return "\n".join(out)


def make_plots(out: Path, ol, cl, skip: float) -> list[Path]:
    from . import plots

    t = ol.t
    both = lambda sig, scale=1.0: {"open loop": ol[sig] * scale, "closed loop": cl[sig] * scale}  # noqa: E731
    panels = {}
    if "road_z_front" in ol:
        panels["road under the front wheel [mm]"] = {"road": ol["road_z_front"] * 1e3}
    for label, sig, unit, _ in ACCELERATIONS:
        if sig in ("seat_az", "z1_ddot", "head_az", "head_ax", "theta2_ddot"):
            panels[f"{label} [{unit}]"] = both(sig)
    panels["stroke z1 - seat_z [mm]"] = both("stroke_z", 1e3)
    panels["actuator Fz [N]"] = {"closed loop": cl["Fz"]}
    title = f"{ol.meta['vehicle_id']}: seat, body and actuator time histories"
    paths = [plots.road_time_histories(out / "demo_time_histories.png", t, panels, title)]
    i0 = int(round(skip * ol.fs))
    psd_panels = {}
    for label, sig, unit, _ in ACCELERATIONS:
        if sig in ("z1_ddot", "head_az", "head_ax", "theta2_ddot") and sig in ol:
            psd_panels[label] = {"open loop": ol[sig][i0:], "closed loop": cl[sig][i0:]}
    n = len(t) - i0
    nper = min(n, int(4 * ol.fs)) if n > 16 else None
    paths.append(plots.psd(out / "demo_psd.png", ol.fs, psd_panels,
                           f"{ol.meta['vehicle_id']}: acceleration PSDs (after {skip:g} s)", fmax=30.0, nperseg=nper))
    return paths


def run(args) -> int:
    """`seatvib demo` with the parsed options `args` (see `add_arguments`). Bad input (a missing
    FMU, a vehicle without the seat port) raises; the `seatvib` command reports it."""
    started = time.perf_counter()
    out = Path(args.out)
    vfmu = cosim.vehicle_fmu(args.vehicle, args.fmu_dir)
    port = system.check_seat_port(vfmu)
    cosim.plant_and_controller(args.fmu_dir)
    out.mkdir(parents=True, exist_ok=True)
    skip = min(args.skip, 0.2 * args.duration)
    vparams, notes = vehicle_parameters(vfmu, args)
    print(f"[demo] vehicle {port.model_identifier} ({vfmu}), {args.duration:g} s, h = {args.h:g} s"
          + (f", road class {args.road_class} at {args.speed:g} m/s, seed {args.seed}" if "road_class" in vparams
             else ""))
    for note in notes + port.warnings:
        print(f"[demo] note: {note}")
    progress = Progress()
    ol, cl = system.simulate_open_and_closed(args.vehicle, args.duration, args.h, progress=progress,
                                             vehicle_params=vparams, fmus=args.fmu_dir)
    sim_time = time.perf_counter() - started
    rows = metrics(ol, cl, skip)
    road = (f"ISO 8608 class {args.road_class} at {args.speed:g} m/s" if "road_class" in vparams
            else "its own excitation")
    header = (f"{port.model_identifier}, {road}, "
              f"{args.duration:g} s (statistics from {skip:g} s), h = {args.h:g} s, Gauss-Seidel master")
    table = text_table(rows, header)
    print()
    print(table)
    (out / "demo_table.txt").write_text(table + "\n")
    written = [out / "demo_table.txt"]
    if not args.no_plots:
        print("[demo] plotting ...", flush=True)
        written += make_plots(out, ol, cl, skip)
    summary = {
        "vehicle": port.model_identifier, "vehicle_fmu": str(vfmu), "duration_s": args.duration,
        "h_s": args.h, "skip_s": skip, "road_class": args.road_class, "speed_m_s": args.speed,
        "seed": args.seed, "vehicle_params": vparams, "rows": rows,
        "simulation_wall_s": {"open": ol.meta["wall_time_s"], "closed": cl.meta["wall_time_s"]},
        "closed_loop_poles": [[p.real, p.imag] for p in cl.meta.get("poles", [])],
        "finite": bool(all(np.all(np.isfinite(r.data[n])) for r in (ol, cl) for n in r.names)),
    }
    summary["total_wall_s"] = time.perf_counter() - started
    (out / "demo_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    written.append(out / "demo_summary.json")
    print(f"[demo] simulation {sim_time:.1f} s, total {time.perf_counter() - started:.1f} s; wrote "
          + ", ".join(str(p) for p in written))
    return 0 if summary["finite"] else 1


def main(argv=None) -> int:
    """`seatvib demo ARGS` (with the command's error reporting)."""
    from .cli import main as cli_main

    return cli_main(["demo", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
