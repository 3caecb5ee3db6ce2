"""The coupled system vehicle -> plant <-> controller as an SSP 1.0 package (.ssp).

An .ssp is a zip with ``SystemStructure.ssd`` at its root and the three FMUs in ``resources/``:

* ``vehicle`` (``resources/<vehicle>.fmu``: QuarterCarSeat, HalfCarSeat or any seat-port FMU),
  ``plant`` (``resources/SeatedBody5DOF.fmu``), ``controller``
  (``resources/PolePlacementController.fmu``) as ``ssd:Component``s of type
  application/x-fmu-sharedlibrary;
* their connectors with causality (``kind`` input / output / parameter) and type (``ssc:Real``
  with the FMU's unit, ``ssc:Integer`` for Integers and Enumerations, ``ssc:Boolean``), declared
  in ``ssd:Units``: every connected variable, and every Real output of the three FMUs (so a master
  can observe them);
* connections by name (the same as `seatvib.system`):
  vehicle.seat_* -> plant.seat_* (six) and controller.seat_x/z/pitch; plant.x1 ... s3_dot ->
  controller (ten); controller.Fx/Fz/My -> plant; plant.seat_Fx/Fz/My -> vehicle;
* parameter values as inline ``ssd:ParameterBindings`` (one ``ssv:ParameterSet`` named
  "seatvib" per component that has any): at least the controller's Boolean ``enabled``
  (true: closed loop, false: open loop); Enumerations as ``ssv:Integer`` (libcosim cannot read
  ``ssv:Enumeration``);
* ``ssd:DefaultExperiment`` (start, stop) with the Open Simulation Platform annotation
  ``osp:FixedStepAlgorithm baseStepSize`` (libcosim's default step).

Which masters read it, and how (see tests/python/test_system.py):

* libcosim (libcosimpy ``CosimExecution.from_ssp_file(path, step_ns)``) reads the .ssp directly,
  parameter bindings included (the first parameter set of each component);
* ecos (ecospy ``EcosSimulation(step_size=h, ssp_path=path)``) reads it; a parameter set is
  applied only when named at ``init(parameter_set="seatvib")``;
* fmpy's ``fmpy.ssp.simulation.simulate_ssp`` reads it (it validates it against the SSP 1.0
  schema), but ignores the SSD's parameter bindings: pass ``fmpy_parameter_set(path)`` as its
  ``parameter_set``. Its other quirks are listed at `fmpy_parameter_set`.

All three are Jacobi masters: every FMU steps from the values the others had after the previous
step (``seatvib.system.simulate(..., scheme="jacobi")`` is the same scheme in the fmpy master).

Command line::

    python -m seatvib.ssp                      # build/ssp/QuarterCarSeat.ssp, HalfCarSeat.ssp
    python -m seatvib.ssp --vehicle PATH.fmu   # build/ssp/<its model identifier>.ssp
    python -m seatvib.ssp --open-loop --param vehicle.road_class=4 --step 5e-4 --out DIR
    python -m seatvib.ssp --params presets/iso5982-mean.ssv   # another occupant (SSP 1.0 .ssv)

``--params FILE.ssv`` binds the file's values to the plant and the 26 model parameters among
them to the controller (designed on the same occupant); ``--param`` bindings come after it.
"""

from __future__ import annotations

import argparse
import io
import sys
import zipfile
from pathlib import Path

import numpy as np
from xml.sax.saxutils import quoteattr

from . import cosim
from .cosim import fmu_dir, plant_and_controller, variable_unit, vehicle_fmu
from .interface import (ACTUATORS, PLANT_OUTPUTS, SEAT_INPUTS, SEAT_LOADS, SEAT_MOTION, SEAT_POSITIONS,
                        STATES, VEHICLES)
from .system import check_seat_port

SSD_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
PARAMETER_SET = "seatvib"
DESCRIPTION = ("vehicle -> seated body <-> pole-placement controller, the seat load back to the "
               "vehicle")

# SI base-unit exponents of the units the FMUs use
UNIT_EXPONENTS = {
    "m": {"m": 1}, "m/s": {"m": 1, "s": -1}, "m/s2": {"m": 1, "s": -2},
    "rad": {"rad": 1}, "rad/s": {"rad": 1, "s": -1}, "rad/s2": {"rad": 1, "s": -2},
    "N": {"kg": 1, "m": 1, "s": -2}, "N.m": {"kg": 1, "m": 2, "s": -2},
    "kg": {"kg": 1}, "kg.m2": {"kg": 1, "m": 2}, "s": {"s": 1}, "Hz": {"s": -1}, "1/s": {"s": -1},
    "N/m": {"kg": 1, "s": -2}, "N.s/m": {"kg": 1, "s": -1}, "m3": {"m": 3}, "1/m": {"m": -1},
}


