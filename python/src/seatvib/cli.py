"""The `seatvib` command: the demo, ISO 2631-1 comfort, daily exposure and shocks (`exposure`),
transmissibility and apparent mass through the FMUs, reports, parameter sweeps, the calibration
of the occupant (`fit`), the SSP and OSP system files (`ssp`, `osp`) and the installed FMU
archives (`fmu-path`).

Every command that runs the occupant takes `--params FILE.ssv` (an SSP 1.0 parameter set, or the
name of a packaged preset: iso5982-mean, spec-default): the plant gets its values as start
values, and the controller is designed on that occupant.

Bad input (a parameter an FMU refuses, a malformed .ssv or CSV, a missing FMU) is reported in
one line naming the file and the reason, exit status 1; `--debug` shows the traceback."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from . import __version__


def _common(p: argparse.ArgumentParser):
    p.add_argument("--fmu-dir", type=Path, default=None,
                   help="folder with SeatedBody5DOF.fmu, PolePlacementController.fmu and QuarterCarSeat.fmu "
                        "(default $SEATVIB_FMU_DIR, the installed FMUs, a source checkout's build/fmus)")
    p.add_argument("--params", type=_preset, default=None, metavar="FILE.ssv",
                   help="occupant parameters (SSP 1.0 .ssv, or a packaged preset: iso5982-mean, spec-default) "
                        "for the plant; the controller is designed on the same occupant (default: the plant's "
                        "start values)")


def _preset(text: str) -> Path:
    from .resources import preset

    return preset(text)


def _plant_params(args) -> dict | None:
    """The --params file's plant parameters (validated), or None."""
    if getattr(args, "params", None) is None:
        return None
    from .ssv import plant_params

    return plant_params(args.params)


def _floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",") if x.strip()]


def _range(text: str) -> tuple[float, float]:
    v = _floats(text)
    if len(v) == 1:
        return (v[0], v[0])
    if len(v) != 2:
        raise argparse.ArgumentTypeError(f"expected LO,HI, got {text!r}")
    return (v[0], v[1])


def _ctrl_params(args) -> dict:
    out = {}
    if getattr(args, "pole_scale", None) is not None:
        out["pole_scale"] = args.pole_scale
    if getattr(args, "pole_damping", None) is not None:
        out["pole_damping"] = args.pole_damping
    return out


# ---- commands -------------------------------------------------------------------------------------


def _longer_than(seconds: float, skip: float, what: str = "--skip"):
    """Refuses a road run that leaves nothing after the skipped start transient."""
    if not seconds > skip:
        raise ValueError(f"--seconds {seconds:g} must exceed {what} {skip:g} (the start transient the "
                         "statistics leave out)")


def cmd_report(args) -> int:
    from .report import build_report

    _longer_than(args.seconds, 2.0, "the report's skipped start of")

    build_report(args.out, args.fmu_dir, seconds=args.seconds, seed=args.seed, road_class=args.road_class,
                 speed=args.speed, measure=not args.no_measure, resonance_md=args.resonance_table,
                 plant_params=_plant_params(args))
    return 0


def cmd_comfort(args) -> int:
    from . import report

    _longer_than(args.seconds, args.skip)
    s = report.setup(args.fmu_dir, _plant_params(args), controller_params=_ctrl_params(args))
    cf = report.comfort(s, args.seconds, args.skip, args.road_class, args.speed, args.seed, args.h)
    cols = ["channel", "weighting", "aw_open", "aw_closed", "reduction_pct", "mtvv_open", "mtvv_closed",
            "vdv_open", "vdv_closed", "crest_open", "crest_closed"]
    st = cf["settings"]
    print(f"ISO 2631-1 on an ISO 8608 class {st['road_class']} road at {st['speed_m_s']:g} m/s through the "
          f"quarter car (QuarterCarSeat FMU), seed {st['seed']}, {st['seconds']:g} s (first {st['skip_s']:g} s skipped), h = {st['h_s']:g} s")
    print(report.text_table(cf["rows"], cols))
    for k, v in cf["totals"].items():
        print(f"{k}: {v:.4f} m/s2")
    a = cf["actuators"]
    print(f"actuators: |Fz| peak {a['Fz']['peak']:.1f} N rms {a['Fz']['rms']:.1f} N, |Fx| peak {a['Fx']['peak']:.2f} N, "
          f"|My| peak {a['My']['peak']:.3f} N m, stroke {a['stroke_z_peak_m'] * 1e3:.2f} mm")
    if args.csv:
        report.write_csv(Path(args.csv), cf["rows"])
    return 0


