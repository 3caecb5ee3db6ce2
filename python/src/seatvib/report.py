"""The analyses behind the `seatvib` commands, and the HTML report that collects them.

`build_report(out, fmu_dir)` writes a self-contained folder: index.html, the PNGs it shows and
the tables as CSV (comfort.csv, peaks.csv, modes.csv) and summary.json.
"""

from __future__ import annotations

import csv
import html
import json
import math
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import cosim, iso2631, plots
from .comfort import CHANNELS as COMFORT_CHANNELS
from .comfort import actuator_summary
from .frequency import (LOAD_CHANNELS, OUTPUT_CHANNELS, SEAT_DIRECTIONS, LinearModel, mode_table,
                        peak_table)

DEFAULT_RESONANCE_MD = Path("build/results/resonance_table.md")


@dataclass
class Setup:
    """The FMUs (plant, controller, and their folder, which also holds the QuarterCarSeat FMU of
    the road runs), the nominal model built from the plant's parameter start values, and the
    controller's designed gain and poles as the controller FMU reports them."""

    plant: Path
    controller: Path
    params: dict
    model: LinearModel
    controller_params: dict
    gain: np.ndarray
    poles: np.ndarray
    fmu_dir: Path


def setup(fmu_dir=None, plant_params: dict | None = None, controller_params: dict | None = None) -> Setup:
    """The FMUs, the occupant (the plant's start values updated with `plant_params`, e.g. an
    .ssv preset's) and the controller designed on that same occupant (its copy of the 26 model
    parameters of `plant_params`, then `controller_params`)."""
    from .ssv import controller_params as design_params

    plant, ctrl = cosim.plant_and_controller(fmu_dir)
    params = cosim.start_values(plant)
    params.update(plant_params or {})
    cparams = {**design_params(plant_params or {}), **(controller_params or {})}
    with cosim.Slave(ctrl, "controller") as c:
        c.start(cparams)
        gain = cosim.controller_gain(c)
        poles = cosim.controller_poles(c)
    return Setup(plant, ctrl, params, LinearModel.from_params(params), cparams, gain, poles,
                 cosim.fmu_dir(fmu_dir))


# ---- transmissibility and apparent mass --------------------------------------------------------


def transmissibility(s: Setup, f, measure_f=None, directions=SEAT_DIRECTIONS, h: float = 1e-3,
                     h_closed: float | None = None) -> dict:
    """{direction: {"open", "closed": analytic channels over f; "open_fmu", "closed_fmu":
    MeasuredFRF or None}}. The FMU points are measured with the midpoint hold (cosim); the closed
    loop is a sampled-data loop at step h_closed (default h), which differs from the continuous
    closed loop by up to ~3 % at 20 Hz for h = 1 ms (0.8 % for 0.25 ms)."""
    out = {}
    for d in directions:
        j = SEAT_DIRECTIONS.index(d)
        entry = {"open": s.model.transmissibility(f, j), "closed": s.model.transmissibility(f, j, s.gain)}
        if measure_f is not None:
            entry["open_fmu"] = cosim.measure_frf(s.plant, j, measure_f, h, plant_params=s.params)
            entry["closed_fmu"] = cosim.measure_frf(
                s.plant, j, measure_f, h_closed or h, controller_fmu=s.controller, plant_params=s.params,
                controller_params=s.controller_params, period=5.0, settle_periods=1)
        out[d] = entry
    return out


def apparent_mass_peaks(s: Setup, measure: bool = True, h: float = 1e-3) -> list[dict]:
    """Open-loop apparent-mass peaks (vertical; fore-aft), analytic and measured through the plant
    FMU at the analytic peak frequency (with the neighbouring lines +-1/period to confirm the
    maximum)."""
    rows = []
    for j, lo, hi in ((1, 1.0, 20.0), (0, 0.3, 20.0)):
        fun = lambda x, j=j: abs(s.model.apparent_mass(x, j)[0])  # noqa: E731
        for fp, vp in s.model.local_peaks(fun, lo, hi):
            row = {"direction": SEAT_DIRECTIONS[j], "f_Hz": fp, "analytic_kg": vp}
            if measure:
                m = cosim.measure_peak(s.plant, j, fp, h, plant_params=s.params)
                am = np.abs(m[LOAD_CHANNELS[j]]) / (2 * math.pi * m.f) ** 2
                row.update({"fmu_f_Hz": float(m.f[1]), "fmu_kg": float(am[1]),
                            "fmu_is_local_max": bool(am[1] >= am[0] and am[1] >= am[2]),
                            "rel_error": float(am[1] / vp - 1.0)})
            rows.append(row)
    return rows