def connections() -> list[tuple[str, str, str, str]]:
    """(start element, start connector, end element, end connector) of the coupled system."""
    out = [("vehicle", n, "plant", n) for n in SEAT_MOTION]
    out += [("vehicle", n, "controller", n) for n in SEAT_POSITIONS]
    out += [("plant", n, "controller", n) for n in STATES]
    out += [("controller", n, "plant", n) for n in ACTUATORS]
    out += [("plant", n, "vehicle", n) for n in SEAT_LOADS]
    return out


def _type_element(v, units: set) -> str:
    if v.type == "Real":
        unit = variable_unit(v)
        if unit and unit in UNIT_EXPONENTS:
            units.add(unit)
            return f"<ssc:Real unit={quoteattr(unit)}/>"
        return "<ssc:Real/>"
    if v.type in ("Integer", "Enumeration"):
        return "<ssc:Integer/>"
    if v.type == "Boolean":
        return "<ssc:Boolean/>"
    if v.type == "String":
        return "<ssc:String/>"
    raise ValueError(f"{v.name}: type {v.type} has no SSP connector type here")


def typed_value(v, value, prefix: str = "ssv:") -> str:
    """The value element of variable `v` (fmpy ModelVariable) set to `value`: ``<{prefix}Real
    value=.../>``, Integer (Integers and Enumerations; refuses a non-integer), Boolean or String.
    SSP's ssv elements and OSP's InitialValue elements (prefix "") have the same form."""
    if v.type == "Real":
        return f'<{prefix}Real value="{float(value)!r}"/>'
    if v.type in ("Integer", "Enumeration"):
        if float(value) != int(float(value)):
            raise ValueError(f"{v.name} = {value}: not an integer")
        return f'<{prefix}Integer value="{int(float(value))}"/>'
    if v.type == "Boolean":
        on = value if isinstance(value, bool) else str(value).lower() in ("1", "true", "1.0")
        return f'<{prefix}Boolean value="{"true" if on else "false"}"/>'
    return f"<{prefix}String value={quoteattr(str(value))}/>"


def _component(name: str, source: str, fmu, connectors: list[str], params: dict, units: set) -> str:
    md = cosim.model_description(fmu)
    by_name = {v.name: v for v in md.modelVariables}
    unknown = [p for p in params if p not in by_name]
    if unknown:
        raise ValueError(f"component {name}: {Path(str(fmu)).name} has no variables {unknown}")
    lines = [f'    <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
             f'source={quoteattr(source)}>', "      <ssd:Connectors>"]
    for c in connectors + [p for p in params if p not in connectors]:
        v = by_name[c]
        kind = v.causality if c not in params else "parameter"
        if kind not in ("input", "output", "parameter", "calculatedParameter"):
            raise ValueError(f"{name}.{c}: causality {v.causality} cannot be a connector")
        lines.append(f'        <ssd:Connector name={quoteattr(c)} kind="{kind}">{_type_element(v, units)}'
                     "</ssd:Connector>")
    lines.append("      </ssd:Connectors>")
    if params:
        lines += ["      <ssd:ParameterBindings>", "        <ssd:ParameterBinding>",
                  "          <ssd:ParameterValues>",
                  f'            <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">',
                  "              <ssv:Parameters>"]
        for p, value in params.items():
            lines.append(f"                <ssv:Parameter name={quoteattr(p)}>"
                         f"{typed_value(by_name[p], value)}</ssv:Parameter>")
        lines += ["              </ssv:Parameters>", "            </ssv:ParameterSet>",
                  "          </ssd:ParameterValues>", "        </ssd:ParameterBinding>",
                  "      </ssd:ParameterBindings>"]
    lines.append("    </ssd:Component>")
    return "\n".join(lines)


