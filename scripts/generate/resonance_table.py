#!/usr/bin/env python3
"""Resonance table of the closed loop SeatedBody5DOF + PolePlacementController (fmpy).

For each of the five open-loop natural frequencies (undamped, docs/model.md section 5, recomputed from
reference.json's K and M) and each seat direction (xs, zs: 5 mm; thetas: 5 mrad), runs
  - the closed loop plant + controller (seatvib.cosim.ClosedLoop, Gauss-Seidel, h = 1e-3, set
    up by tests/python/closed_loop.py; 6 s, steady state fitted over the last whole periods
    after 3 s), and
  - the plant alone (open loop, 8 s, fitted after 2 s together with its own transient modes),
and prints a markdown table of the steady-state amplitudes of the five DOFs and the head
accelerations, the change in dB and the peak actuator force/moment (steady state). Writes
build/results/resonance_table.md and build/results/transmissibility.png (open- vs closed-loop
transmissibility: analytic curves from reference.json and the gain the controller FMU reports,
with the FMU-measured points overlaid).

Usage: .venv/bin/python scripts/generate/resonance_table.py [--fmu-dir build/fmus] [--out build/results]
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

import numpy as np  # noqa: E402

from seatvib import cosim  # noqa: E402
from seatvib import lti as rl  # noqa: E402
from seatvib import resonance as cl  # noqa: E402

UNITS = {  # display unit and factor per output
    "x1": ("mm", 1e3), "z1": ("mm", 1e3), "theta1": ("mrad", 1e3), "theta2": ("mrad", 1e3),
    "s3": ("mm", 1e3), "head_ax": ("m/s²", 1.0), "head_az": ("m/s²", 1.0),
}
SEAT_UNIT = {"xs": "5 mm", "zs": "5 mm", "thetas": "5 mrad"}
RESONANT_DB = 1.0  # a channel resonates at f_n: open-loop |T(f_n)| within 1 dB of its peak


def measure(fmus: cl.Fmus, lti: rl.Lti, freqs) -> list[dict]:
    ol_modes = np.linalg.eigvals(lti.A)
    rows = []
    for i, f in enumerate(freqs):
        for d in cl.DIRECTIONS:
            c = cl.resonance_case(fmus, d, f, 6.0, 3.0)
            o = cl.open_loop_case(fmus, d, f, 8.0, 2.0, decays=ol_modes)
            rows.append({"i": i, "f": f, "dir": d, "cl": c["phasor"], "ol": o["phasor"],
                         "peak_u": c["peak_u"]})
            print(f"  measured {d:6} at {f:.4f} Hz", file=sys.stderr)
    return rows


def markdown(rows, lti, gain, freqs) -> str:
    ol_peak = lti.transmissibility(None, rl.band()).max(axis=0)
    ol_at = lti.transmissibility(None, freqs)
    head = ("| f [Hz] | seat | DOF | open loop | closed loop | change [dB] | resonant | "
            "peak Fx [N] | peak Fz [N] | peak My [N m] |\n"
            "|---:|---|---|---:|---:|---:|:---:|---:|---:|---:|\n")
    full, short = [], []
    for r in rows:
        j = cl.DIRECTIONS.index(r["dir"])
        a = cl.AMPLITUDE[r["dir"]]
        for k, name in enumerate(cl.RECORD):
            unit, fac = UNITS[name]
            ol = abs(r["ol"][k]) * a * fac
            cl_ = abs(r["cl"][k]) * a * fac
            db = 20 * np.log10(cl_ / ol)
            res = 20 * np.log10(ol_at[r["i"], k, j] / ol_peak[k, j]) >= -RESONANT_DB
            force = " | ".join(f"{v:.1f}" if m < 2 else f"{v:.2f}"
                               for m, v in enumerate(r["peak_u"]))
            line = (f"| {r['f']:.4f} | {r['dir']} | {name} | {ol:.4g} {unit} | {cl_:.4g} {unit} | "
                    f"{db:+.2f} | {'yes' if res else ''} | {force} |")
            full.append(line)
            if res:
                short.append(line)
    # agreement with the predictions
    e_disc, e_cont = 0.0, 0.0
    for r in rows:
        j = cl.DIRECTIONS.index(r["dir"])
        pd = lti.discrete_response(gain, [r["f"]], cl.H)[0][:, j]
        pc = lti.response(gain, [r["f"]])[0][:, j]
        e_disc = max(e_disc, float(np.max(np.abs(r["cl"] - pd) / np.abs(pd))))
        e_cont = max(e_cont, float(np.max(np.abs(np.abs(r["cl"]) / np.abs(pc) - 1))))
    text = (
        "### Resonance table: seat sine at the open-loop natural frequencies\n\n"
        "Seat sine 5 mm (xs, zs) or 5 mrad (thetas) at the undamped natural frequencies of "
        "docs/model.md section 5; steady-state amplitudes of the five DOFs and of the head-centre "
        "accelerations, open loop (plant alone) and closed loop (plant + PolePlacementController, "
        "default design, fmpy master at h = 1 ms); peak actuator loads in the closed-loop steady "
        "state. 'resonant': the channel's open-loop transmissibility at that frequency is within "
        "1 dB of its own 0.2-20 Hz peak (bar B4 asks >= 2.5 dB reduction there).\n\n"
        "Resonant channels:\n\n" + head + "\n".join(short) + "\n\n"
        "All channels:\n\n" + head + "\n".join(full) + "\n\n"
        f"Closed-loop amplitudes vs the exact sampled-loop prediction (ZOH of reference.json's "
        f"A, Bu, Bw with the reported gain): max complex error {e_disc:.1e}; vs the continuous "
        f"frequency response: max amplitude difference {e_cont:.1%} (the sample-and-hold of "
        f"the 1 ms loop).\n"
    )
    return text


def plot(rows, lti, gain, freqs, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f = rl.band(1500)
    ol = lti.transmissibility(None, f)
    clo = lti.transmissibility(gain, f)
    fig, axes = plt.subplots(7, 3, figsize=(13, 19), sharex=True)
    ylab = {"x1": "x1 / seat", "z1": "z1 / seat", "theta1": "theta1 / seat",
            "theta2": "theta2 / seat", "s3": "s3 / seat", "head_ax": "head-x acc / seat acc",
            "head_az": "head-z acc / seat acc"}
    for j, d in enumerate(cl.DIRECTIONS):
        for k, name in enumerate(cl.RECORD):
            ax = axes[k, j]
            ax.loglog(f, ol[:, k, j], color="0.45", lw=1.2, label="open loop (analytic)")
            ax.loglog(f, clo[:, k, j], color="C0", lw=1.5, label="closed loop (analytic)")
            pts = [r for r in rows if r["dir"] == d]
            w2 = np.array([(2 * np.pi * r["f"]) ** 2 for r in pts])
            div = w2 if k >= 5 else 1.0
            ax.plot([r["f"] for r in pts], np.abs([r["ol"][k] for r in pts]) / div, "o",
                    mfc="none", color="0.2", ms=5, label="open loop (FMU)")
            ax.plot([r["f"] for r in pts], np.abs([r["cl"][k] for r in pts]) / div, "o",
                    color="C3", ms=4, label="closed loop (FMU)")
            for fn in freqs:
                ax.axvline(fn, color="0.85", lw=0.6, zorder=0)
            ax.grid(True, which="both", lw=0.3, alpha=0.5)
            if k == 0:
                ax.set_title(f"seat input {d}")
            if j == 0:
                ax.set_ylabel(ylab[name])
            if k == 6:
                ax.set_xlabel("frequency [Hz]")
    axes[0, 0].legend(fontsize=7, loc="lower left")
    fig.suptitle("Seat-to-body transmissibility, open vs closed loop (default modal design)")
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu-dir", type=Path, default=ROOT / "build" / "fmus",
                    help="directory with SeatedBody5DOF.fmu and PolePlacementController.fmu")
    ap.add_argument("--out", type=Path, default=ROOT / "build" / "results",
                    help="output directory (resonance_table.md, transmissibility.png)")
    args = ap.parse_args(argv)
    t0 = time.time()
    # the FMUs' log lines (conftest's logger prints them) go to stderr, the table to stdout
    with contextlib.redirect_stdout(sys.stderr):
        fmus = cl.Fmus.from_dir(args.fmu_dir)
        lti = rl.load()
        freqs = lti.undamped_natural_frequencies()
        ctrl = cl.start_quiet(fmus.controller("gain"))
        try:
            gain = cosim.controller_gain(ctrl)
        finally:
            ctrl.free()
        rows = measure(fmus, lti, freqs)
        text = markdown(rows, lti, gain, freqs)
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "resonance_table.md").write_text(text)
        plot(rows, lti, gain, freqs, args.out / "transmissibility.png")
    print(text)
    print(f"wrote {args.out / 'resonance_table.md'} and {args.out / 'transmissibility.png'} "
          f"in {time.time() - t0:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
