"""The Open Simulation Platform files (issue 14): each FMU's OSP-IS model description, the coupled
systems' OspSystemStructure.xml, and libcosim running them with variable-group connections.

* Every FMU's ``<ID>_OspModelDescription.xml`` (the committed copy in modelDescription/ and the one
  the FMU crate's package entry writes next to the .fmu in build/fmus, byte-identical) validates against
  the OSP-IS 1.0 schema (tests/data/osp/OspModelDescription-1.0.1.xsd, lxml), and passes the
  OSP-IS rules the schema cannot express, checked here against the FMU's own modelDescription.xml
  (read by fmpy) independently of the Rust writer: every ref is a variable, with that variable's
  unit; the unit definitions equal the FMI ones; each quantity group's unit has the group type's
  dimension (written out below from the SI definitions); one causality per quantity group; a port
  has its two groups in order with opposite causalities; a variable in one group only; unique
  group names. The seat port (one LinearMechanicalPort per translation, an AngularMechanicalPort
  for pitch, the displacements) is declared by the plant and both vehicles with the same names.
* The schema and the rules reject mutated files (wrong element, a fourth variable, wrong order,
  no version; a wrong unit, an unknown ref), so the validation can fail.
* `python -m seatvib.osp` writes one OspSystemStructure.xml per shipped vehicle; each validates
  against libcosim's schema (tests/data/osp/OspSystemStructure.xsd) and uses group connections
  only, whose expansion (libcosim's rule: nested groups then variables, by position) is exactly the
  variable connections of the SSP (`seatvib.ssp.connections`), each once.
* libcosim (libcosimpy ``CosimExecution.from_osp_config_file``) runs them: without the FMUs' OSP
  model descriptions it refuses the file (so the group connections are really resolved from
  them); with them, 1 s of the default class-C road at h = 1 ms equals the fmpy master in
  libcosim's scheme (Jacobi: seatvib.system, scheme="jacobi") to 1e-9 relative, and the libcosim
  run of the .ssp of the same system (plain connections) to round-off.
* The power-bond system, plant <-> the test vehicle PowerBondVehicle (build/test-fmus, its OSP
  model description next to it): the occupant's z-down load bonded to the chassis force group,
  the chassis velocity (down +) into seat_vz (up +) through a LinearTransformation of -1; libcosim
  equals `seatvib.osp.run_jacobi` (an fmpy master of libcosim's scheme for any connection list,
  itself bit-identical to seatvib.system's Jacobi master on the shipped system) to 1e-9, with the
  plant in seat_input = velocity (an Integer, so libcosim can set it).
"""

from __future__ import annotations

import copy
import shutil

import numpy as np
import pytest
from lxml import etree

from support import REPO, RESULTS_DIR, STATES, merge_json, rel_err, require_fmu
from seatvib import cosim, osp, ssp, system
from seatvib.interface import FMU_IDS, SEAT_MOTION, VEHICLES

XSD_DIR = REPO / "tests" / "data" / "osp"
OMD = osp.OMD_NS
OSS = osp.OSS_NS

# SI exponents (kg, m, s, rad) of the OSP-IS quantity types: a force is kg m s^-2, a torque
# kg m^2 s^-2 (N m; the radian of "N m / rad" does not appear), velocities and accelerations are
# the displacement's first and second time derivatives.
DIMENSIONS = {
    "Force": (1, 1, -2, 0), "Torque": (1, 2, -2, 0),
    "LinearDisplacement": (0, 1, 0, 0), "AngularDisplacement": (0, 0, 0, 1),
    "LinearVelocity": (0, 1, -1, 0), "AngularVelocity": (0, 0, -1, 1),
    "LinearAcceleration": (0, 1, -2, 0), "AngularAcceleration": (0, 0, -2, 1),
}
PORTS = {
    "LinearMechanicalPort": ("Force", "LinearVelocity"),
    "AngularMechanicalPort": ("Torque", "AngularVelocity"),
    "LinearMechanicalQuasiPort": ("Force", "LinearDisplacement"),
    "AngularMechanicalQuasiPort": ("Torque", "AngularDisplacement"),
}
SEAT_PORT = {"seat_port_x": ("seat_Fx", "seat_vx"), "seat_port_z": ("seat_Fz", "seat_vz"),
             "seat_pitch_port": ("seat_My", "seat_pitch_rate")}
