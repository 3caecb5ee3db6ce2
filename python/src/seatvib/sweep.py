"""Parameter sweeps and occupant populations, run serially or on Dask.

A sample scales the occupant (masses and inertias m1 m2 m3 J1 J2 by `mass_scale`, springs
kx kz ktheta kh kv by `stiffness_scale`, dampers by `damping_scale`) and sets the controller's
pole rule (`pole_scale`, `pole_damping`). With ``design="nominal"`` (default) the controller is
designed on the nominal occupant (its gains stay fixed while the occupant varies: a robustness
study, docs/controller.md B9); with ``design="matched"`` it is designed on the sampled occupant.

`run_sample` is one task: it runs the FMUs (in its own process on a Dask worker; each worker
extracts the FMUs once into its temporary folder) and returns plain floats:

* ``max_real_pole``: max Re eig(A - Bu K) of the sampled occupant with the FMU's gain K (from
  the SPEC formulas in `frequency`), ``stable``, ``open_max_real_pole``;
* ``worst_peak_change_dB`` / ``mean_peak_change_dB``: the change of the 21 peak
  seat-to-output transmissibilities over 0.2-20 Hz, closed vs open loop (B1 wants <= -2 dB);
  ``z1_zs_peak_closed``;
* ISO 2631-1 on a short ISO 8608 road (class, speed and seed shared by all samples, so every
  sample sees the same road; the QuarterCarSeat FMU's road and seat motion) through the FMUs, open loop (plant alone) and closed loop:
  weighted rms of the seat-contact vertical (Wk of z1_ddot) and fore-aft (Wd of x1_ddot)
  acceleration, head vertical/fore-aft (head_az Wk, head_ax Wd), head pitch (theta2_ddot We),
  their reductions in %, peak and rms |Fz|, peak relative vertical stroke |z1 - zs|.

The results are a pandas DataFrame (CSV or Parquet), one row per sample in sample order, and
identical whether run serially or on a cluster (the same deterministic computation per row).
"""

from __future__ import annotations

import hashlib
import itertools
import logging
import math
import os
import sys
import tempfile
import threading
from pathlib import Path

import numpy as np

from . import cosim, iso2631
from .comfort import B6_CHANNELS, actuator_summary
from .frequency import LinearModel, peak_table
from .interface import DAMPING_PARAMETERS, MASS_PARAMETERS, PARAMETERS, STIFFNESS_PARAMETERS

FACTORS = ["mass_scale", "stiffness_scale", "damping_scale", "pole_scale", "pole_damping"]
DEFAULTS = {"mass_scale": 1.0, "stiffness_scale": 1.0, "damping_scale": 1.0,
            "pole_scale": 1.2, "pole_damping": 0.75}
RANGES = {"mass_scale": (0.8, 1.2), "stiffness_scale": (0.8, 1.2), "damping_scale": (1.0, 1.0),
          "pole_scale": (1.0, 1.35), "pole_damping": (0.7, 0.8)}

def grid(**levels) -> list[dict]:
    """Cartesian product of the given factor levels (other factors at their defaults)."""
    for k in levels:
        if k not in FACTORS:
            raise ValueError(f"unknown factor {k!r}; known: {', '.join(FACTORS)}")
    names = [k for k in FACTORS if k in levels]
    out = []
    for i, combo in enumerate(itertools.product(*[list(levels[k]) for k in names])):
        s = dict(DEFAULTS)
        s.update({k: float(v) for k, v in zip(names, combo)})
        s["sample"] = i
        out.append(s)
    return out


def population(n: int, seed: int = 0, **ranges) -> list[dict]:
    """n samples drawn uniformly in the ranges (default RANGES; give (lo, hi) to override, equal
    bounds fix a factor)."""
    r = dict(RANGES)
    for k, v in ranges.items():
        if k not in FACTORS:
            raise ValueError(f"unknown factor {k!r}; known: {', '.join(FACTORS)}")
        r[k] = tuple(v)
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        s = {k: float(rng.uniform(*r[k])) if r[k][0] != r[k][1] else float(r[k][0]) for k in FACTORS}
        s["sample"] = i
        out.append(s)
    return out