def cmd_exposure(args) -> int:
    import json

    from . import exposure as ex

    durations = [ex.parse_duration(d) for d in args.duration or []]
    records = [ex.read_csv(f) for f in args.input or []]
    if args.simulate:
        from . import cosim

        _longer_than(args.seconds, args.skip)
        _, _, seat_az = cosim.road_seat_motion(args.seconds, args.h, args.speed, args.road_class, args.seed,
                                               fmus=args.fmu_dir)
        records.append(ex.Record(f"simulated: ISO 8608 class {args.road_class} at {args.speed:g} m/s, seed "
                                 f"{args.seed}, quarter-car seat z", 1.0 / args.h, {"z": seat_az}))
    given = [ex.parse_exposure(e) for e in args.exposure or []]
    if not records and not given:
        raise ValueError("nothing to evaluate: give --input FILE.csv, --simulate or --exposure A_W:DURATION")
    if records and len(durations) != len(records):
        raise ValueError(f"{len(records)} record(s) (--input, --simulate) but {len(durations)} --duration: "
                         "give one daily duration per record, in the same order")
    if not records and durations:
        raise ValueError("--duration belongs to a record (--input, --simulate); --exposure carries its own")
    kw = {"start_age": args.start_age, "years": args.years, "days_per_year": args.days_per_year, "sex": args.sex,
          "conditioning": not args.no_conditioning}
    items = [ex.evaluate_record(r, d, args.skip if args.simulate and r is records[-1] else 0.0, **kw)
             for r, d in zip(records, durations)]
    items += [{"source": f"--exposure {a:g} m/s2", "a_w_dominant": a, "duration_s": t, "a8": ex.a8(a, t)}
              for a, t in given]
    total = ex.summary(items, args.start_age, args.years, args.days_per_year, args.sex)
    rows = []
    for it in items:
        row = {"source": it["source"], "duration_h": it["duration_s"] / 3600.0}
        for axis in ("x", "y", "z"):
            row[f"aw_{axis}"] = it.get("axes", {}).get(axis, {}).get("a_w", float("nan"))
        row.update({"axis": it.get("dominant_axis", "-"), "a_w": it["a_w_dominant"], "A8_part": it["a8"],
                    "VDV_meas": it.get("vdv_measured", float("nan")), "VDV_part": it.get("vdv_exposure", float("nan"))})
        rows.append(row)
    from .report import text_table

    print("Daily exposure, Directive 2002/44/EC (dominant axis max(1.4 a_wx, 1.4 a_wy, a_wz); ISO 2631-1 Wd x/y, Wk z)")
    print(text_table(rows, list(rows[0])))
    h = 3600.0
    print(f"A(8) = {total['a8']:.4f} m/s2 ({total['a8_zone']}; action {ex.A8_ACTION}, limit {ex.A8_LIMIT}); "
          f"exposure time (same mix) to the action value {total['time_to_a8_action_s'] / h:.3g} h, to the limit {total['time_to_a8_limit_s'] / h:.3g} h")
    if "vdv" in total:
        print(f"VDV = {total['vdv']:.4f} m/s1.75 over the day, VDV(8) {total['vdv8']:.4f} ({total['vdv_zone']}; action "
              f"{ex.VDV_ACTION}, limit {ex.VDV_LIMIT}); exposure time to the action value {total['time_to_vdv_action_s'] / h:.3g} h, "
              f"to the limit {total['time_to_vdv_limit_s'] / h:.3g} h")
    else:
        print("VDV: not combined over the day (an --exposure a_w value carries no VDV)")
    print(f"health guidance caution zone: A(8) {total['hgcz_a8']}"
          + (f", VDV {total['hgcz_vdv']}" if "hgcz_vdv" in total else "")
          + f" [{total['hgcz_set']}; other: {total['hgcz_other_set']}]")
    for it in items:
        sh = it.get("shocks")
        if sh is None:
            continue
        if not sh["applies"]:
            print(f"ISO 2631-5:2018, {it['source']}: {sh['note']}")
        else:
            print(f"ISO 2631-5:2018, {it['source']}: {sh['peaks']} peaks, D_z {sh['dz']:.3f} m/s2, D_zd "
                  f"{sh['dzd']:.3f} m/s2, S_d {sh['sd']:.4f} MPa, R {sh['r']:.3f}, injury probability "
                  f"{100 * sh['probability']:.1f} % ({args.sex}, from age {args.start_age:g}, {args.years} years of "
                  f"{args.days_per_year:g} days)" + (f"; {sh['note']}" if sh["note"] else ""))
    if "shocks" in total and len(records) > 1:
        d = total["shocks"]
        print(f"ISO 2631-5:2018, the day over {d['records']} record(s) (Formula 5): D_zd {d['dzd']:.3f} m/s2, "
              f"S_d {d['sd']:.4f} MPa, R {d['r']:.3f}, injury probability {100 * d['probability']:.1f} %")
    if args.json:
        Path(args.json).write_text(json.dumps({"exposures": items, "total": total}, indent=1, default=float) + "\n")
    return 0