SEAT_DISPLACEMENTS = {"seat_displacement_x": "seat_x", "seat_displacement_z": "seat_z",
                      "seat_rotation": "seat_pitch"}


@pytest.fixture(scope="module")
def omd_schema():
    return etree.XMLSchema(etree.parse(str(XSD_DIR / "OspModelDescription-1.0.1.xsd")))


@pytest.fixture(scope="module")
def oss_schema():
    return etree.XMLSchema(etree.parse(str(XSD_DIR / "OspSystemStructure.xsd")))


def schema_errors(schema, doc) -> list[str]:
    ok = schema.validate(doc)
    return [] if ok else [f"line {e.line}: {e.message}" for e in schema.error_log]


def fmi_units(md) -> dict[str, tuple[int, int, int, int]]:
    out = {}
    for u in md.unitDefinitions:
        b = u.baseUnit
        out[u.name] = tuple(int(getattr(b, k, 0) or 0) for k in ("kg", "m", "s", "rad"))
    return out


def rule_errors(doc, md) -> list[str]:
    """The OSP-IS rules beyond the schema, for an OspModelDescription (lxml document) of the FMU
    whose fmpy model description is `md`."""
    errors = []
    variables = {v.name: v for v in md.modelVariables}
    units = fmi_units(md)
    root = doc.getroot()
    defined = {}
    for u in root.iterfind(f"{{{OMD}}}UnitDefinitions/{{{OMD}}}Unit"):
        b = u.find(f"{{{OMD}}}BaseUnit")
        defined[u.get("name")] = tuple(int(b.get(k, 0)) for k in ("kg", "m", "s", "rad"))
    for name, exps in defined.items():
        if units.get(name) != exps:
            errors.append(f"unit {name}: OSP {exps}, FMI {units.get(name)}")
    names, members = set(), {}

    def quantity(el) -> str | None:
        """Checks a quantity group; returns its causality."""
        kind = etree.QName(el).localname
        caus = set()
        for v in el.iterfind(f"{{{OMD}}}Variable"):
            ref, unit = v.get("ref"), v.get("unit")
            if ref in members:
                errors.append(f"{ref} in groups {members[ref]} and {el.get('name')}")
            members[ref] = el.get("name")
            var = variables.get(ref)
            if var is None:
                errors.append(f"{el.get('name')}: no variable {ref}")
                continue
            caus.add(var.causality)
            if unit != cosim.variable_unit(var):
                errors.append(f"{ref}: unit {unit}, the FMU says {cosim.variable_unit(var)}")
            exps = defined.get(unit, units.get(unit))
            if exps != DIMENSIONS[kind]:
                errors.append(f"{ref}: unit {unit} {exps} is not a {kind} {DIMENSIONS[kind]}")
        if len(caus) != 1 or not caus <= {"input", "output"}:
            errors.append(f"{el.get('name')}: causalities {caus}")
            return None
        return caus.pop()

    def group(el):
        name, kind = el.get("name"), etree.QName(el).localname
        if name in names:
            errors.append(f"group name {name} twice")
        names.add(name)
        if kind in DIMENSIONS:
            return quantity(el)
        if kind in PORTS:
            kids = [k for k in el if isinstance(k.tag, str)]
            if tuple(etree.QName(k).localname for k in kids) != PORTS[kind]:
                errors.append(f"{name}: members {[etree.QName(k).localname for k in kids]}")
                return None
            for k in kids:
                names.add(k.get("name"))
            c = [quantity(k) for k in kids]
            if None not in c and c[0] == c[1]:
                errors.append(f"{name}: both members are {c[0]}s")
            return None
        errors.append(f"{name}: type {kind} not checked here")
        return None

    for el in root.iterfind(f"{{{OMD}}}VariableGroups/*"):
        group(el)
    return errors