def occupant_params(nominal: dict, sample: dict) -> dict:
    p = dict(nominal)
    for k in MASS_PARAMETERS:
        p[k] = nominal[k] * sample.get("mass_scale", 1.0)
    for k in STIFFNESS_PARAMETERS:
        p[k] = nominal[k] * sample.get("stiffness_scale", 1.0)
    for k in DAMPING_PARAMETERS:
        p[k] = nominal[k] * sample.get("damping_scale", 1.0)
    return p


# ---- FMUs on the workers ------------------------------------------------------------------------

_local_lock = threading.Lock()
_local_files: dict[str, str] = {}


def fmu_blobs(fmu_dir) -> dict:
    """The FMU files' bytes: plant, controller and the QuarterCarSeat vehicle of the road run
    (shipped to the workers, so a remote cluster needs no shared file system)."""
    plant, ctrl = cosim.plant_and_controller(fmu_dir)
    vehicle = cosim.vehicle_fmu("quarter", fmu_dir)
    return {k: (p.name, p.read_bytes()) for k, p in (("plant", plant), ("controller", ctrl), ("vehicle", vehicle))}


def _local_fmu(blob) -> str:
    """Path of the FMU on this process's disk: a path is used as is, (name, bytes) is written
    once per process into a temporary folder (then cosim extracts it once)."""
    if isinstance(blob, (str, os.PathLike)):
        return str(blob)
    name, data = blob
    key = hashlib.sha256(data).hexdigest()
    with _local_lock:
        if key not in _local_files:
            d = tempfile.mkdtemp(prefix=f"seatvib-sweep-{os.getpid()}-")
            path = os.path.join(d, name)
            with open(path, "wb") as fh:
                fh.write(data)
            _local_files[key] = path
        return _local_files[key]


# ---- one task -----------------------------------------------------------------------------------


def run_sample(sample: dict, fmus: dict, design: str = "nominal", road_class: str = "C",
               speed: float = 20.0, road_seed: int = 0, seconds: float = 6.0, skip: float = 1.0,
               h: float = 1e-3, base: dict | None = None) -> dict:
    """Metrics of one sample (see the module docstring). `fmus` maps "plant", "controller" and
    "vehicle" (QuarterCarSeat; default: the one in the default FMU folder) to a path or (file
    name, bytes). `base`: the nominal occupant's parameters over the plant's start values (e.g.
    an .ssv preset), which the sample's factors scale."""
    plant = _local_fmu(fmus["plant"])
    ctrl = _local_fmu(fmus["controller"])
    vehicle = _local_fmu(fmus["vehicle"]) if "vehicle" in fmus else "quarter"
    nominal = cosim.start_values(plant)
    nominal.update(base or {})
    occ = occupant_params(nominal, sample)
    # the controller's copy of the 26 model parameters (not the plant's head point, seat
    # input mode or load options)
    cparams = {k: v for k, v in (nominal if design == "nominal" else occ).items()
               if k in PARAMETERS}
    cparams["pole_scale"] = sample.get("pole_scale", DEFAULTS["pole_scale"])
    cparams["pole_damping"] = sample.get("pole_damping", DEFAULTS["pole_damping"])
    row = {k: sample[k] for k in ["sample"] + FACTORS if k in sample}
    row["design"] = design

    seat, _, _ = cosim.road_seat_motion(seconds, h, speed, road_class, road_seed, vehicle=vehicle)
    ol = cosim.run_plant(plant, seat, h, occ)
    row["error"] = ""
    try:
        cl = cosim.run_closed_loop(plant, ctrl, seat, h, occ, cparams)
    except Exception as e:  # noqa: BLE001 - an unstable loop makes the plant refuse the step
        cl = None
        row["error"] = f"{type(e).__name__}: {e}"
        with cosim.Slave(ctrl, "controller") as c:
            c.start(cparams)
            gain = cosim.controller_gain(c)
    else:
        gain = cl.meta["K"]

    model = LinearModel.from_params(occ)
    row["open_max_real_pole"] = model.max_real_pole()
    row["max_real_pole"] = model.max_real_pole(gain)
    row["stable"] = bool(row["max_real_pole"] < 0)
    peaks = peak_table(model, gain, n=200)
    changes = np.array([r["change_dB"] for r in peaks])
    row["worst_peak_change_dB"] = float(changes.max())
    row["mean_peak_change_dB"] = float(changes.mean())
    row["z1_zs_peak_closed"] = next(r["closed_peak"] for r in peaks if r["input"] == "zs" and r["output"] == "z1")

    fs = 1.0 / h
    for label, out, wname in B6_CHANNELS:
        a_ol = iso2631.weighted_rms(ol[out], fs, wname, skip_s=skip)
        a_cl = iso2631.weighted_rms(cl[out], fs, wname, skip_s=skip) if cl is not None else math.nan
        row[f"aw_{label}_open"] = a_ol
        row[f"aw_{label}_closed"] = a_cl
        row[f"aw_{label}_reduction_pct"] = 100.0 * (1.0 - a_cl / a_ol) if a_ol > 0 else math.nan
    if cl is not None:
        act = actuator_summary(cl, int(round(skip * fs)))
        row["Fz_peak"] = act["Fz"]["peak"]
        row["Fz_rms"] = act["Fz"]["rms"]
        row["stroke_z_peak"] = act["stroke_z_peak_m"]
    else:
        row["Fz_peak"] = row["Fz_rms"] = row["stroke_z_peak"] = math.nan
    return row