def system_structure(vehicle: Path, plant: Path, controller: Path, params: dict | None = None,
                     step: float = 1e-3, stop_time: float = 30.0, name: str | None = None) -> str:
    """The SystemStructure.ssd text. params: {"vehicle" | "plant" | "controller": {name: value}};
    the controller's `enabled` defaults to true."""
    port = check_seat_port(vehicle)
    params = {k: dict(v) for k, v in (params or {}).items()}
    unknown = set(params) - {"vehicle", "plant", "controller"}
    if unknown:
        raise ValueError(f"parameters for unknown components {sorted(unknown)}")
    params.setdefault("controller", {})
    params["controller"].setdefault("enabled", True)
    name = name or f"{port.model_identifier}_seated_body"
    units: set = set()
    vmd = cosim.model_description(vehicle)
    v_inputs = list(SEAT_LOADS)
    v_outputs = [v.name for v in vmd.modelVariables if v.causality == "output" and v.type == "Real"]
    comps = [
        _component("vehicle", f"resources/{Path(vehicle).name}", vehicle, v_outputs + v_inputs,
                   params.get("vehicle", {}), units),
        _component("plant", f"resources/{Path(plant).name}", plant,
                   list(SEAT_INPUTS) + list(ACTUATORS) + list(PLANT_OUTPUTS), params.get("plant", {}), units),
        _component("controller", f"resources/{Path(controller).name}", controller,
                   list(STATES) + list(SEAT_POSITIONS) + list(ACTUATORS), params.get("controller", {}), units),
    ]
    conns = "\n".join(
        f'    <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
        for a, b, c, d in connections())
    unit_lines = []
    for u in sorted(units):
        exps = " ".join(f'{k}="{v}"' for k, v in UNIT_EXPONENTS[u].items())
        unit_lines.append(f"    <ssc:Unit name={quoteattr(u)}><ssc:BaseUnit {exps}/></ssc:Unit>")
    ns = " ".join(f'xmlns:{k}="{v}"' for k, v in SSD_NS.items())
    return "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssd:SystemStructureDescription {ns} version="1.0" name={quoteattr(name)} '
        'generationTool="seatvib.ssp">',
        f'  <ssd:System name={quoteattr(name)} description={quoteattr(DESCRIPTION)}>',
        "  <ssd:Elements>",
        *comps,
        "  </ssd:Elements>",
        "  <ssd:Connections>",
        conns,
        "  </ssd:Connections>",
        "  </ssd:System>",
        "  <ssd:Units>",
        *unit_lines,
        "  </ssd:Units>",
        f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{float(stop_time)!r}">',
        "    <ssd:Annotations>",
        '      <ssc:Annotation type="com.opensimulationplatform">',
        f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{float(step)!r}"/></osp:Algorithm>',
        "      </ssc:Annotation>",
        "    </ssd:Annotations>",
        "  </ssd:DefaultExperiment>",
        "</ssd:SystemStructureDescription>",
        "",
    ])


def write_ssp(out, vehicle="quarter", params: dict | None = None, step: float = 1e-3,
              stop_time: float = 30.0, fmus=None, plant_fmu=None, controller_fmu=None) -> Path:
    """Writes the .ssp `out` (a file path ending in .ssp, or a folder: <vehicle id>.ssp in it).
    vehicle: "quarter", "half" or a path to a seat-port FMU. Returns the path."""
    vfmu = vehicle_fmu(vehicle, fmus)
    if plant_fmu is None or controller_fmu is None:
        p, c = plant_and_controller(fmus)
        plant_fmu = Path(plant_fmu or p)
        controller_fmu = Path(controller_fmu or c)
    names = [Path(vfmu).name, Path(plant_fmu).name, Path(controller_fmu).name]
    if len(set(names)) != 3:
        raise ValueError(f"the three FMUs need distinct file names, got {names}")
    ssd = system_structure(Path(vfmu), Path(plant_fmu), Path(controller_fmu), params, step, stop_time)
    out = Path(out)
    if out.suffix != ".ssp":
        out = out / f"{check_seat_port(vfmu).model_identifier}.ssp"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".ssp.tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for f in (vfmu, plant_fmu, controller_fmu):
            z.write(f, f"resources/{Path(f).name}")
    tmp.replace(out)
    return out


def read_parameters(ssp) -> dict[str, dict[str, object]]:
    """The inline parameter bindings of an .ssp written here: {component: {name: value}} (bool,
    int or float)."""
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    out: dict[str, dict[str, object]] = {}
    for comp in root.iterfind(".//ssd:Component", SSD_NS):
        values = {}
        for p in comp.iterfind(".//ssv:Parameter", SSD_NS):
            (typ,) = list(p)
            kind = etree.QName(typ).localname
            raw = typ.get("value")
            values[p.get("name")] = (raw == "true" if kind == "Boolean" else
                                     int(raw) if kind == "Integer" else
                                     float(raw) if kind == "Real" else raw)
        out[comp.get("name")] = values
    return out