def groups_of(path) -> dict:
    return osp.read_groups(path)


# ---- the model descriptions ----------------------------------------------------------------


@pytest.mark.parametrize("fmu_id", FMU_IDS)
def test_osp_model_description_is_shipped_valid_and_matches_the_fmu(fmu_id, omd_schema):
    fmu = require_fmu(fmu_id)
    shipped = osp.osp_model_description_path(fmu)
    committed = REPO / "modelDescription" / f"{fmu_id}_OspModelDescription.xml"
    assert shipped.name == f"{fmu_id}_OspModelDescription.xml"
    assert shipped.is_file(), f"{shipped} missing: scripts/build_fmus.sh writes it next to the .fmu"
    assert shipped.read_bytes() == committed.read_bytes(), (
        "build/fmus and the committed copy differ: rebuild (scripts/build_fmus.sh) or regenerate "
        "(cargo run -p <fmu crate> --example package -- update-xml)")
    doc = etree.parse(str(shipped))
    assert schema_errors(omd_schema, doc) == []
    md = cosim.model_description(fmu)
    assert rule_errors(doc, md) == []
    groups = groups_of(shipped)
    n_vars = sum(len(g.variables) for g in groups.values())
    print(f"\n{fmu_id}: {len(groups)} groups (nested included), {n_vars} variables")
    if fmu_id != "PolePlacementController":
        # the seat port, the same names in the plant and every vehicle
        for port, (force, velocity) in SEAT_PORT.items():
            g = groups[port]
            assert [c.variables for c in g.children] == [[force], [velocity]], port
        for name, var in SEAT_DISPLACEMENTS.items():
            assert groups[name].variables == [var]


def mutations():
    """(what, mutate(root)) pairs that the schema must refuse."""
    def rename_force(root):
        el = root.find(f".//{{{OMD}}}Force")
        el.tag = f"{{{OMD}}}Velocity"

    def fourth_variable(root):
        el = root.find(f".//{{{OMD}}}LinearDisplacement")
        for _ in range(4):
            el.append(copy.deepcopy(el.find(f"{{{OMD}}}Variable")))

    def out_of_order(root):
        groups = root.find(f"{{{OMD}}}VariableGroups")
        first = groups[0]
        groups.remove(first)
        groups.append(first)

    def no_version(root):
        del root.attrib["version"]

    def port_swapped(root):
        port = root.find(f".//{{{OMD}}}LinearMechanicalPort")
        force = port[0]
        port.remove(force)
        port.append(force)

    def bad_axis(root):
        root.find(f".//{{{OMD}}}Variable").set("axis", "pitch")

    return [("unknown element", rename_force), ("four variables", fourth_variable),
            ("groups out of order", out_of_order), ("no version", no_version),
            ("port members swapped", port_swapped), ("axis not x/y/z", bad_axis)]


@pytest.mark.parametrize("what,mutate", mutations(), ids=[m[0] for m in mutations()])
def test_schema_refuses_a_mutated_model_description(what, mutate, omd_schema):
    path = REPO / "modelDescription" / "SeatedBody5DOF_OspModelDescription.xml"
    doc = etree.parse(str(path))
    assert schema_errors(omd_schema, doc) == []
    mutate(doc.getroot())
    errs = schema_errors(omd_schema, doc)
    assert errs, f"the schema accepted a file with {what}"


def test_rules_refuse_what_the_schema_lets_through(omd_schema, plant_fmu):
    md = cosim.model_description(plant_fmu)
    path = REPO / "modelDescription" / "SeatedBody5DOF_OspModelDescription.xml"
    for what, change, expect in [
        ("a Force in m/s", lambda r: r.find(f".//{{{OMD}}}Force/{{{OMD}}}Variable").set("unit", "m/s"),
         "is not a Force"),
        ("an unknown variable", lambda r: r.find(f".//{{{OMD}}}Variable").set("ref", "seat_Fq"),
         "no variable seat_Fq"),
        ("an input in an output group", lambda r: r.find(
            f".//{{{OMD}}}LinearDisplacement[@name='pelvis_displacement']/{{{OMD}}}Variable").set("ref", "seat_x"),
         "causalities"),
    ]:
        doc = etree.parse(str(path))
        change(doc.getroot())
        assert schema_errors(omd_schema, doc) == [], what
        errs = rule_errors(doc, md)
        assert any(expect in e for e in errs), f"{what}: {errs}"


