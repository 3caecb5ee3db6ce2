"""The coupled systems as Open Simulation Platform files: ``OspSystemStructure.xml`` (libcosim's
native system format) with variable-group connections.

Every FMU ships its OSP-IS variable groups next to it as ``<modelName>_OspModelDescription.xml``
(written by ``cargo run -p <fmu crate> --example package -- package`` from the FMU crate's ``osp::VARIABLE_GROUPS``; the seat port as
one power bond per degree of freedom, ``seat_port_x``, ``seat_port_z`` (LinearMechanicalPort:
force and velocity), ``seat_pitch_port`` (AngularMechanicalPort: moment and pitch rate), the seat
displacements, the actuator port, the body's states). libcosim reads that file next to each FMU
(or next to the OspSystemStructure.xml) and expands a ``<VariableGroupConnection>`` into variable
connections: nested groups pairwise by position, then the variables by position, each from the
output to the input.

`system_structure` writes the same coupled system as `seatvib.ssp` (vehicle -> plant <->
controller, the seat loads back to the vehicle; the same list `seatvib.ssp.connections`), but
connected group to group: `group_connections` covers the variable connections with group
connections whose expansion is exactly a subset of them (ports first, then the largest groups)
and leaves the rest as plain ``<VariableConnection>`` (none for the shipped FMUs). Parameters are
``<InitialValues>`` (the controller's Boolean ``enabled``; Enumerations as Integer, which
libcosim ignores, see `seatvib.ssp.run_libcosim`).

The FMU sources are written relative to the OspSystemStructure.xml's folder, so the folder can
sit anywhere as long as the FMUs and their ``_OspModelDescription.xml`` stay where they were.

libcosim's fixed-step algorithm is a Jacobi master (every FMU steps from the values transferred
after the previous step; all steps first, then all transfers), the scheme of
``seatvib.system.simulate(..., scheme="jacobi")``: tests/python/test_osp.py compares the two.

The power-bond system (`write_power_bond_osp`): the plant bonded to a force/velocity chassis (the
test vehicle tests/power-bond-vehicle, or any FMU with a z-down ``force`` input and ``velocity``
output): the plant's ``seat_load_on_vehicle_z_down`` Force group to the chassis' Force group by a
group connection, the chassis velocity (down +) to the plant's ``seat_vz`` (up +) through a
``<LinearTransformation factor="-1">`` (a sign a bond cannot change; no adapter FMU, no ``<Sum>``).
The plant runs in ``seat_input = velocity`` there (an Integer parameter: libcosim 0.11 drops FMI
2.0 Enumeration variables, so a mode switch an OSP user must set cannot be one; `libcosim_can_set`
checks that libcosim sees it).

`run_jacobi` is an fmpy master of libcosim's scheme for any such connection list (factors
included); on the shipped system it equals ``seatvib.system``'s Jacobi master bit for bit.

Command line::

    python -m seatvib.osp                      # build/osp/QuarterCarSeat/OspSystemStructure.xml, HalfCarSeat/...
    python -m seatvib.osp --power-bond build/test-fmus/PowerBondVehicle.fmu   # build/osp/PowerBondVehicle/...
    python -m seatvib.osp --vehicle PATH.fmu   # build/osp/<its model identifier>/OspSystemStructure.xml
    python -m seatvib.osp --open-loop --param vehicle.road_class=4 --step 5e-4 --out DIR
"""

from __future__ import annotations

import argparse
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from . import cosim
from .cosim import fmu_dir, plant_and_controller, vehicle_fmu
from .interface import VEHICLES
from .ssp import typed_value
from .system import check_seat_port

OSS_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
OMD_NS = "https://open-simulation-platform.com/OspModelDescription/1.0.1"
COMPONENTS = ("vehicle", "plant", "controller")


# ---- the OSP model descriptions ----------------------------------------------------------------