def fmpy_parameter_set(ssp):
    """The .ssp's parameter bindings as the `parameter_set` argument of fmpy's
    ``fmpy.ssp.simulation.simulate_ssp`` (which ignores the bindings in the SSD).

    Quirks of ``simulate_ssp`` (fmpy 0.3.32), all worked around by the SSPs written here or by
    the caller:
    * ``fmpy.simulate.simulate_fmu`` does not accept an .ssp at all; ``fmpy.ssp.simulation.
      simulate_ssp`` is the SSP runner;
    * it is a Jacobi master; all connector values start at 0.0 (not at the FMUs' start values);
    * every input connector of a component must be connected, or the connection search silently
      reuses the previous connector's source (so only connected inputs are declared here);
    * parameter bindings of the SSD are parsed but not applied: pass them as `parameter_set`;
    * a result row is labelled with the time at the *start* of the step but holds the values
      after it (row i: time t_i, values at t_{i+1});
    * ``while time < stop_time`` with ``time += step_size`` accumulates round-off, so it can
      take one step more than stop_time / step_size: pass stop_time = (n - 0.5) h for n steps;
    * it extracts every FMU into a new temporary folder and reads each connector with its own
      fmi2GetReal call: slow (about 10x the fmpy master of seatvib.system)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    pset = ParameterSet()
    pset.parameters = []
    for comp, values in read_parameters(ssp).items():
        for name, value in values.items():
            p = Parameter(name=f"{comp}.{name}")
            p.type = ("Boolean" if isinstance(value, bool) else "Integer" if isinstance(value, int)
                      else "Real")
            p.value = float(value) if not isinstance(value, bool) else value
            pset.parameters.append(p)
    return pset


# ---- running an .ssp in the other masters ---------------------------------------------------
# Each returns {"time": t_1 .. t_n, "<component>.<variable>": values after each step}.


def _observed(ssp, observe) -> dict[str, list[str]]:
    """observe: ["plant.z1", "vehicle.seat_z", ...] grouped by component."""
    groups: dict[str, list[str]] = {}
    for full in observe:
        comp, _, var = full.partition(".")
        groups.setdefault(comp, []).append(var)
    return groups


def _fmu_in_ssp(ssp, component: str) -> tuple[str, object]:
    """(source, model description) of a component of an .ssp written here."""
    import fmpy
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        for comp in root.iterfind(".//ssd:Component", SSD_NS):
            if comp.get("name") == component:
                source = comp.get("source")
                md = fmpy.read_model_description(io.BytesIO(z.read(source)))
                return source, md
    raise KeyError(f"{ssp} has no component {component}")


def run_libcosim(ssp, h: float, n: int, observe) -> dict[str, np.ndarray]:
    """libcosim (libcosimpy) reads the .ssp itself (fixed step h in whole nanoseconds, its
    parameter bindings applied) and runs n steps; a last-value observer reads `observe` after
    each step. libcosim ignores FMI 2.0 Enumeration variables (it warns), so an Enumeration
    parameter (road_mode, road_class, pole_mode, placement) cannot be bound for it."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    step_ns = int(round(h * 1e9))
    if abs(step_ns * 1e-9 - h) > 1e-15:
        raise ValueError(f"libcosim steps in whole nanoseconds: h = {h} is not one")
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=step_ns)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    groups = _observed(ssp, observe)
    reads = []
    for comp, names in groups.items():
        idx = ex.slave_index_from_instance_name(comp)
        _, md = _fmu_in_ssp(ssp, comp)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        reads.append((idx, [vr[x] for x in names], [f"{comp}.{x}" for x in names]))
    cols = {full: np.empty(n) for _, _, fulls in reads for full in fulls}
    for k in range(n):
        if not ex.step(1):
            raise RuntimeError(f"libcosim step {k} failed")
        for idx, vrs, fulls in reads:
            vals = obs.last_real_values(idx, vrs)
            for full, v in zip(fulls, vals):
                cols[full][k] = v
    end = ex.status().current_time * 1e-9
    if abs(end - n * h) > 1e-9:
        raise RuntimeError(f"libcosim ended at {end} s, expected {n * h}")
    del ex
    return {"time": (np.arange(n) + 1) * h, **cols}