# ---- comfort on a road ------------------------------------------------------------------------------

def comfort(s: Setup, seconds: float = 30.0, skip: float = 2.0, road_class: str = "C",
            speed: float = 20.0, seed: int = 0, h: float = 1e-3) -> dict:
    """ISO 2631-1 evaluation of an ISO 8608 road through the quarter car (the QuarterCarSeat
    FMU, one way: `cosim.road_seat_motion`), plant alone (open loop) and plant + controller
    (closed loop). Returns the table rows, the vibration total values, the actuator summary and
    the two records."""
    seat, road, seat_acc = cosim.road_seat_motion(seconds, h, speed, road_class, seed, fmus=s.fmu_dir)
    ol = cosim.run_plant(s.plant, seat, h, s.params)
    cl = cosim.run_closed_loop(s.plant, s.controller, seat, h, s.params, s.controller_params)
    fs = 1.0 / h
    rows = []
    ev = {}
    for label, ch, w, _ in COMFORT_CHANNELS:
        pair = {}
        for loop, rec in (("open", ol), ("closed", cl)):
            x = seat_acc if ch == "seat_az" else rec[ch]
            pair[loop] = iso2631.evaluate(x, fs, w, skip_s=skip)
        ev[ch] = pair
        o, c = pair["open"], pair["closed"]
        rows.append({
            "channel": label, "signal": ch, "weighting": w,
            "aw_open": o.rms, "aw_closed": c.rms,
            "reduction_pct": 100.0 * (1.0 - c.rms / o.rms) if o.rms > 0 else 0.0,
            "mtvv_open": o.mtvv, "mtvv_closed": c.mtvv, "vdv_open": o.vdv, "vdv_closed": c.vdv,
            "crest_open": o.crest, "crest_closed": c.crest,
        })
    totals = {}
    for loop in ("open", "closed"):
        aw = {"x": ev["x1_ddot"][loop].rms, "z": ev["z1_ddot"][loop].rms}
        totals[f"av_health_seat_contact_{loop}"] = iso2631.vibration_total_value(aw, "health_seated")
        aw_c = dict(aw, ry=ev["theta1_ddot"][loop].rms)
        totals[f"av_comfort_seat_contact_{loop}"] = iso2631.vibration_total_value(aw_c, "comfort_seat")
    i0 = int(round(skip * fs))
    act = actuator_summary(cl, i0)
    return {"rows": rows, "totals": totals, "actuators": act, "open": ol, "closed": cl,
            "seat_acc": seat_acc, "road": road,
            "settings": {"road_class": road_class, "speed_m_s": speed, "seed": seed, "seconds": seconds,
                         "skip_s": skip, "h_s": h}}


# ---- tables -------------------------------------------------------------------------------------------


def fmt(v, nd=4) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (int, np.integer)):
        return str(v)
    if isinstance(v, (float, np.floating)):
        if not math.isfinite(v):
            return "-"
        a = abs(v)
        if a != 0 and (a >= 1e5 or a < 1e-3):
            return f"{v:.{nd - 1}e}"
        return f"{v:.{nd}g}" if a >= 1 else f"{v:.{nd}f}".rstrip("0").rstrip(".") or "0"
    return str(v)


def text_table(rows: list[dict], cols: list[str] | None = None) -> str:
    if not rows:
        return "(empty)"
    cols = cols or list(rows[0])
    cells = [[fmt(r.get(c, "")) for c in cols] for r in rows]
    wid = [max(len(c), *(len(x[i]) for x in cells)) for i, c in enumerate(cols)]
    line = "  ".join(c.rjust(w) for c, w in zip(cols, wid))
    sep = "  ".join("-" * w for w in wid)
    return "\n".join([line, sep] + ["  ".join(x.rjust(w) for x, w in zip(r, wid)) for r in cells])