@dataclass
class Group:
    """One OSP-IS variable group: its type (element name), its own variables and nested groups."""

    name: str
    type: str
    variables: list[str] = field(default_factory=list)
    children: list["Group"] = field(default_factory=list)

    def members(self) -> list[str]:
        """Every variable of the group, nested groups first (libcosim's expansion order)."""
        return [v for c in self.children for v in c.members()] + self.variables


def osp_model_description_path(fmu) -> Path:
    """Where libcosim looks for the FMU's OSP-IS file: ``<modelName>_OspModelDescription.xml`` in
    the FMU's folder."""
    md = cosim.model_description(fmu)
    return Path(fmu).parent / f"{md.modelName}_OspModelDescription.xml"


def read_groups(path) -> dict[str, Group]:
    """Every variable group (nested ones included) of an OspModelDescription.xml, by name."""
    from lxml import etree

    root = etree.parse(str(path)).getroot()
    if etree.QName(root).namespace != OMD_NS:
        raise ValueError(f"{path}: not an OSP-IS 1.0 model description (namespace {root.tag})")
    groups: dict[str, Group] = {}

    def parse(el) -> Group:
        g = Group(el.get("name"), etree.QName(el).localname)
        for child in el:
            if not isinstance(child.tag, str):
                continue
            if etree.QName(child).localname == "Variable":
                g.variables.append(child.get("ref"))
            else:
                g.children.append(parse(child))
        if g.name in groups:
            raise ValueError(f"{path}: two variable groups named {g.name!r}")
        groups[g.name] = g
        return g

    top = root.find(f"{{{OMD_NS}}}VariableGroups")
    for el in top if top is not None else []:
        if isinstance(el.tag, str):
            parse(el)
    return groups


def expand(a: Group, b: Group) -> list[tuple[str, str]]:
    """The variable pairs (a's, b's) a connection of groups a and b makes, as libcosim expands it:
    nested groups pairwise by position (recursively), then the variables by position. Raises
    ValueError where libcosim refuses (different sizes) or OSP-IS does (different types)."""
    if a.type != b.type:
        raise ValueError(f"group {a.name} ({a.type}) and {b.name} ({b.type}) differ in type")
    if len(a.children) != len(b.children) or len(a.variables) != len(b.variables):
        raise ValueError(f"group {a.name} and {b.name} differ in size")
    pairs = [p for ca, cb in zip(a.children, b.children) for p in expand(ca, cb)]
    return pairs + list(zip(a.variables, b.variables))


def causalities(fmu) -> dict[str, str]:
    return {v.name: v.causality for v in cosim.model_description(fmu).modelVariables}


Connection = tuple[str, str, str, str]  # (output component, variable, input component, variable)


def group_connections(connections: list[Connection], groups: dict[str, dict[str, Group]],
                      causality: dict[str, dict[str, str]]):
    """Covers the variable connections with group connections.

    groups: {component: {group name: Group}}; causality: {component: {variable: causality}}.
    Returns (group connections [(component, group, component, group)], the variable connections
    left). A group pair is taken when every variable pair of its expansion, oriented from output
    to input, is one of the connections not yet covered, so the expansion of the result is the
    input list exactly (each connection once)."""
    left = list(connections)
    remaining = set(connections)
    taken = []
    pairs = []
    seen = set()
    for a, _, b, _ in connections:
        for x, y in ((a, b), (b, a)):
            if (x, y) not in seen and (y, x) not in seen:
                seen.add((x, y))
                pairs.append((x, y))
    for ca, cb in pairs:
        cands = [(ga, gb) for ga in groups.get(ca, {}).values() for gb in groups.get(cb, {}).values()
                 if ga.type == gb.type]
        # ports (nested groups) first, then the largest groups: fewest connections
        cands.sort(key=lambda p: (-len(p[0].children), -len(p[0].members())))
        for ga, gb in cands:
            try:
                var_pairs = expand(ga, gb)
            except ValueError:
                continue
            oriented = []
            for va, vb in var_pairs:
                if causality[ca].get(va) == "output":
                    oriented.append((ca, va, cb, vb))
                else:
                    oriented.append((cb, vb, ca, va))
            if oriented and all(c in remaining for c in oriented):
                remaining.difference_update(oriented)
                taken.append((ca, ga.name, cb, gb.name))
    return taken, [c for c in left if c in remaining]