# ---- the system structures ------------------------------------------------------------------


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("osp")
    return {key: osp.write_osp(out, key) for key in VEHICLES}


@pytest.mark.parametrize("key", list(VEHICLES))
def test_system_structure_is_valid_and_expands_to_the_ssp_connections(key, written, oss_schema):
    path = written[key]
    doc = etree.parse(str(path))
    assert schema_errors(oss_schema, doc) == []
    root = doc.getroot()
    plain = root.findall(f"{{{OSS}}}Connections/{{{OSS}}}VariableConnection")
    grouped = root.findall(f"{{{OSS}}}Connections/{{{OSS}}}VariableGroupConnection")
    assert plain == [], "every connection of the shipped FMUs has a group on both ends"
    expanded = osp.expand_system(path)
    want = ssp.connections()
    assert len(expanded) == len(set(expanded)), "a variable pair connected twice"
    assert sorted(expanded) == sorted(want)
    inputs = [(c, v) for _, _, c, v in expanded]
    assert len(inputs) == len(set(inputs)), "an input connected twice"
    kinds = {}
    for g in grouped:
        a, _ = g.iterfind(f"{{{OSS}}}VariableGroup")
        kinds[a.get("name")] = kinds.get(a.get("name"), 0) + 1
    print(f"\n{VEHICLES[key]}: {len(grouped)} group connections make the {len(want)} variable "
          f"connections: {sorted(kinds)}")
    for port in SEAT_PORT:
        assert port in kinds, f"the seat port {port} is not bonded"
    # mutated: the schema refuses a connection with one end
    bad = copy.deepcopy(root)
    conn = bad.find(f"{{{OSS}}}Connections/{{{OSS}}}VariableGroupConnection")
    conn.remove(conn[1])
    assert schema_errors(oss_schema, etree.ElementTree(bad)), "one-ended connection accepted"
    bad = copy.deepcopy(root)
    bad.set("version", "0.2")
    assert schema_errors(oss_schema, etree.ElementTree(bad)), "version 0.2 accepted"


OBSERVE = [f"plant.{n}" for n in STATES] + [f"vehicle.{n}" for n in SEAT_MOTION] + \
    [f"controller.{n}" for n in ("Fx", "Fz", "My")] + [f"plant.{n}" for n in ("seat_Fx", "seat_Fz", "seat_My")]


def jacobi_columns(run) -> dict[str, np.ndarray]:
    """The fmpy Jacobi master's run in the observers' layout (rows t_1 ... t_n)."""
    return {o: run[o.split(".", 1)[1]][1:] for o in OBSERVE}