def html_table(rows: list[dict], cols: list[str] | None = None) -> str:
    if not rows:
        return "<p>(empty)</p>"
    cols = cols or list(rows[0])
    head = "".join(f"<th>{html.escape(c)}</th>" for c in cols)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(fmt(r.get(c, '')))}</td>" for c in cols) + "</tr>"
                   for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def write_csv(path: Path, rows: list[dict]):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as fh:
        if not rows:
            return
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def markdown_tables_to_html(text: str) -> str:
    """A small renderer for the pipe tables and paragraphs of scripts/generate/resonance_table.py's
    markdown output (no external dependency)."""
    out, table = [], []

    def flush():
        if table:
            rows = [[c.strip() for c in r.strip().strip("|").split("|")] for r in table]
            rows = [r for r in rows if not all(re.fullmatch(r":?-{3,}:?", c) for c in r)]
            if rows:
                head = "".join(f"<th>{html.escape(c)}</th>" for c in rows[0])
                body = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows[1:])
                out.append(f"<table><tr>{head}</tr>{body}</table>")
            table.clear()

    for line in text.splitlines():
        if line.strip().startswith("|"):
            table.append(line)
            continue
        flush()
        if line.startswith("#"):
            level = min(len(line) - len(line.lstrip("#")) + 2, 6)
            out.append(f"<h{level}>{html.escape(line.lstrip('#').strip())}</h{level}>")
        elif line.strip():
            out.append(f"<p>{html.escape(line.strip())}</p>")
    flush()
    return "\n".join(out)


# ---- the report ----------------------------------------------------------------------------------------

CSS = """body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:0.6em 0;font-size:0.85em}
td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}
img{max-width:100%;border:1px solid #ddd;margin:0.4em 0}code{background:#f4f4f4}
.note{color:#555;font-size:0.9em}"""


