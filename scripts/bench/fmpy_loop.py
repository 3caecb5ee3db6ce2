"""The plant + controller loop in fmpy (FMU2Slave), and the same loop with the PythonFMU peer plant.

Run with .venv/bin/python (scripts/bench.sh does, after building the FMUs). Prints one
`ROW\tname\tmedian\tmin\tmax\tunit\ttarget\tmet` line per result on stdout (the format of the
native master), progress on stderr.

The loop is the native master's (crates/bench/src/master.rs, ClosedLoop): per step k,
plant getReal(10 states) -> controller setReal(states, seat position) -> controller getReal(Fx Fz
My) -> controller doStep -> plant setReal(seat motion, Fx Fz My) -> plant getReal(accelerations,
head, seat loads) -> plant doStep: seven FMI calls through fmpy's FMU2Slave methods, as a Python
user writes it.

Measured, each as the median and min-max of --runs runs after one warm-up run:
- wall time per loop step with SeatedBody5DOF + PolePlacementController;
- the share of it inside the FMU calls: fmpy keeps the raw ctypes functions in
  FMU2Slave._functions; a second pass wraps them in timers (perf_counter_ns around each call, the
  timer's own cost subtracted), so "inside" includes ctypes' argument conversion, an upper
  bound on the FMUs' own time. With --native-loop-ns (the native master's time for the same
  seven calls) the FMUs' own share is native / fmpy wall;
- the same with the PythonFMU peer plant (scripts/bench/pythonfmu_peer, built by --build-peer):
  wall per step, time inside the plant's four calls per step for both plants and their ratio;
  with --native-plant-ns (the native master's time for the plant's four calls) also the ratio
  of the plants' own times: the ctypes cost (Rust inside minus Rust native, the same calls with
  the same arrays for both) is taken off the peer's inside time;
- agreement of the two plants (same model, same exact hold): max relative state difference.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import fmpy
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "src"))  # seatvib, also when it is not installed

from seatvib.interface import (ACCELERATIONS, ACTUATORS, CONTROLLER_ID, HEAD, LOADS,  # noqa: E402
                               PLANT_ID, SEAT_INPUTS, STATES)
from table import fmt  # noqa: E402 - scripts/bench/table.py, beside this file

PLANT = PLANT_ID
CONTROLLER = CONTROLLER_ID
PEER = "SeatedBody5DOFPeer"
H = 1e-3

SEAT = SEAT_INPUTS
OTHER = ACCELERATIONS + HEAD + LOADS


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def _emit(name: str, med: float, lo: float, hi: float, unit: str, target: tuple[str, float] | None) -> None:
    """One ROW line on stdout (median, min, max, unit, target, met?) and its echo on stderr."""
    if target is None:
        t, met = "-", "-"
    else:
        op, bound = target
        t = f"{op} {fmt(bound)}"
        met = "yes" if (med <= bound if op == "<=" else med >= bound) else "NO"
    print(f"ROW\t{name}\t{fmt(med)}\t{fmt(lo)}\t{fmt(hi)}\t{unit}\t{t}\t{met}", flush=True)
    log(f"  {name:<62} {fmt(med):>10} [{fmt(lo)} .. {fmt(hi)}] {unit}")


def row(name: str, values: list[float], unit: str, target: tuple[str, float] | None = None) -> None:
    _emit(name, statistics.median(values), min(values), max(values), unit, target)


def row_ratio(name: str, num: list[float], den: list[float], unit: str,
              target: tuple[str, float] | None = None) -> None:
    """A ratio of two separately measured quantities: median / median, with the range
    min(num) / max(den) .. max(num) / min(den)."""
    _emit(name, statistics.median(num) / statistics.median(den), min(num) / max(den), max(num) / min(den),
          unit, target)


def seat_motion(k: int, h: float) -> list[float]:
    """The native master's seat motion (crates/bench/src/lib.rs, seat_motion)."""
    t = k * h
    wx, wz, wp = 2 * math.pi * 1.3, 2 * math.pi * 2.0, 2 * math.pi * 0.7
    a = 5e-3
    return [
        a * math.sin(wx * t),
        a * math.sin(wz * t),
        a * math.sin(wp * t),
        a * wx * math.cos(wx * t),
        a * wz * math.cos(wz * t),
        a * wp * math.cos(wp * t),
    ]


class Timed:
    """A raw ctypes function with a timer: what fmpy's `_call` sees (restype, argtypes)."""

    __slots__ = ("f", "restype", "argtypes", "argnames", "ns")

    def __init__(self, f):
        self.f = f
        self.restype = f.restype
        self.argtypes = f.argtypes
        self.argnames = getattr(f, "argnames", None)
        self.ns = 0

    def __call__(self, *args):
        t0 = time.perf_counter_ns()
        r = self.f(*args)
        self.ns += time.perf_counter_ns() - t0
        return r


def timer_overhead_ns() -> float:
    """Cost of one perf_counter_ns pair as Timed uses it (subtracted per call)."""
    n = 200_000
    pc = time.perf_counter_ns
    acc = 0
    for _ in range(n):
        t0 = pc()
        acc += pc() - t0
    return acc / n