def test_libcosim_needs_the_osp_model_descriptions(tmp_path, plant_fmu, controller_fmu):
    """Without the FMUs' OSP model descriptions libcosim cannot resolve the group connections
    and refuses the file: the runs below really use them."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.FATAL)
    fmus = tmp_path / "fmus"
    fmus.mkdir()
    for f in (require_fmu(VEHICLES["quarter"]), plant_fmu, controller_fmu):
        shutil.copy(f, fmus / f.name)
        shutil.copy(osp.osp_model_description_path(f), fmus)
    path = osp.write_osp(tmp_path / "sys", "quarter", fmus=fmus)
    ex = CosimExecution.from_osp_config_file(str(path))  # loads with them
    assert ex.num_slaves() == 3
    del ex
    (fmus / f"{plant_fmu.stem}_OspModelDescription.xml").unlink()
    with pytest.raises(AssertionError, match="Unable to create execution"):
        CosimExecution.from_osp_config_file(str(path))


@pytest.mark.timeout(200)
@pytest.mark.parametrize("key,closed", [("quarter", True), ("quarter", False), ("half", True)],
                         ids=["quarter-closed", "quarter-open", "half-closed"])
def test_libcosim_runs_the_osp_system_like_the_fmpy_jacobi_master(key, closed, tmp_path, plant_fmu):
    h, n = 1e-3, 1000  # 1 s of the default ISO 8608 class-C road at 20 m/s
    vfmu = require_fmu(VEHICLES[key])
    params = {"controller": {"enabled": closed}}
    path = osp.write_osp(tmp_path / "osp", key, params=params, step=h)
    got = osp.run_libcosim(path, n, OBSERVE)
    assert np.allclose(got["time"], np.arange(1, n + 1) * h, rtol=0, atol=1e-12)
    jac = jacobi_columns(system.simulate(vfmu, n * h, h, closed_loop=closed, scheme="jacobi"))
    errs = {o: rel_err(got[o], jac[o]) for o in OBSERVE if np.max(np.abs(jac[o])) > 0}
    worst = max(errs, key=errs.get)
    f = ssp.write_ssp(tmp_path / "sys.ssp", vfmu, params=params, step=h, stop_time=n * h)
    via_ssp = ssp.run_libcosim(f, h, n, OBSERVE)
    ssp_diff = max(rel_err(got[o], via_ssp[o]) for o in errs)
    label = f"{VEHICLES[key]} {'closed' if closed else 'open'} loop"
    print(f"\n{label}: libcosim (OspSystemStructure, group connections) vs fmpy Jacobi master: "
          f"{errs[worst]:.2e} ({worst}); vs libcosim on the .ssp: {ssp_diff:.2e}")
    merge_json(RESULTS_DIR / "osp_results.json", {label: {
        "libcosim_osp_vs_fmpy_jacobi": errs[worst], "worst": worst,
        "libcosim_osp_vs_libcosim_ssp": ssp_diff}})
    assert np.max(np.abs(jac["plant.z1"])) > 1e-3, "the run is not trivial"
    if closed:
        assert np.max(np.abs(jac["controller.Fz"])) > 10.0
    assert errs[worst] < 1e-9, errs
    assert ssp_diff < 1e-12


# ---- the power-bond system: plant <-> force/velocity chassis ---------------------------------

POWER_BOND_ID = "PowerBondVehicle"
POWER_BOND_OBSERVE = ["vehicle.velocity", "vehicle.acceleration", "plant.z1", "plant.z1_dot", "plant.theta1",
                      "plant.seat_Fz", "plant.seat_load_on_vehicle_z_down", "plant.seat_z_integrated"]


@pytest.fixture(scope="module")
def power_bond_fmu():
    path = REPO / "build" / "test-fmus" / f"{POWER_BOND_ID}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} missing: run `bash scripts/build_fmus.sh` (it packages the test vehicle)")
    return path


def test_power_bond_vehicle_osp_model_description(power_bond_fmu, omd_schema):
    omd = osp.osp_model_description_path(power_bond_fmu)
    assert omd.is_file(), "the test vehicle's packager writes its OSP model description next to it"
    doc = etree.parse(str(omd))
    assert schema_errors(omd_schema, doc) == []
    assert rule_errors(doc, cosim.model_description(power_bond_fmu)) == []
    port = osp.read_groups(omd)["chassis_port"]
    assert port.type == "LinearMechanicalPort"
    assert [c.variables for c in port.children] == [["force"], ["velocity"]]


def test_generic_jacobi_master_is_the_system_masters_jacobi_scheme(plant_fmu, controller_fmu):
    """The generic fmpy master of libcosim's scheme (seatvib.osp.run_jacobi) reproduces
    seatvib.system's Jacobi master on the shipped system, bit for bit: the same scheme."""
    h, n = 1e-3, 500
    fmus = {"vehicle": require_fmu(VEHICLES["quarter"]), "plant": plant_fmu, "controller": controller_fmu}
    got = osp.run_jacobi(fmus, [c + (1.0,) for c in ssp.connections()], h, n, OBSERVE[:16],
                         {"controller": {"enabled": True}})
    want = jacobi_columns(system.simulate(fmus["vehicle"], n * h, h, closed_loop=True, scheme="jacobi"))
    for o in OBSERVE[:16]:
        np.testing.assert_array_equal(got[o], want[o][:n], err_msg=o)