def build_report(out, fmu_dir=None, seconds: float = 30.0, seed: int = 0, road_class: str = "C",
                 speed: float = 20.0, measure: bool = True, resonance_md=DEFAULT_RESONANCE_MD,
                 log=print, plant_params: dict | None = None) -> Path:
    """The report of the occupant `plant_params` (default: the plant's start values, the SPEC
    occupant), the controller designed on it."""
    t_start = time.time()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    s = setup(fmu_dir, plant_params)
    log(f"FMUs: {s.plant}, {s.controller}")
    f = np.geomspace(0.2, 20.0, 300)
    mf = np.geomspace(0.3, 20.0, 24) if measure else None
    log("transmissibility (analytic" + (" + measured through the FMUs)" if measure else ")"))
    tr = transmissibility(s, f, mf, h_closed=2.5e-4)
    pngs = {}
    for d, e in tr.items():
        mo = {ch: (e["open_fmu"].f, e["open_fmu"][ch]) for ch in OUTPUT_CHANNELS} if measure else None
        mc = {ch: (e["closed_fmu"].f, e["closed_fmu"][ch]) for ch in OUTPUT_CHANNELS} if measure else None
        pngs[f"transmissibility_{d}"] = plots.transmissibility(out / f"transmissibility_{d}.png", f, d,
                                                               e["open"], e["closed"], mo, mc)
    log("apparent mass")
    am_peaks = apparent_mass_peaks(s, measure)
    am_curves = {
        "vertical (zs)": {"open loop": s.model.apparent_mass(f, 1), "closed loop": s.model.apparent_mass(f, 1, s.gain)},
        "fore-and-aft (xs)": {"open loop": s.model.apparent_mass(f, 0), "closed loop": s.model.apparent_mass(f, 0, s.gain)},
        "pitch (thetas)": {"open loop": s.model.apparent_mass(f, 2), "closed loop": s.model.apparent_mass(f, 2, s.gain)},
    }
    am_meas = None
    if measure:
        am_meas = {}
        for panel, d in (("vertical (zs)", "zs"), ("fore-and-aft (xs)", "xs"), ("pitch (thetas)", "thetas")):
            j = SEAT_DIRECTIONS.index(d)
            am_meas[panel] = {}
            for label, key in (("open loop", "open_fmu"), ("closed loop", "closed_fmu")):
                m = tr[d][key]
                am_meas[panel][label] = (m.f, m[LOAD_CHANNELS[j]] / (2 * math.pi * m.f) ** 2)
    peaks_ann = {"vertical (zs)": [], "fore-and-aft (xs)": []}
    for r in am_peaks:
        panel = "vertical (zs)" if r["direction"] == "zs" else "fore-and-aft (xs)"
        peaks_ann[panel].append((r["f_Hz"], r["analytic_kg"], f"{r['analytic_kg']:.1f} kg @ {r['f_Hz']:.2f} Hz"))
    pngs["apparent_mass"] = plots.apparent_mass(out / "apparent_mass.png", f, am_curves, am_meas, peaks_ann)

    log(f"comfort: ISO 8608 class {road_class} road at {speed} m/s, {seconds} s")
    cf = comfort(s, seconds, 2.0, road_class, speed, seed)
    ol, cl = cf["open"], cf["closed"]
    keep = ol.t <= min(10.0, ol.t[-1])
    pngs["road_time"] = plots.road_time_histories(out / "road_time.png", ol.t[keep], {
        "road [m]": {"road profile": cf["road"][keep]},
        "seat accel. [m/s²]": {"seat (sprung mass)": cf["seat_acc"][keep]},
        "z1'' [m/s²]": {"open loop": ol["z1_ddot"][keep], "closed loop": cl["z1_ddot"][keep]},
        "head az [m/s²]": {"open loop": ol["head_az"][keep], "closed loop": cl["head_az"][keep]},
        "head ax [m/s²]": {"open loop": ol["head_ax"][keep], "closed loop": cl["head_ax"][keep]},
        "Fz [N]": {"actuator Fz": cl["Fz"][keep]},
    }, f"first {ol.t[keep][-1]:.0f} s of the road run")
    i0 = int(2.0 / ol.h)
    pngs["road_psd"] = plots.psd(out / "road_psd.png", ol.fs, {
        "seat contact vertical z1''": {"seat": cf["seat_acc"][i0:], "open loop": ol["z1_ddot"][i0:], "closed loop": cl["z1_ddot"][i0:]},
        "head vertical": {"open loop": ol["head_az"][i0:], "closed loop": cl["head_az"][i0:]},
        "head fore-aft": {"open loop": ol["head_ax"][i0:], "closed loop": cl["head_ax"][i0:]},
        "head pitch theta2''": {"open loop": ol["theta2_ddot"][i0:], "closed loop": cl["theta2_ddot"][i0:]},
    }, "acceleration PSDs (Welch, 8 s segments)")
    pngs["weightings"] = plots.weightings(out / "weightings.png",
                                          tables={n: iso2631.table_points(n) for n in ("Wk", "Wd", "We")})

    log("resonance tables")
    modes = []
    ol_modes = mode_table(s.model)
    cl_poles = sorted([p for p in s.poles if p.imag > 0], key=abs)
    for i, m in enumerate(ol_modes):
        row = {"mode": i + 1, "open_fn_Hz": m["fn_Hz"], "open_zeta": m["zeta"],
               "undamped_fn_Hz": float(s.model.undamped_frequencies()[i])}
        if i < len(cl_poles):
            p = cl_poles[i]
            row.update({"closed_fn_Hz": abs(p) / (2 * math.pi), "closed_zeta": -p.real / abs(p)})
        modes.append(row)
    peaks = peak_table(s.model, s.gain)
    pngs["peaks_table"] = plots.table_png(
        out / "peaks_table.png", ["input", "output", "open peak", "at Hz", "closed peak", "at Hz", "change dB"],
        [[r["input"], r["output"], fmt(r["open_peak"]), fmt(r["open_f_Hz"], 3), fmt(r["closed_peak"]),
          fmt(r["closed_f_Hz"], 3), f"{r['change_dB']:+.1f}"] for r in peaks],
        "Peak seat-to-output transmissibility 0.2-20 Hz (analytic, FMU gain)")
    external = ""
    res_md = Path(resonance_md) if resonance_md else None
    if res_md is not None and res_md.is_file():
        external = markdown_tables_to_html(res_md.read_text())
        extra_png = res_md.parent / "transmissibility.png"
        if extra_png.is_file():
            shutil.copy(extra_png, out / "resonance_transmissibility.png")
            pngs["resonance_transmissibility"] = out / "resonance_transmissibility.png"

    write_csv(out / "comfort.csv", cf["rows"])
    write_csv(out / "peaks.csv", peaks)
    write_csv(out / "modes.csv", modes)
    write_csv(out / "apparent_mass_peaks.csv", am_peaks)
    summary = {"comfort": cf["rows"], "totals": cf["totals"], "actuators": cf["actuators"],
               "road": cf["settings"], "apparent_mass_peaks": am_peaks, "modes": modes, "peaks": peaks,
               "gain": s.gain.tolist(), "fmus": [str(s.plant), str(s.controller)]}
    if measure:
        errs = {}
        for d, e in tr.items():
            j = SEAT_DIRECTIONS.index(d)
            for loop, key, gain in (("open", "open_fmu", None), ("closed", "closed_fmu", s.gain)):
                m = e[key]
                a = s.model.channels(s.model.frf(m.f, j, gain), m.f, j, gain)
                for ch in ["x1", "z1", "theta1", "theta2", "s3", "head_ax", "head_az"]:
                    errs[f"{loop}/{ch}/{d}"] = float(np.max(np.abs(np.abs(m[ch]) - np.abs(a[ch]))) / np.max(np.abs(a[ch])))
        summary["fmu_vs_continuous_max_rel_error"] = errs
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=float) + "\n")

    def img(key, alt):
        return f'<img src="{pngs[key].name}" alt="{html.escape(alt)}">' if key in pngs else ""

    comfort_cols = ["channel", "weighting", "aw_open", "aw_closed", "reduction_pct", "mtvv_open", "mtvv_closed",
                    "vdv_open", "vdv_closed", "crest_open", "crest_closed"]
    tot = cf["totals"]
    settings = cf["settings"]
    page = f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>seatvib report</title>