def cmd_transmissibility(args) -> int:
    from . import plots, report
    from .frequency import OUTPUT_CHANNELS

    s = report.setup(args.fmu_dir, _plant_params(args), controller_params=_ctrl_params(args))
    f = np.geomspace(args.fmin, args.fmax, args.n)
    mf = np.geomspace(max(args.fmin, 0.3), args.fmax, args.measure) if args.measure else None
    dirs = [args.direction] if args.direction else ["xs", "zs", "thetas"]
    tr = report.transmissibility(s, f, mf, dirs)
    rows = []
    for d, e in tr.items():
        for ch in OUTPUT_CHANNELS:
            o, c = np.abs(e["open"][ch]), np.abs(e["closed"][ch])
            io, ic = int(np.argmax(o)), int(np.argmax(c))
            row = {"input": d, "output": ch, "open_peak": o[io], "open_f_Hz": f[io], "closed_peak": c[ic],
                   "closed_f_Hz": f[ic], "change_dB": 20 * math.log10(c[ic] / o[io])}
            if mf is not None:
                an = s.model.channels(s.model.frf(e["open_fmu"].f, d), e["open_fmu"].f, d)
                key = {"head_x": "head_ax", "head_z": "head_az"}.get(ch, ch)
                row["fmu_open_max_rel_err"] = float(np.max(np.abs(np.abs(e["open_fmu"][key]) - np.abs(an[key])))
                                                    / np.max(np.abs(an[key])))
            rows.append(row)
        if args.out:
            mo = {ch: (e["open_fmu"].f, e["open_fmu"][ch]) for ch in OUTPUT_CHANNELS} if mf is not None else None
            mc = {ch: (e["closed_fmu"].f, e["closed_fmu"][ch]) for ch in OUTPUT_CHANNELS} if mf is not None else None
            png = plots.transmissibility(Path(args.out) / f"transmissibility_{d}.png", f, d, e["open"], e["closed"], mo, mc)
            print(f"wrote {png}", file=sys.stderr)
    print("Peak seat-displacement transmissibility (analytic; closed loop with the controller FMU's K)")
    print(report.text_table(rows))
    if args.csv:
        report.write_csv(Path(args.csv), rows)
    return 0


def cmd_apparent_mass(args) -> int:
    from . import report

    s = report.setup(args.fmu_dir, _plant_params(args))
    rows = report.apparent_mass_peaks(s, measure=not args.no_measure)
    print("Open-loop apparent-mass peaks (|-seat_F / seat acceleration|), analytic and through the plant FMU")
    print(report.text_table(rows))
    return 0