def expand_system(path) -> list[Connection]:
    """The variable connections an OspSystemStructure.xml written here makes in libcosim (its
    group connections expanded with the FMUs' OSP model descriptions), output side first."""
    from lxml import etree

    path = Path(path)
    root = etree.parse(str(path)).getroot()
    ns = {"o": OSS_NS}
    fmus = {s.get("name"): (path.parent / s.get("source")).resolve()
            for s in root.iterfind("o:Simulators/o:Simulator", ns)}
    groups = {name: read_groups(osp_model_description_path(f)) for name, f in fmus.items()}
    caus = {name: causalities(f) for name, f in fmus.items()}
    out: list[Connection] = []

    def orient(ca, va, cb, vb):
        return (ca, va, cb, vb) if caus[ca][va] in ("output", "calculatedParameter") else (cb, vb, ca, va)

    for c in root.iterfind("o:Connections/o:VariableConnection", ns):
        (a, b) = c.iterfind("o:Variable", ns)
        out.append(orient(a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name")))
    for c in root.iterfind("o:Connections/o:VariableGroupConnection", ns):
        (a, b) = c.iterfind("o:VariableGroup", ns)
        ca, cb = a.get("simulator"), b.get("simulator")
        for va, vb in expand(groups[ca][a.get("name")], groups[cb][b.get("name")]):
            out.append(orient(ca, va, cb, vb))
    return out


# ---- the system structure ----------------------------------------------------------------------


def system_structure(vehicle: Path, plant: Path, controller: Path, out_dir: Path,
                     params: dict | None = None, step: float = 1e-3) -> str:
    """The OspSystemStructure.xml text for the folder out_dir (the FMU sources are relative to
    it). params: {"vehicle" | "plant" | "controller": {name: value}}; the controller's
    `enabled` defaults to true. Raises ValueError if an FMU has no OSP model description next to
    it."""
    from .ssp import connections

    check_seat_port(vehicle)
    params = {k: dict(v) for k, v in (params or {}).items()}
    unknown = set(params) - set(COMPONENTS)
    if unknown:
        raise ValueError(f"parameters for unknown components {sorted(unknown)}")
    params.setdefault("controller", {})
    params["controller"].setdefault("enabled", True)
    fmus = dict(zip(COMPONENTS, (Path(vehicle), Path(plant), Path(controller))))
    return generic_structure(fmus, [c + (1.0,) for c in connections()], out_dir, params, step,
                             "vehicle -> seated body <-> pole-placement controller, the seat load "
                             "back to the vehicle")


# ---- the power-bond system: plant (seat_input = velocity) <-> a force/velocity chassis ----------

# (output component, variable, input component, variable, factor): the plant's load in the z-down
# vehicle frame drives the chassis force (positive down, the same sign); the chassis velocity
# (positive down) is the opposite of the plant's seat_vz (up +), the one sign change a pure bond
# cannot make: a libcosim <LinearTransformation factor="-1">.
POWER_BOND_CONNECTIONS = [
    ("plant", "seat_load_on_vehicle_z_down", "vehicle", "force", 1.0),
    ("vehicle", "velocity", "plant", "seat_vz", -1.0),
]
# seat_load_includes_static: the test vehicle is modelled about its equilibrium without the
# occupant, so the occupant's weight enters through the force.
POWER_BOND_PARAMS = {"plant": {"seat_input": 2, "seat_load_includes_static": True}}  # 2: velocity


def generic_structure(fmus: dict[str, Path], connections, out_dir: Path, params: dict | None = None,
                      step: float = 1e-3, comment: str = "") -> str:
    """An OspSystemStructure.xml for the components `fmus` ({name: .fmu}, each with its OSP model
    description next to it) and `connections` [(output component, variable, input component,
    variable, factor)]: the factor-1 connections as group connections where the groups allow
    (`group_connections`), else plain; a factor other than 1 as a LinearTransformation function
    (libcosim: out = factor * in) with its two signal connections."""
    params = params or {}
    groups = {}
    for comp, f in fmus.items():
        omd = osp_model_description_path(f)
        if not omd.is_file():
            raise ValueError(f"{omd} is missing: {Path(f).name} needs its OSP model description next "
                             "to it")
        groups[comp] = read_groups(omd)
    caus = {comp: causalities(f) for comp, f in fmus.items()}
    direct = [c[:4] for c in connections if c[4] == 1.0]
    scaled = [c for c in connections if c[4] != 1.0]
    taken, plain = group_connections(direct, groups, caus)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>']
    if comment:
        lines.append(f"<!-- {comment} (written by seatvib.osp) -->")
    lines += [f'<OspSystemStructure xmlns="{OSS_NS}" version="0.1">',
              "  <StartTime>0.0</StartTime>",
              f"  <BaseStepSize>{float(step)!r}</BaseStepSize>",
              # libcosim 0.11 (libcosimpy 0.0.6) refuses a file without it, the schema's default
              # notwithstanding ("Invalid algorithm choice")
              "  <Algorithm>fixedStep</Algorithm>",
              "  <Simulators>"]
    for comp, f in fmus.items():
        src = Path(os.path.relpath(Path(f).resolve(), Path(out_dir).resolve())).as_posix()
        values = params.get(comp, {})
        if not values:
            lines.append(f"    <Simulator name={quoteattr(comp)} source={quoteattr(src)}/>")
            continue
        by_name = {v.name: v for v in cosim.model_description(f).modelVariables}
        missing = [p for p in values if p not in by_name]
        if missing:
            raise ValueError(f"component {comp}: {Path(f).name} has no variables {missing}")
        lines += [f"    <Simulator name={quoteattr(comp)} source={quoteattr(src)}>", "      <InitialValues>"]
        for p, value in values.items():
            lines.append(f"        <InitialValue variable={quoteattr(p)}>{typed_value(by_name[p], value, prefix='')}"
                         "</InitialValue>")
        lines += ["      </InitialValues>", "    </Simulator>"]
    lines.append("  </Simulators>")
    if scaled:
        lines.append("  <Functions>")
        for ca, va, cb, vb, factor in scaled:
            lines.append(f'    <LinearTransformation name="{cb}.{vb}" factor="{float(factor)!r}" offset="0.0"/>')
        lines.append("  </Functions>")
    lines.append("  <Connections>")
    for ca, ga, cb, gb in taken:
        lines += ["    <VariableGroupConnection>",
                  f"      <VariableGroup simulator={quoteattr(ca)} name={quoteattr(ga)}/>",
                  f"      <VariableGroup simulator={quoteattr(cb)} name={quoteattr(gb)}/>",
                  "    </VariableGroupConnection>"]
    for ca, va, cb, vb in plain:
        lines += ["    <VariableConnection>",
                  f"      <Variable simulator={quoteattr(ca)} name={quoteattr(va)}/>",
                  f"      <Variable simulator={quoteattr(cb)} name={quoteattr(vb)}/>",
                  "    </VariableConnection>"]
    for ca, va, cb, vb, _ in scaled:
        fn = quoteattr(f"{cb}.{vb}")
        lines += ["    <SignalConnection>",
                  f"      <Variable simulator={quoteattr(ca)} name={quoteattr(va)}/>",
                  f'      <Signal function={fn} name="in"/>',
                  "    </SignalConnection>",
                  "    <SignalConnection>",
                  f'      <Signal function={fn} name="out"/>',
                  f"      <Variable simulator={quoteattr(cb)} name={quoteattr(vb)}/>",
                  "    </SignalConnection>"]
    lines += ["  </Connections>", "</OspSystemStructure>", ""]
    return "\n".join(lines)


def write_power_bond_osp(out, vehicle_fmu_path, plant_fmu=None, step: float = 1e-3,
                         params: dict | None = None) -> Path:
    """Writes the power-bond system plant <-> force/velocity chassis (`POWER_BOND_CONNECTIONS`) as
    ``out`` (an .xml path) or ``<out>/<vehicle id>/OspSystemStructure.xml``. The plant should run
    with seat_input = velocity (2) and the occupant's weight in its load (`POWER_BOND_PARAMS`,
    overridden per component by `params`)."""
    plant_fmu = Path(plant_fmu or plant_and_controller()[0])
    vfmu = Path(vehicle_fmu_path)
    out = Path(out)
    if out.suffix != ".xml":
        out = out / cosim.model_description(vfmu).coSimulation.modelIdentifier / "OspSystemStructure.xml"
    out.parent.mkdir(parents=True, exist_ok=True)
    merged = {k: dict(v) for k, v in POWER_BOND_PARAMS.items()}
    for comp, values in (params or {}).items():
        merged.setdefault(comp, {}).update(values)
    text = generic_structure({"plant": plant_fmu, "vehicle": vfmu}, POWER_BOND_CONNECTIONS, out.parent,
                             merged, step, "seated body (seat_input = velocity) <-> force/velocity chassis: "
                             "the occupant's z-down load drives the chassis force, the chassis "
                             "velocity (down +) times -1 is the seat velocity")
    out.write_text(text, encoding="utf-8")
    return out


def libcosim_can_set(fmu, name: str) -> bool:
    """Whether libcosim exposes variable `name` of `fmu` (it drops FMI 2.0 Enumerations)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.FATAL)
    ex = CosimExecution.from_step_size(step_size=1_000_000)
    slave = CosimLocalSlave(fmu_path=str(fmu), instance_name="probe")
    idx = ex.add_local_slave(local_slave=slave)
    names = {v.name.decode() for v in ex.slave_variables(idx)}
    del slave, ex
    return name in names


def run_jacobi(fmus: dict[str, Path], connections, h: float, n: int, observe,
               params: dict | None = None) -> dict[str, np.ndarray]:
    """An fmpy master in libcosim's fixed-step scheme (its fixed_step_algorithm): after
    initialization every connection is transferred once (input = factor * output, the outputs at
    t_0); then per step every FMU steps from the inputs it holds (Jacobi), the observed outputs are
    read, and every connection is transferred again (functions after the FMU-to-FMU transfers,
    within the same step). connections: [(output component, variable, input component, variable,
    factor)]; params set in initialization mode; observe: ["component.variable", ...] Real
    outputs. Returns {"time": t_1 .. t_n, name: values}."""
    slaves = {c: cosim.Slave(f, c).instantiate() for c, f in fmus.items()}
    try:
        for c, s in slaves.items():
            s.initialize((params or {}).get(c))

        def port(component, variable):
            return slaves[component], slaves[component].port([variable])

        src = [(port(a, va), float(k)) for a, va, _, _, k in connections]
        dst = [port(b, vb) for _, _, b, vb, _ in connections]
        reads = [(port(*o.split(".", 1)), o) for o in observe]

        def value(slave_port) -> float:
            slave, p = slave_port
            return float(slave.fetch(p)[0])

        def transfer():
            values = [k * value(sp) for sp, k in src]  # all reads first, then all sets
            for (slave, p), v in zip(dst, values):
                slave.put(p, [v])

        transfer()
        cols = {o: np.empty(n) for o in observe}
        for k in range(n):
            t = k * h
            for s in slaves.values():
                s.step(t, h)
            for sp, o in reads:
                cols[o][k] = value(sp)
            transfer()
    finally:
        for s in slaves.values():
            s.free()
    return {"time": np.arange(1, n + 1) * h, **cols}


def write_osp(out, vehicle="quarter", params: dict | None = None, step: float = 1e-3, fmus=None,
              plant_fmu=None, controller_fmu=None) -> Path:
    """Writes ``<out>/<vehicle id>/OspSystemStructure.xml`` (or ``out`` itself if it ends in
    .xml). vehicle: "quarter", "half" or a path to a seat-port FMU with its OSP model description
    next to it. Returns the path."""
    vfmu = vehicle_fmu(vehicle, fmus)
    if plant_fmu is None or controller_fmu is None:
        p, c = plant_and_controller(fmus)
        plant_fmu = Path(plant_fmu or p)
        controller_fmu = Path(controller_fmu or c)
    out = Path(out)
    if out.suffix != ".xml":
        out = out / check_seat_port(vfmu).model_identifier / "OspSystemStructure.xml"
    out.parent.mkdir(parents=True, exist_ok=True)
    text = system_structure(Path(vfmu), Path(plant_fmu), Path(controller_fmu), out.parent, params, step)
    tmp = out.with_suffix(".xml.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(out)
    return out


# ---- running it in libcosim -------------------------------------------------------------------


def run_libcosim(path, n: int, observe) -> dict[str, np.ndarray]:
    """libcosim (libcosimpy ``CosimExecution.from_osp_config_file``) loads the OspSystemStructure.xml
    itself (its BaseStepSize, initial values and group connections, the FMUs' OSP model
    descriptions found next to them) and runs n steps; a last-value observer reads `observe`
    (["plant.z1", ...]) after each step. Returns {"time": t_1 .. t_n, name: values}."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_osp_config_file(str(path))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    reads = []
    groups: dict[str, list[str]] = {}
    for full in observe:
        comp, _, var = full.partition(".")
        groups.setdefault(comp, []).append(var)
    for comp, names in groups.items():
        idx = ex.slave_index_from_instance_name(comp)
        vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
        reads.append((idx, [vr[x] for x in names], [f"{comp}.{x}" for x in names]))
    cols = {full: np.empty(n) for _, _, fulls in reads for full in fulls}
    for k in range(n):
        if not ex.step(1):
            raise RuntimeError(f"libcosim step {k} failed")
        for idx, vrs, fulls in reads:
            for full, v in zip(fulls, obs.last_real_values(idx, vrs)):
                cols[full][k] = v
    t_end = ex.status().current_time * 1e-9
    del obs, ex
    return {"time": np.arange(1, n + 1) * (t_end / n), **cols}


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `seatvib osp`."""
    ap.add_argument("--vehicle", action="append",
                    help="quarter, half or PATH.fmu (repeatable; default: quarter and half)")
    ap.add_argument("--fmu-dir", default=None,
                    help="folder of the packaged FMUs (default $SEATVIB_FMU_DIR, the installed ones, "
                         "a checkout's build/fmus)")
    ap.add_argument("--out", default="build/osp",
                    help="output folder (<out>/<vehicle id>/OspSystemStructure.xml) or .xml file (one vehicle)")
    ap.add_argument("--step", type=float, default=1e-3, help="BaseStepSize [s]")
    ap.add_argument("--open-loop", action="store_true", help="controller enabled = false")
    ap.add_argument("--param", action="append", metavar="COMPONENT.NAME=VALUE",
                    help="initial value, e.g. vehicle.speed=10 (repeatable)")
    ap.add_argument("--power-bond", metavar="PATH.fmu",
                    help="instead: the plant bonded to this force/velocity chassis FMU")
    return ap


def run(a) -> int:
    """`seatvib osp` with the parsed options `a`; bad input raises."""
    from .ssp import _parse_params

    params = _parse_params(a.param)
    if a.power_bond:
        plant = plant_and_controller(fmu_dir(a.fmu_dir))[0]
        print(f"wrote {write_power_bond_osp(a.out, a.power_bond, plant, a.step, params)}")
        return 0
    if a.open_loop:
        params.setdefault("controller", {})["enabled"] = False
    vehicles = a.vehicle or list(VEHICLES)
    if len(vehicles) > 1 and str(a.out).endswith(".xml"):
        raise ValueError("--out must be a folder when writing more than one system")
    for v in vehicles:
        print(f"wrote {write_osp(a.out, v, params, a.step, fmus=fmu_dir(a.fmu_dir))}")
    return 0


def main(argv=None) -> int:
    """`python -m seatvib.osp ARGS`: an alias of `seatvib osp ARGS`."""
    from .cli import main as cli_main

    return cli_main(["osp", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