# ---- running many ---------------------------------------------------------------------------------


def _frame(rows):
    import pandas as pd

    df = pd.DataFrame(rows)
    if "sample" in df:
        df = df.sort_values("sample", kind="stable").reset_index(drop=True)
    return df


def run_serial(samples, fmus, progress: bool = False, **kw):
    rows = []
    for i, s in enumerate(samples):
        rows.append(run_sample(s, fmus, **kw))
        if progress:
            _bar(i + 1, len(samples))
    if progress:
        sys.stderr.write("\n")
    return _frame(rows)


def _bar(done: int, total: int, width: int = 40):
    k = int(width * done / max(total, 1))
    sys.stderr.write(f"\r[{'#' * k}{'.' * (width - k)}] {done}/{total}")
    sys.stderr.flush()


def local_cluster(n_workers: int = 2, threads_per_worker: int = 1, **kw):
    """A dask.distributed LocalCluster of worker processes (default 2 x 1 thread)."""
    from dask.distributed import LocalCluster

    kw.setdefault("dashboard_address", None)
    kw.setdefault("processes", True)
    kw.setdefault("silence_logs", logging.ERROR)
    return LocalCluster(n_workers=n_workers, threads_per_worker=threads_per_worker, **kw)


def run_dask(samples, fmus, client=None, scheduler: str | None = None, n_workers: int = 2,
             progress: bool = True, **kw):
    """Run the samples as Dask tasks: on `client`, on the scheduler at `scheduler` (an address),
    or on a new local cluster of `n_workers` processes (closed afterwards). The FMU bytes are
    scattered once to every worker."""
    from dask.distributed import Client
    from dask.distributed import progress as dask_progress

    own_cluster = own_client = None
    if client is None:
        if scheduler:
            client = own_client = Client(scheduler)
        else:
            own_cluster = local_cluster(n_workers)
            client = own_client = Client(own_cluster)
    try:
        shipped = {k: (client.scatter(v, broadcast=True) if not isinstance(v, (str, os.PathLike)) else v)
                   for k, v in fmus.items()}
        futures = [client.submit(_run_shipped, s, shipped["plant"], shipped["controller"],
                                 shipped.get("vehicle"), kw, key=f"seatvib-sample-{i}-{_digest(s, kw)}")
                   for i, s in enumerate(samples)]
        if progress:
            dask_progress(futures)
            sys.stderr.write("\n")
        rows = client.gather(futures)
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
    return _frame(rows)


def _run_shipped(sample, plant, controller, vehicle, kw):
    fmus = {"plant": plant, "controller": controller}
    if vehicle is not None:
        fmus["vehicle"] = vehicle
    return run_sample(sample, fmus, **kw)


def _digest(sample, kw) -> str:
    return hashlib.sha1(repr((sorted(sample.items()), sorted(kw.items()))).encode()).hexdigest()[:12]


def write_table(df, path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() in (".parquet", ".pq"):
        df.to_parquet(path, index=False)
    else:
        df.to_csv(path, index=False)
    return path