@pytest.mark.timeout(200)
def test_power_bond_system_in_libcosim_equals_the_fmpy_master(power_bond_fmu, plant_fmu, oss_schema,
                                                                tmp_path):
    """plant <-> PowerBondVehicle from its OspSystemStructure.xml: the occupant's z-down load
    bonded to the chassis force by a variable-group connection (Force to Force, no sign change,
    the occupant's weight included), the chassis velocity (down +) to the plant's seat_vz (up +)
    through a LinearTransformation of factor -1 (the one sign change a bond cannot make). The
    plant runs with seat_input = velocity (set by the file's InitialValues; libcosim must see
    the Integer parameter), integrating the chassis velocity into its seat displacement."""
    h, n = 1e-3, 1000
    path = osp.write_power_bond_osp(tmp_path / "pb", power_bond_fmu, plant_fmu, step=h)
    doc = etree.parse(str(path))
    assert schema_errors(oss_schema, doc) == []
    root = doc.getroot()
    groups = root.findall(f"{{{OSS}}}Connections/{{{OSS}}}VariableGroupConnection")
    assert [[g.get("name") for g in c] for c in groups] == [
        ["seat_load_on_vehicle_z_down", "chassis_force"]]
    assert root.find(f"{{{OSS}}}Functions/{{{OSS}}}LinearTransformation").get("factor") == "-1.0"
    assert osp.libcosim_can_set(plant_fmu, "seat_input"), "libcosim cannot set seat_input"
    assert osp.POWER_BOND_PARAMS["plant"]["seat_input"] == 2  # velocity
    initial = {(iv.getparent().getparent().get("name"), iv.get("variable")): iv[0].get("value")
               for iv in root.iter(f"{{{OSS}}}InitialValue")}
    assert initial[("plant", "seat_input")] == "2", initial
    params = {k: dict(v) for k, v in osp.POWER_BOND_PARAMS.items()}
    got = osp.run_libcosim(path, n, POWER_BOND_OBSERVE)
    fmus = {"plant": plant_fmu, "vehicle": power_bond_fmu}
    want = osp.run_jacobi(fmus, osp.POWER_BOND_CONNECTIONS, h, n, POWER_BOND_OBSERVE, params)
    errs = {o: rel_err(got[o], want[o]) for o in POWER_BOND_OBSERVE if np.max(np.abs(want[o])) > 0}
    worst = max(errs, key=errs.get)
    mode = "velocity"
    print(f"\nplant ({mode}) <-> {POWER_BOND_ID}, libcosim OspSystemStructure vs fmpy master, "
          f"{n} steps of {h}: {errs[worst]:.2e} ({worst}); chassis velocity peak "
          f"{np.max(np.abs(want['vehicle.velocity'])):.4f} m/s")
    merge_json(RESULTS_DIR / "osp_results.json", {"power bond": {
        "plant mode": mode, "libcosim_osp_vs_fmpy": errs[worst], "worst": worst}})
    # the occupant's weight (seat_load_includes_static) sets the chassis moving, two-way
    assert np.max(np.abs(want["vehicle.velocity"])) > 1e-3
    assert np.max(np.abs(want["plant.z1_dot"])) > 1e-4
    # velocity mode: the seat displacement the body sees is the integral of -chassis velocity
    # (rectangle rule of the held velocity, to round-off, in both masters)
    seat_z = -np.cumsum(np.concatenate([[0.0], want["vehicle.velocity"][:-1]])) * h
    assert np.max(np.abs(got["plant.seat_z_integrated"] - seat_z)) < 1e-9 * np.max(np.abs(seat_z))
    assert errs[worst] < 1e-9, errs