def cmd_modes(args) -> int:
    from . import report
    from .frequency import mode_table

    s = report.setup(args.fmu_dir, _plant_params(args), controller_params=_ctrl_params(args))
    ol = mode_table(s.model)
    cl = mode_table(s.model, s.gain)
    rows = [{"mode": i + 1, "open_fn_Hz": o["fn_Hz"], "open_zeta": o["zeta"],
             "closed_fn_Hz": c["fn_Hz"], "closed_zeta": c["zeta"]} for i, (o, c) in enumerate(zip(ol, cl))]
    print("Poles: open loop (A) and closed loop (A - Bu K, K from the controller FMU)")
    print(report.text_table(rows))
    return 0


def cmd_weighting(args) -> int:
    from . import iso2631, report

    names = args.name or ["Wk", "Wd", "We", "Wf"]
    f = iso2631.NOMINAL_THIRD_OCTAVES if not args.exact else list(iso2631.third_octave_centres())
    rows = []
    for fk in f:
        row = {"f_Hz": fk}
        for n in names:
            row[n] = float(iso2631.weighting_magnitude(n, fk))
        rows.append(row)
    print("ISO 2631-1 weighting factors |W(f)| of the analogue filters")
    print(report.text_table(rows))
    return 0


def cmd_sweep(args) -> int:
    from . import sweep

    _longer_than(args.seconds, 1.0, "the sweep's skipped start of")
    if args.random is not None:
        ranges = {k: getattr(args, k) for k in sweep.FACTORS if getattr(args, k) is not None}
        samples = sweep.population(args.random, args.seed, **{k: _range(v) for k, v in ranges.items()})
    else:
        levels = {k: _floats(getattr(args, k)) for k in sweep.FACTORS if getattr(args, k) is not None}
        if not levels:
            levels = {"mass_scale": [0.8, 1.0, 1.2], "stiffness_scale": [0.8, 1.0, 1.2]}
        samples = sweep.grid(**levels)
    fmus = sweep.fmu_blobs(args.fmu_dir)
    kw = {"design": args.design, "road_class": args.road_class, "speed": args.speed, "road_seed": args.road_seed,
          "seconds": args.seconds}
    if args.params is not None:
        kw["base"] = _plant_params(args)
    progress = sys.stderr.isatty() if args.progress == "auto" else args.progress == "on"
    print(f"{len(samples)} samples, scheduler: {args.scheduler or 'local cluster (' + str(args.workers) + ' processes)'}",
          file=sys.stderr)
    if args.scheduler == "serial":
        df = sweep.run_serial(samples, fmus, progress=progress, **kw)
    else:
        df = sweep.run_dask(samples, fmus, scheduler=args.scheduler, n_workers=args.workers, progress=progress, **kw)
    path = sweep.write_table(df, args.out)
    print(f"wrote {path} ({len(df)} rows)", file=sys.stderr)
    cols = ["sample"] + [k for k in sweep.FACTORS if df[k].nunique() > 1] + [
        "max_real_pole", "worst_peak_change_dB", "aw_seat_z_reduction_pct", "aw_head_pitch_reduction_pct", "Fz_peak"]
    print(df[cols].to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    return 0


def cmd_fit(args) -> int:
    from . import fit as F
    from . import report
    from .ssv import plant_params, write_ssv

    start = F.default_params()
    if args.params is not None:
        start.update(plant_params(args.params))
    for item in args.start or []:
        k, _, v = item.partition("=")
        if k not in F.FITTABLE or not v:
            raise SystemExit(f"--start {item!r}: expected NAME=VALUE with NAME a plant parameter")
        start[k] = float(v)
    names = [n.strip() for n in args.fit.split(",") if n.strip()]
    bounds = {}
    for item in args.bounds or []:
        k, _, rng = item.partition("=")
        lo, _, hi = rng.partition(":")
        try:
            bounds[k] = (float(lo), float(hi))
        except ValueError:
            raise SystemExit(f"--bounds {item!r}: expected NAME=LO:HI") from None
    try:
        targets = [F.parse_target(t, start, args.phase_weight) for t in (args.target or ["iso5982", "am-band"])]
    except (ValueError, F.CsvError) as e:
        raise SystemExit(f"seatvib fit: {e}") from None
    validator = None
    if args.validate == "fmu":
        plant, _ = __import__("seatvib.cosim", fromlist=["x"]).plant_and_controller(args.fmu_dir)
        validator = F.FmuValidator(plant)
    try:
        res = F.fit(targets, names, start=start, bounds=bounds, validator=validator,
                    max_nfev=args.max_nfev, tol=args.tol)
    except ValueError as e:
        where = f"{args.params}: " if args.params is not None and "start parameter set" in str(e) else ""
        raise SystemExit(f"seatvib fit: {where}{e}") from None
    finally:
        if validator is not None:
            validator.close()
    print(f"fitted {len(names)} parameters to {len(targets)} target(s): {res.message} "
          f"({res.evaluations} evaluations, {res.rejected} candidates refused by the {res.validator} check)")
    print(report.text_table(res.table()))
    print("residual per target (rms over its frequencies; a band: the distance outside it)")
    print(report.text_table(res.residual_table()))
    iso = F.iso_summary(res.params)
    am = F.apparent_mass_summary(res.params)
    print(f"ISO 5982 mean: rms |H| deviation 0.5-20 Hz {iso['rms']:.4f}; |H(4 Hz)| = {iso['H4']:.3f}, "
          f"|H(5 Hz)| = {iso['H5']:.3f}; peak {iso['peak']:.3f} at {iso['peak_f_Hz']:.2f} Hz")
    print(f"normalised vertical apparent mass: peak {am['am_z_peak']:.3f} at {am['am_z_peak_f_Hz']:.2f} Hz; "
          f"fore-aft apparent-mass peaks below 3 Hz: "
          + ", ".join(f"{v:.1f} kg at {f:.2f} Hz" for f, v in am["am_x_peaks_below_3Hz"]))
    out = Path(args.out)
    values = {k: res.params[k] for k in F.FITTABLE}
    desc = (f"seatvib fit of {', '.join(names)} to {', '.join(t.name for t in targets)}; "
            f"ISO 5982 rms {iso['rms']:.4f}")
    ssv = write_ssv(out.with_suffix(".ssv"), values, args.name or out.stem, desc)
    png = F.plot_fit(out.with_suffix(".png"), res)
    report.write_csv(out.with_name(out.stem + "_parameters.csv"), res.table())
    print(f"wrote {ssv}, {png}", file=sys.stderr)
    return 0


def cmd_demo(args) -> int:
    from . import demo

    return demo.run(args)


def cmd_ssp(args) -> int:
    from . import ssp

    if args.params is not None:
        from . import cosim
        from .fit import check_params
        from .ssv import plant_params

        args.params = str(_preset(args.params))
        # the package only binds the values: refuse a set the plant would refuse when run
        plant = cosim.plant_and_controller(cosim.fmu_dir(args.fmu_dir))[0]
        reason = check_params({**cosim.start_values(plant), **plant_params(args.params)})
        if reason:
            raise ValueError(f"{args.params}: the plant FMU would refuse it: {reason}")
    return ssp.run(args)


def cmd_osp(args) -> int:
    from . import osp

    return osp.run(args)


def cmd_fmu_path(args) -> int:
    from .resources import fmu_path

    print(fmu_path(args.name, fmi3=args.fmi3, fmus=args.fmu_dir))
    return 0


# ---- parser ----------------------------------------------------------------------------------------


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="seatvib", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"seatvib {__version__}")
    ap.add_argument("--debug", action="store_true",
                    help="on an error, show the Python traceback and every FMU log message")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True)

    from . import demo, osp, ssp

    p = sub.add_parser("demo", help="a road through a vehicle FMU, the body on its seat, open vs closed loop",
                       description=demo.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    demo.add_arguments(p)
    p.set_defaults(fn=cmd_demo)

    p = sub.add_parser("ssp", help="write the coupled systems as SSP 1.0 packages (.ssp)",
                       description=ssp.__doc__.split("\n\n")[0])
    ssp.add_arguments(p)
    p.set_defaults(fn=cmd_ssp)

    p = sub.add_parser("osp", help="write the coupled systems as OSP system structures (libcosim)",
                       description=osp.__doc__.split("\n\n")[0])
    osp.add_arguments(p)
    p.set_defaults(fn=cmd_osp)

    p = sub.add_parser("fmu-path", help="print the path of an installed FMU archive (for fmpy and other tools)")
    p.add_argument("name", metavar="NAME", help="model identifier, e.g. SeatedBody5DOF")
    p.add_argument("--fmi3", action="store_true", help="the FMI 3.0 archive (default FMI 2.0)")
    p.add_argument("--fmu-dir", type=Path, default=None, help="look in this folder instead")
    p.set_defaults(fn=cmd_fmu_path)

    p = sub.add_parser("report", help="write an HTML report (index.html + PNGs + CSV) of every analysis")
    _common(p)
    p.add_argument("--out", type=Path, default=Path("build/report"), help="output folder (default build/report)")
    p.add_argument("--seconds", type=float, default=30.0, help="road run length [s] (default 30)")
    p.add_argument("--seed", type=int, default=0, help="road generator seed")
    p.add_argument("--road-class", default="C", help="ISO 8608 class A-H (default C)")
    p.add_argument("--speed", type=float, default=20.0, help="vehicle speed [m/s] (default 20)")
    p.add_argument("--no-measure", action="store_true", help="analytic curves only (no FMU frequency sweeps)")
    p.add_argument("--resonance-table", type=Path, default=Path("build/results/resonance_table.md"),
                   help="scripts/generate/resonance_table.py's markdown output to include if present")
    p.set_defaults(fn=cmd_report)

    p = sub.add_parser("comfort", help="ISO 2631-1 comfort table on an ISO 8608 road, open vs closed loop")
    _common(p)
    p.add_argument("--seconds", type=float, default=30.0)
    p.add_argument("--skip", type=float, default=2.0, help="start transient to discard [s]")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--road-class", default="C")
    p.add_argument("--speed", type=float, default=20.0)
    p.add_argument("--h", type=float, default=1e-3, help="communication step [s]")
    p.add_argument("--pole-scale", type=float)
    p.add_argument("--pole-damping", type=float)
    p.add_argument("--csv", help="also write the table as CSV")
    p.set_defaults(fn=cmd_comfort)

    p = sub.add_parser("exposure", help="daily exposure A(8), VDV (Directive 2002/44/EC) and ISO 2631-5 shocks",
                       description="Daily whole-body exposure from measured CSVs (header, then time [s] and z or x,y,z "
                                   "[m/s2]), a simulated road run or given a_w values: a_w per axis (ISO 2631-1), "
                                   "A(8), VDV, action/limit values and the times to reach them, the ISO 2631-1 "
                                   "health guidance caution zone, and ISO 2631-5:2018 (D_z, S_d, R, injury probability).")
    p.add_argument("--input", action="append", type=Path, metavar="FILE.csv", help="a measured record (repeatable)")
    p.add_argument("--duration", action="append", metavar="T",
                   help="daily duration of each record, in order (4h, 30min, 900s; repeatable)")
    p.add_argument("--exposure", action="append", metavar="A_W:T",
                   help="a further exposure of dominant-axis a_w [m/s2] for T (e.g. 0.6:2h; repeatable)")
    p.add_argument("--simulate", action="store_true",
                   help="add a simulated record: the quarter car's seat z on an ISO 8608 road (its --duration last)")
    p.add_argument("--fmu-dir", type=Path, default=None, help="folder with QuarterCarSeat.fmu (for --simulate)")
    p.add_argument("--seconds", type=float, default=60.0, help="simulated run length [s] (default 60)")
    p.add_argument("--skip", type=float, default=2.0, help="simulated start transient to discard [s] (default 2)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--road-class", default="C")
    p.add_argument("--speed", type=float, default=20.0)
    p.add_argument("--h", type=float, default=1e-3, help="simulation step [s]")
    p.add_argument("--sex", choices=["male", "female"], default="male", help="ISO 2631-5 Annex C model (default male)")
    p.add_argument("--start-age", type=float, default=20.0, help="ISO 2631-5: age at the start of exposure (default 20)")
    p.add_argument("--years", type=int, default=40, help="ISO 2631-5: years of exposure (default 40)")
    p.add_argument("--days-per-year", type=float, default=240.0, help="ISO 2631-5: exposure days a year (default 240)")
    p.add_argument("--no-conditioning", action="store_true",
                   help="ISO 2631-5: take the z record as already conditioned (no mean removal, no clause 5.1 "
                        "0.01 Hz high pass / 80 Hz low pass)")
    p.add_argument("--json", type=Path, metavar="PATH", help="also write every number as JSON")
    p.set_defaults(fn=cmd_exposure)

    p = sub.add_parser("transmissibility", help="transmissibility peaks open vs closed loop (and plots)")
    _common(p)
    p.add_argument("--direction", choices=["xs", "zs", "thetas"])
    p.add_argument("--fmin", type=float, default=0.2)
    p.add_argument("--fmax", type=float, default=20.0)
    p.add_argument("--n", type=int, default=300, help="analytic frequency points")
    p.add_argument("--measure", type=int, default=0, metavar="N",
                   help="also measure N frequencies through the FMUs (multisine)")
    p.add_argument("--pole-scale", type=float)
    p.add_argument("--pole-damping", type=float)
    p.add_argument("--out", help="folder for transmissibility_<dir>.png")
    p.add_argument("--csv")
    p.set_defaults(fn=cmd_transmissibility)

    p = sub.add_parser("apparent-mass", help="apparent-mass peaks, analytic and through the plant FMU")
    _common(p)
    p.add_argument("--no-measure", action="store_true")
    p.set_defaults(fn=cmd_apparent_mass)

    p = sub.add_parser("modes", help="open- and closed-loop poles (natural frequency, damping)")
    _common(p)
    p.add_argument("--pole-scale", type=float)
    p.add_argument("--pole-damping", type=float)
    p.set_defaults(fn=cmd_modes)

    p = sub.add_parser("weighting", help="print the ISO 2631-1 weighting factors (Wk, Wd, We, Wf, Wc, Wj)")
    p.add_argument("--name", action="append", choices=["Wk", "Wd", "We", "Wf", "Wc", "Wj"])
    p.add_argument("--exact", action="store_true", help="exact 10^(n/10) centre frequencies")
    p.set_defaults(fn=cmd_weighting)

    p = sub.add_parser("sweep", help="grid or random population of occupants/controller settings on Dask")
    _common(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--random", type=int, metavar="N", help="N random samples (factor options are LO,HI ranges)")
    g.add_argument("--grid", action="store_true", help="grid (factor options are comma-separated levels; default)")
    for k, what in (("mass_scale", "occupant masses and inertias"), ("stiffness_scale", "occupant springs"),
                    ("damping_scale", "occupant dampers"), ("pole_scale", "controller pole_scale"),
                    ("pole_damping", "controller pole_damping")):
        p.add_argument("--" + k.replace("_", "-"), dest=k, metavar="VALUES", help=f"{what}: levels or LO,HI")
    p.add_argument("--seed", type=int, default=0, help="population seed")
    p.add_argument("--design", choices=["nominal", "matched"], default="nominal",
                   help="controller designed on the nominal occupant (fixed gains) or on each sample")
    p.add_argument("--road-class", default="C")
    p.add_argument("--speed", type=float, default=20.0)
    p.add_argument("--road-seed", type=int, default=0)
    p.add_argument("--seconds", type=float, default=6.0, help="road run per sample [s]")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="existing Dask scheduler (tcp://host:8786), or 'serial'; default: a local cluster")
    p.add_argument("--workers", type=int, default=2, help="local cluster processes (1 thread each)")
    p.add_argument("--progress", choices=["auto", "on", "off"], default="auto")
    p.add_argument("--out", type=Path, default=Path("build/sweep.csv"), help=".csv or .parquet")
    p.set_defaults(fn=cmd_sweep)
    p = sub.add_parser("fit", help="fit occupant parameters to ISO 5982, the apparent-mass band or measured CSVs",
                       description="Least-squares fit (scipy least_squares, bounds) of plant parameters to "
                                   "frequency-response targets; writes OUT.ssv, OUT.png and OUT_parameters.csv.")
    _common(p)
    p.add_argument("--fit", required=True, metavar="NAMES",
                   help="comma-separated parameters to fit (any of the 26 model parameters, head_point_x, head_point_z)")
    p.add_argument("--target", action="append", metavar="SPEC",
                   help="iso5982, am-band, b1 (docs/controller.md bar B1 of the default controller designed on the candidate), "
                        "two-peaks[:QUANTITY] (two local peaks below 3 Hz, default apparent_mass_x), "
                        "keep:QUANTITY or QUANTITY=FILE.csv, each optionally @WEIGHT[,PHASE_WEIGHT] "
                        "(repeatable; default iso5982 and am-band). QUANTITY: apparent_mass_z, apparent_mass_x, "
                        "transmissibility_head_z, transmissibility_head_x, transmissibility_head_pitch, "
                        "cross_apparent_mass_xz; FILE.csv columns frequency_hz,modulus,phase_deg (SI)")
    p.add_argument("--bounds", action="append", metavar="NAME=LO:HI", help="search interval of a parameter")
    p.add_argument("--start", action="append", metavar="NAME=VALUE", help="start value (after --params)")
    p.add_argument("--phase-weight", type=float, default=1.0,
                   help="weight of the phase residuals relative to the modulus ones, for targets without their own (default 1)")
    p.add_argument("--validate", choices=["rules", "fmu"], default="rules",
                   help="check each candidate with the plant's validation rules in Python (default) or by "
                        "initialising the plant FMU with it")
    p.add_argument("--out", default="build/fit/fit", help="output path without suffix (default build/fit/fit)")
    p.add_argument("--max-nfev", type=int, default=2000, help="at most this many optimiser evaluations (default 2000)")
    p.add_argument("--tol", type=float, default=1e-12, help="ftol = xtol = gtol of least_squares (default 1e-12)")
    p.add_argument("--name", help="name of the .ssv parameter set (default: the --out file name)")
    p.set_defaults(fn=cmd_fit)
    return ap


# The exceptions that mean bad input (a file, a parameter, an FMU's refusal): reported in one
# line. Anything else is a bug: reported in one line too, with a pointer to --debug.
_USER_ERRORS = (ValueError, OSError, RuntimeError, KeyError, LookupError)


def error_message(command: str, exc: BaseException, params=None) -> str:
    """The one-line report of `exc` raised by `seatvib COMMAND`: the FMU's refusal with the
    --params file that carried the parameter, a file error with its path, ..."""
    from fmpy.fmi1 import FMICallException

    from .fmu import FmuCallError

    text = " ".join(str(exc).split()) or type(exc).__name__
    if isinstance(exc, FileNotFoundError) and exc.filename and str(exc.filename) not in text:
        text = f"{exc.filename}: {exc.strerror or text}"
    if isinstance(exc, FMICallException) and not isinstance(exc, FmuCallError):
        text = f"an FMU refused a call: {text}"
    if isinstance(exc, FMICallException) and params is not None:
        text = f"{params}: {text}"
    if not isinstance(exc, _USER_ERRORS + (FMICallException,)):
        text = f"internal error ({type(exc).__name__}): {text} (rerun with --debug for the traceback)"
    return f"seatvib {command}: {text}"


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    if args.debug:
        return int(args.fn(args) or 0)
    from . import fmu

    # the FMUs' error messages become part of the one-line report (fmu.FmuCallError)
    fmu.echo_log(True, errors=False)
    try:
        return int(args.fn(args) or 0)
    except KeyboardInterrupt:
        print(f"seatvib {args.command}: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001 - every error is reported in one line, --debug shows more
        print(error_message(args.command, e, getattr(args, "params", None)), file=sys.stderr)
        return 1
    finally:
        fmu.echo_log(True)


if __name__ == "__main__":
    sys.exit(main())