<style>{CSS}</style></head><body>
<h1>seatvib analysis report</h1>
<p class="note">SeatedBody5DOF + PolePlacementController, FMUs {html.escape(str(s.plant))} and
{html.escape(str(s.controller))}; nominal parameters = the plant FMU's start values; controller gain K as the
controller FMU reports it (pole_scale/pole_damping at their defaults unless set). Generated by
<code>seatvib report</code> in {time.time() - t_start:.0f} s.</p>

<h2>1. Comfort (ISO 2631-1) on an ISO 8608 class {html.escape(settings['road_class'])} road</h2>
<p>Quarter car (the QuarterCarSeat FMU with its defaults: 300/40 kg, 20 kN/m, 1.5 kN s/m, tyre 200 kN/m,
stiff seat mount, run one way: seat = sprung mass) at {settings['speed_m_s']:g} m/s, seed
{settings['seed']}, {settings['seconds']:g} s at h = {settings['h_s'] * 1e3:g} ms, first {settings['skip_s']:g} s
discarded. Weighted rms a<sub>w</sub> [m/s², rad/s² for pitch], MTVV (1 s running rms) and VDV [m/s<sup>1.75</sup>].</p>
{html_table(cf['rows'], comfort_cols)}
<p>Point vibration total value at the seat contact: health (1.4 a<sub>wx</sub>, a<sub>wz</sub>)
{tot['av_health_seat_contact_open']:.3f} &rarr; {tot['av_health_seat_contact_closed']:.3f} m/s²;
comfort (x, z, 0.4 &times; pitch) {tot['av_comfort_seat_contact_open']:.3f} &rarr;
{tot['av_comfort_seat_contact_closed']:.3f} m/s² ({html.escape(iso2631.comfort_reaction(tot['av_comfort_seat_contact_open']))}
&rarr; {html.escape(iso2631.comfort_reaction(tot['av_comfort_seat_contact_closed']))}, ISO 2631-1 Annex C).
Actuators: peak |Fz| {cf['actuators']['Fz']['peak']:.0f} N (rms {cf['actuators']['Fz']['rms']:.0f} N),
peak |Fx| {cf['actuators']['Fx']['peak']:.1f} N, peak |My| {cf['actuators']['My']['peak']:.2f} N m,
relative vertical stroke {cf['actuators']['stroke_z_peak_m'] * 1e3:.2f} mm.</p>
{img('road_time', 'road time histories')}
{img('road_psd', 'acceleration PSDs')}

<h2>2. Transmissibility, open vs closed loop</h2>
<p>Lines: analytic frequency response of the SPEC model (open loop A; closed loop A - Bu K with the FMU's K,
u = -Kp (q - T ub) - Kv q'). Markers: measured through the FMUs with a periodic multisine (midpoint hold,
open loop h = 1 ms; closed loop: the co-simulated sampled-data loop at h = 0.25 ms, which differs from the
continuous closed loop by the hold by less than 1 %; at h = 1 ms the difference reaches ~3-6 % near 20 Hz because
the controller force is held over each step).</p>
{img('transmissibility_xs', 'transmissibility xs')}
{img('transmissibility_zs', 'transmissibility zs')}
{img('transmissibility_thetas', 'transmissibility thetas')}

<h2>3. Apparent mass</h2>
<p>Force the seat (and the actuators reacting on it) applies to the body per seat acceleration, -seat_F / a<sub>s</sub>
(magnitudes). Open-loop peaks, analytic and measured through the plant FMU at the peak frequency:</p>
{html_table(am_peaks)}
{img('apparent_mass', 'apparent mass')}

<h2>4. Resonances</h2>
{html_table(modes)}
{html_table(peaks)}
{img('peaks_table', 'peak table')}
{('<h3>Resonance table (scripts/generate/resonance_table.py)</h3>' + external) if external else ''}
{img('resonance_transmissibility', 'resonance table transmissibility')}

<h2>5. ISO 2631-1 frequency weightings</h2>
{img('weightings', 'weightings')}
<p class="note">Tables as CSV: comfort.csv, peaks.csv, modes.csv, apparent_mass_peaks.csv; all numbers in summary.json.</p>
</body></html>
"""
    index = out / "index.html"
    index.write_text(page)
    log(f"wrote {index}")
    return index