def run_ecos(ssp, h: float, n: int, observe) -> dict[str, np.ndarray]:
    """ecos (ecospy) reads the .ssp itself and runs n steps of h; the parameter set "seatvib"
    is applied at init. Its reads after a step (get_real) see the outputs re-evaluated with the
    inputs just transferred, so a feedthrough output (a seat load, an acceleration, the
    controller's force) differs from libcosim's post-step value; states do not."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    sim = EcosSimulation(step_size=h, ssp_path=str(ssp))
    try:
        if not sim.init(parameter_set=PARAMETER_SET):
            raise RuntimeError(f"ecos init failed: {EcosLib.get_last_error()}")
        ids = [(full, full.replace(".", "::", 1)) for full in observe]
        cols = {full: np.empty(n) for full, _ in ids}
        for k in range(n):
            sim.step(1)
            for full, ident in ids:
                cols[full][k] = sim.get_real(ident)
        end = sim.get_time()
        sim.terminate()
    finally:
        sim.free()
    if abs(end - n * h) > 1e-9 * max(1.0, n * h):
        raise RuntimeError(f"ecos ended at {end} s, expected {n * h}")
    return {"time": (np.arange(n) + 1) * h, **cols}


def run_fmpy_ssp(ssp, h: float, n: int, observe=None) -> dict[str, np.ndarray]:
    """fmpy's own SSP runner, fmpy.ssp.simulation.simulate_ssp, with the workarounds of
    `fmpy_parameter_set` (bindings passed as parameter_set; stop time (n - 0.5) h; its rows
    relabelled with the end of their step)."""
    from fmpy.ssp.simulation import simulate_ssp

    res = simulate_ssp(str(ssp), start_time=0.0, stop_time=(n - 0.5) * h, step_size=h,
                       parameter_set=fmpy_parameter_set(ssp))
    if len(res) != n:
        raise RuntimeError(f"simulate_ssp made {len(res)} steps, expected {n}")
    names = observe or [x for x in res.dtype.names if x != "time"]
    return {"time": res["time"] + h, **{x: np.asarray(res[x], float) for x in names}}


def _parse_params(items) -> dict:
    out: dict[str, dict] = {}
    for item in items or []:
        key, _, raw = item.partition("=")
        comp, _, name = key.partition(".")
        if not raw or not name or comp not in ("vehicle", "plant", "controller"):
            raise SystemExit(f"--param {item!r}: expected COMPONENT.NAME=VALUE with COMPONENT vehicle, "
                             "plant or controller")
        low = raw.lower()
        value = True if low == "true" else False if low == "false" else float(raw)
        out.setdefault(comp, {})[name] = value
    return out


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `seatvib ssp`."""
    ap.add_argument("--vehicle", action="append",
                    help="quarter, half or PATH.fmu (repeatable; default: quarter and half)")
    ap.add_argument("--fmu-dir", default=None,
                    help="folder of the packaged FMUs (default $SEATVIB_FMU_DIR, the installed ones, "
                         "a checkout's build/fmus)")
    ap.add_argument("--out", default="build/ssp", help="output folder or .ssp file (one vehicle)")
    ap.add_argument("--step", type=float, default=1e-3, help="baseStepSize of the OSP annotation [s]")
    ap.add_argument("--stop-time", type=float, default=30.0)
    ap.add_argument("--open-loop", action="store_true", help="controller enabled = false")
    ap.add_argument("--param", action="append", metavar="COMPONENT.NAME=VALUE",
                    help="parameter binding, e.g. vehicle.road_class=4 (repeatable)")
    ap.add_argument("--params", metavar="FILE.ssv",
                    help="occupant parameter set (SSP 1.0 .ssv) for the plant and the controller's design")
    return ap


def run(a) -> int:
    """`seatvib ssp` with the parsed options `a`; bad input raises (ValueError, SsvError, ...)."""
    params: dict[str, dict] = {}
    if a.params:
        from .ssv import controller_params, plant_params

        occupant = plant_params(a.params)
        params = {"plant": dict(occupant), "controller": controller_params(occupant)}
    for comp, values in _parse_params(a.param).items():
        params.setdefault(comp, {}).update(values)
    if a.open_loop:
        params.setdefault("controller", {})["enabled"] = False
    vehicles = a.vehicle or list(VEHICLES)
    if len(vehicles) > 1 and str(a.out).endswith(".ssp"):
        raise ValueError("--out must be a folder when writing more than one .ssp")
    for v in vehicles:
        path = write_ssp(a.out, v, params, a.step, a.stop_time, fmus=fmu_dir(a.fmu_dir))
        print(f"wrote {path}")
    return 0


def main(argv=None) -> int:
    """`python -m seatvib.ssp ARGS`: an alias of `seatvib ssp ARGS`."""
    from .cli import main as cli_main

    return cli_main(["ssp", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