class Fmu:
    """An extracted FMU and an initialised FMU2Slave instance."""

    def __init__(self, path: Path, tmp: Path, name: str):
        self.md = fmpy.read_model_description(str(path))
        unzip = fmpy.extract(str(path), unzipdir=str(tmp / name))
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.timers: list[Timed] = []

    def vrs(self, names: list[str]) -> list[int]:
        return [self.vr[n] for n in names]

    def time_calls(self) -> None:
        """Wraps fmi2SetReal, fmi2GetReal and fmi2DoStep in timers."""
        for name in ("fmi2SetReal", "fmi2GetReal", "fmi2DoStep"):
            t = Timed(self.slave._functions[name])
            self.slave._functions[name] = t
            self.timers.append(t)

    def inside_ns(self) -> int:
        return sum(t.ns for t in self.timers)

    def reset_timers(self) -> None:
        for t in self.timers:
            t.ns = 0

    def free(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()


class Loop:
    """The plant + controller loop of the native master, through FMU2Slave methods."""

    def __init__(self, plant: Fmu, ctrl: Fmu, h: float = H):
        self.plant, self.ctrl, self.h = plant, ctrl, h
        self.p_states = plant.vrs(STATES)
        self.p_inputs = plant.vrs(SEAT + ACTUATORS)
        self.p_other = plant.vrs(OTHER)
        self.c_inputs = ctrl.vrs(STATES + SEAT[:3])
        self.c_outputs = ctrl.vrs(ACTUATORS)
        self.t = 0.0
        self.k = 0
        self.states: list[float] = []

    def run(self, n: int, motion: list[list[float]], record: list | None = None) -> float:
        """n loop steps; returns the wall time in ns."""
        p, c, h = self.plant.slave, self.ctrl.slave, self.h
        p_states, p_inputs, p_other = self.p_states, self.p_inputs, self.p_other
        c_inputs, c_outputs = self.c_inputs, self.c_outputs
        m = len(motion)
        t = self.t
        k = self.k
        start = time.perf_counter_ns()
        for _ in range(n):
            w = motion[k % m]
            xs = p.getReal(p_states)
            c.setReal(c_inputs, xs + w[:3])
            u = c.getReal(c_outputs)
            c.doStep(t, h)
            p.setReal(p_inputs, w + u)
            p.getReal(p_other)
            p.doStep(t, h)
            t += h
            k += 1
            if record is not None:
                record.append(xs)
        elapsed = time.perf_counter_ns() - start
        self.t, self.k = t, k
        return elapsed


def measure(loop: Loop, runs: int, steps: int, motion) -> list[float]:
    """ns per step of each run, after one warm-up run."""
    loop.run(steps, motion)
    return [loop.run(steps, motion) / steps for _ in range(runs)]


def measure_inside(loop: Loop, runs: int, steps: int, motion, overhead: float):
    """Per run: (wall ns/step, plant-inside ns/step, controller-inside ns/step), timers on."""
    loop.plant.time_calls()
    loop.ctrl.time_calls()
    loop.run(steps, motion)
    out = []
    for _ in range(runs):
        loop.plant.reset_timers()
        loop.ctrl.reset_timers()
        wall = loop.run(steps, motion)
        # four timed plant calls (getReal, setReal, getReal, doStep) and three controller
        # calls (setReal, getReal, doStep) per step
        p_in = loop.plant.inside_ns() - 4 * steps * overhead
        c_in = loop.ctrl.inside_ns() - 3 * steps * overhead
        out.append((wall / steps, p_in / steps, c_in / steps))
    return out


def build_peer(plant_fmu: Path, dest: Path) -> Path:
    """Builds the PythonFMU peer into dest with the plant's default parameters."""
    md = fmpy.read_model_description(str(plant_fmu))
    params = {
        v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"
    }
    dest.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="seatvib-peer-") as tmp:
        src = Path(tmp)
        shutil.copy(Path(__file__).parent / "pythonfmu_peer" / "seated_body_peer.py", src)
        (src / "params.json").write_text(json.dumps(params, indent=1))
        subprocess.run(
            [
                sys.executable,
                "-m",
                "pythonfmu",
                "build",
                "-f",
                str(src / "seated_body_peer.py"),
                str(src / "params.json"),
                "-d",
                str(dest),
            ],
            check=True,
            stdout=subprocess.DEVNULL,
        )
    fmu = dest / f"{PEER}.fmu"
    if not fmu.is_file():
        raise SystemExit(f"pythonfmu build did not write {fmu}")
    return fmu


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu-dir", type=Path, default=ROOT / "build" / "fmus")
    ap.add_argument("--bench-dir", type=Path, default=ROOT / "build" / "bench")
    ap.add_argument("--build-peer", action="store_true", help="(re)build the PythonFMU peer")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--steps", type=int, default=20_000, help="steps per run, Rust plant")
    ap.add_argument("--peer-steps", type=int, default=4_000, help="steps per run, peer plant")
    ap.add_argument("--native-loop-ns", type=float, default=None,
                    help="the native master's ns per loop step (for the FMUs' own share)")
    ap.add_argument("--native-plant-ns", type=float, default=None,
                    help="the native master's ns for the plant's 4 calls of a loop step")
    args = ap.parse_args()

    plant_path = args.fmu_dir / f"{PLANT}.fmu"
    ctrl_path = args.fmu_dir / f"{CONTROLLER}.fmu"
    for p in (plant_path, ctrl_path):
        if not p.is_file():
            raise SystemExit(f"{p} is missing: run `bash scripts/build_fmus.sh` first")
    peer_path = args.bench_dir / f"{PEER}.fmu"
    if args.build_peer or not peer_path.is_file():
        log(f"building the PythonFMU peer into {args.bench_dir}")
        peer_path = build_peer(plant_path, args.bench_dir)

    motion = [seat_motion(k, H) for k in range(10_000)]
    overhead = timer_overhead_ns()
    log(f"fmpy {fmpy.__version__}; timer pair {overhead:.0f} ns (subtracted per timed call)")

    with tempfile.TemporaryDirectory(prefix="seatvib-fmpy-") as tmpdir:
        tmp = Path(tmpdir)

        # 1. Rust plant + controller: wall time, then the share inside the FMU calls.
        plant, ctrl = Fmu(plant_path, tmp, "plant"), Fmu(ctrl_path, tmp, "ctrl")
        loop = Loop(plant, ctrl)
        wall = measure(loop, args.runs, args.steps, motion)
        row("fmpy loop (plant + controller): wall per step", [w / 1e3 for w in wall], "us")
        inside = measure_inside(loop, args.runs, args.steps, motion, overhead)
        row("fmpy loop: share inside the FMU calls (incl. ctypes)",
            [100 * (p + c) / w for w, p, c in inside], "%")
        rust_plant_calls = [p for _, p, _ in inside]
        row("fmpy loop: plant's 4 calls per step (incl. ctypes), Rust plant",
            [p / 1e3 for p in rust_plant_calls], "us")
        if args.native_loop_ns:
            row("fmpy loop: FMUs' own share (native loop ns / fmpy wall)",
                [100 * args.native_loop_ns / w for w in wall], "%", ("<=", 5.0))
        plant.free()
        ctrl.free()

        # 2. The PythonFMU peer plant + the Rust controller, same loop.
        peer, ctrl = Fmu(peer_path, tmp, "peer"), Fmu(ctrl_path, tmp, "ctrl2")
        loop = Loop(peer, ctrl)
        wall_peer = measure(loop, args.runs, args.peer_steps, motion)
        row("fmpy loop with the PythonFMU peer plant: wall per step",
            [w / 1e3 for w in wall_peer], "us")
        inside_peer = measure_inside(loop, args.runs, args.peer_steps, motion, overhead)
        peer_calls = [p for _, p, _ in inside_peer]
        row("fmpy loop: plant's 4 calls per step (incl. ctypes), PythonFMU peer",
            [p / 1e3 for p in peer_calls], "us")
        row_ratio("PythonFMU peer / Rust plant: time in the plant calls incl. ctypes",
                  peer_calls, rust_plant_calls, "x")
        if args.native_plant_ns:
            # Both plants get the same ctypes calls with the same arrays: the Rust plant's
            # inside time minus its native time is that ctypes cost, taken off the peer's too.
            ctypes_cost = statistics.median(rust_plant_calls) - args.native_plant_ns
            row_ratio("PythonFMU peer / Rust plant: own time in the plant calls",
                      [p - ctypes_cost for p in peer_calls], [args.native_plant_ns], "x",
                      (">=", 50.0))
        row_ratio("fmpy loop wall: with peer plant / with Rust plant", wall_peer, wall, "x")
        peer.free()
        ctrl.free()

        # 3. Agreement: both plants (same model, same exact hold) from rest, 2 s.
        trajectories = []
        for path, name in ((plant_path, "plant-a"), (peer_path, "peer-a")):
            p, c = Fmu(path, tmp, name), Fmu(ctrl_path, tmp, name + "-ctrl")
            rec: list = []
            Loop(p, c).run(2000, motion, rec)
            trajectories.append(rec)
            p.free()
            c.free()
        a, b = trajectories
        scale = [max(abs(r[i]) for r in a) for i in range(10)]
        diff = max(
            abs(ra[i] - rb[i]) / scale[i]
            for ra, rb in zip(a, b)
            for i in range(10)
            if scale[i] > 0
        )
        row("PythonFMU peer vs Rust plant: max relative state difference", [diff], "1")
    return 0


if __name__ == "__main__":
    status = main()
    sys.stdout.flush()
    sys.stderr.flush()
    # pythonfmu 0.7.0's export library (the peer's binary) runs finalizePythonInterpreter at
    # process exit and reads memory freed by the exit handlers before it (valgrind: invalid
    # read in finalizePythonInterpreter of a block freed by __run_exit_handlers), which
    # sometimes aborts with "corrupted double-linked list" after all results are printed.
    # Skip the exit handlers: every result is written and flushed above.
    os._exit(status)
