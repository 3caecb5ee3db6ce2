"""The packaged plant FMU SeatedBody5DOF.fmu, driven by fmpy (issue 2).

References are independent of the project's Rust code: scipy's expm of reference.json's A, Bu, Bw
for the numerics, docs/model.md section 3 for the derived outputs, the FMI 2.0 standard for the API.
"""

from __future__ import annotations

import math
import threading
import zipfile
from ctypes import byref, c_size_t, c_void_p, create_string_buffer
from pathlib import Path

import numpy as np
import pytest

import fmpy
from fmpy.validation import validate_fmu

from support import (
    FMI2_COSIMULATION,
    FMI2_MODEL_EXCHANGE,
    HEAD,
    INPUTS,
    LOADS,
    OUTPUTS,
    PARAMETERS,
    PLANT_ID,
    Q,
    QDD,
    STATES,
    Instance,
    assert_logged,
    expect_refusal,
    make_inputs,
    rel_errors,
    run_master,
    seat_motion,
)

IDX = {n: i for i, n in enumerate(OUTPUTS)}
STATE_COLS = [IDX[n] for n in STATES]
# seat_input = velocity (issue 14): the plant integrates the seat velocities into these outputs
SEAT_INTEGRATED = ["seat_x_integrated", "seat_z_integrated", "seat_pitch_integrated"]
VELOCITY_MODE = {"seat_input": 2}
QDD_COLS = [IDX[n] for n in QDD]
HEAD_COLS = [IDX[n] for n in HEAD]
LOAD_COLS = [IDX[n] for n in LOADS]

TOL = 1e-9  # relative to the max abs of each variable's trajectory


def bits(a) -> bytes:
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).tobytes()


def assert_bit_identical(a, b, what: str):
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, f"{what}: shapes {a.shape} != {b.shape}"
    if bits(a) != bits(b):
        diff = np.argwhere(a.view(np.uint64) != b.view(np.uint64))
        r, c = diff[0][0], diff[0][-1]
        raise AssertionError(
            f"{what}: not bit-identical ({len(diff)} values differ; first at row {r}, "
            f"column {c} ({OUTPUTS[c] if a.ndim == 2 and a.shape[1] == len(OUTPUTS) else c}): "
            f"{a[tuple(diff[0])]!r} vs {b[tuple(diff[0])]!r})"
        )


# =============================================================================================
# The archive and modelDescription.xml
# =============================================================================================


def test_validate_fmu_clean(plant_fmu):
    problems = validate_fmu(str(plant_fmu))
    assert problems == [], "fmpy.validation.validate_fmu found problems:\n" + "\n".join(problems)


def test_archive_layout(plant_fmu):
    with zipfile.ZipFile(plant_fmu) as zf:
        names = zf.namelist()
        assert zf.testzip() is None, "corrupt member in the .fmu"
    for required in (
        "modelDescription.xml",
        f"binaries/linux64/{PLANT_ID}.so",
        "documentation/index.html",
    ):
        assert required in names, f"{required} missing from the .fmu; it holds {names}"
    assert not any("\\" in n for n in names), names
    assert not any(n.startswith("/") or n.startswith("./") for n in names), names


def test_model_description_capabilities(plant_md):
    md = plant_md
    assert md.fmiVersion == "2.0"
    assert md.modelName == PLANT_ID
    cs = md.coSimulation
    assert cs is not None, "no <CoSimulation> element"
    assert cs.modelIdentifier == PLANT_ID
    me = md.modelExchange
    assert me is not None, "no <ModelExchange> element"
    assert me.modelIdentifier == PLANT_ID, "one binary serves both interfaces"
    assert me.providesDirectionalDerivative is True and cs.providesDirectionalDerivative is True
    # the body's ten states, then the three integrated seat displacements (issue 14)
    assert [d.variable.derivative.name for d in md.derivatives] == STATES + SEAT_INTEGRATED
    assert cs.canHandleVariableCommunicationStepSize is True
    assert cs.canGetAndSetFMUstate is True
    assert cs.canSerializeFMUstate is True
    assert cs.canNotUseMemoryManagementFunctions is True
    de = md.defaultExperiment
    assert de is not None, "no <DefaultExperiment>"
    assert float(de.startTime) == 0.0
    assert float(de.stopTime) == 10.0
    assert float(de.stepSize) == 1e-3
    for attr in ("description", "author", "version", "generationTool", "generationDateAndTime"):
        assert getattr(md, attr), f"modelDescription attribute {attr} is empty"


def _raw_variables(fmu_path) -> dict:
    """name -> attributes of <ScalarVariable> as written (fmpy fills in defaults)."""
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu_path) as zf:
        root = ET.fromstring(zf.read("modelDescription.xml"))
    return {sv.get("name"): dict(sv.attrib) for sv in root.iter("ScalarVariable")}


def test_interface_variables(plant_fmu, plant_md, reference):
    raw = _raw_variables(plant_fmu)
    by_name = {v.name: v for v in plant_md.modelVariables}
    missing = [n for n in PARAMETERS + INPUTS + OUTPUTS if n not in by_name]
    assert not missing, f"variables missing from modelDescription.xml: {missing}"
    for n in PARAMETERS:
        v = by_name[n]
        assert (v.type, v.causality, v.variability, v.initial) == (
            "Real",
            "parameter",
            "fixed",
            "exact",
        ), f"{n}: {(v.type, v.causality, v.variability, v.initial)}"
        want = reference.p[n]
        got = float(v.start)
        assert got == pytest.approx(want, rel=1e-14, abs=1e-300), f"{n}: start {got} != SPEC {want}"
    for n in INPUTS:
        v = by_name[n]
        assert (v.type, v.causality, v.variability) == ("Real", "input", "continuous"), n
        assert "initial" not in raw[n], f"input {n} must not carry initial="
        assert v.start is not None and float(v.start) == 0.0, f"input {n}: start {v.start}"
    for n in OUTPUTS:
        v = by_name[n]
        assert (v.type, v.causality) == ("Real", "output"), f"{n}: {(v.type, v.causality)}"
        assert v.variability == "continuous", f"{n}: variability {v.variability}"
    declared_outputs = [u.variable.name for u in plant_md.outputs]
    all_outputs = [v.name for v in plant_md.modelVariables if v.causality == "output"]
    assert sorted(declared_outputs) == sorted(all_outputs), "<Outputs> != causality=output set"


# Expected (kg, m, s) exponents of each variable's unit (rad is dimensionless here; its exponent
# is not checked so that N.m/rad with or without rad=-1 both pass).
_DIMS = {
    **{n: (1, 0, 0) for n in ["m1", "m2", "m3"]},
    **{n: (1, 2, 0) for n in ["J1", "J2"]},
    **{n: (0, 1, 0) for n in ["d1x", "d1z", "nx", "nz", "hx", "hz", "vx", "vz"]},
    **{n: (1, 0, -2) for n in ["kx", "kz", "kv"]},
    **{n: (1, 2, -2) for n in ["ktheta", "kh"]},
    **{n: (1, 0, -1) for n in ["cx", "cz", "cv"]},
    **{n: (1, 2, -1) for n in ["ctheta", "ch"]},
    "g": (0, 1, -2),
    "seat_x": (0, 1, 0),
    "seat_z": (0, 1, 0),
    "seat_pitch": (0, 0, 0),
    "seat_vx": (0, 1, -1),
    "seat_vz": (0, 1, -1),
    "seat_pitch_rate": (0, 0, -1),
    "Fx": (1, 1, -2),
    "Fz": (1, 1, -2),
    "My": (1, 2, -2),
    "x1": (0, 1, 0),
    "z1": (0, 1, 0),
    "theta1": (0, 0, 0),
    "theta2": (0, 0, 0),
    "s3": (0, 1, 0),
    "x1_dot": (0, 1, -1),
    "z1_dot": (0, 1, -1),
    "theta1_dot": (0, 0, -1),
    "theta2_dot": (0, 0, -1),
    "s3_dot": (0, 1, -1),
    "x1_ddot": (0, 1, -2),
    "z1_ddot": (0, 1, -2),
    "theta1_ddot": (0, 0, -2),
    "theta2_ddot": (0, 0, -2),
    "s3_ddot": (0, 1, -2),
    "head_ax": (0, 1, -2),
    "head_az": (0, 1, -2),
    "seat_Fx": (1, 1, -2),
    "seat_Fz": (1, 1, -2),
    "seat_My": (1, 2, -2),
}
DIMENSIONLESS = {"ex", "ez"}


def _unit_of(v):
    if v.unit:
        return v.unit
    if v.declaredType is not None:
        return v.declaredType.unit
    return None


def test_descriptions_and_units(plant_md):
    units = {u.name: u for u in plant_md.unitDefinitions}
    no_desc = [v.name for v in plant_md.modelVariables if not (v.description or "").strip()]
    assert not no_desc, f"variables without a description: {no_desc}"
    problems = []
    for v in plant_md.modelVariables:
        if v.type != "Real":
            continue
        unit = _unit_of(v)
        if v.name in DIMENSIONLESS:
            if unit is not None and unit in units and units[unit].baseUnit is not None:
                b = units[unit].baseUnit
                if (b.kg, b.m, b.s) != (0, 0, 0):
                    problems.append(f"{v.name}: dimensionless but unit {unit}")
            continue
        if unit is None:
            problems.append(f"{v.name}: no unit")
            continue
        if unit not in units:
            problems.append(f"{v.name}: unit {unit!r} not in <UnitDefinitions>")
            continue
        b = units[unit].baseUnit
        if b is None:
            problems.append(f"{v.name}: unit {unit!r} has no <BaseUnit>")
            continue
        if v.name in _DIMS and (b.kg, b.m, b.s) != _DIMS[v.name]:
            problems.append(f"{v.name}: unit {unit!r} has (kg, m, s) = {(b.kg, b.m, b.s)}, want {_DIMS[v.name]}")
        if b.factor != 1.0 or b.offset != 0.0:
            problems.append(f"{v.name}: unit {unit!r} is not SI (factor {b.factor}, offset {b.offset})")
    assert not problems, "\n".join(problems)

    # display units: mm for metres, deg for radians
    m_unit = units[_unit_of(next(v for v in plant_md.modelVariables if v.name == "x1"))]
    rad_unit = units[_unit_of(next(v for v in plant_md.modelVariables if v.name == "theta1"))]
    mm = {d.name: d for d in m_unit.displayUnits}.get("mm")
    deg = {d.name: d for d in rad_unit.displayUnits}.get("deg")
    assert mm is not None, f"unit {m_unit.name} has no display unit mm"
    assert mm.factor == pytest.approx(1000.0, rel=1e-15) and mm.offset == 0.0
    assert deg is not None, f"unit {rad_unit.name} has no display unit deg"
    assert deg.factor == pytest.approx(180.0 / math.pi, rel=1e-12) and deg.offset == 0.0


def test_output_dependencies(plant_md, reference):
    deps = {}
    for u in plant_md.outputs:
        deps[u.variable.name] = None if u.dependencies is None else {d.name for d in u.dependencies}
    # With <ModelExchange> the knowns are the inputs and the continuous states (FMI 2.0.5,
    # ModelStructure); direct feedthrough is the input part.
    for n in STATES:
        assert deps[n] == {n}, f"{n} is a state: depends on itself only, declares {deps[n]}"
    inputs_of = {n: (d & set(INPUTS) if d is not None else None) for n, d in deps.items()}
    B = reference.B
    p = reference.p
    rows = {n: B[5 + i] for i, n in enumerate(Q)}
    rows["head_ax"] = B[5] + p["nz"] * B[7] + p["hz"] * B[8]
    rows["head_az"] = B[6] - p["nx"] * B[7] - p["hx"] * B[8]
    for n in QDD + HEAD:
        row = rows[n.replace("_ddot", "")] if n in QDD else rows[n]
        scale = np.max(np.abs(row))
        numeric = {INPUTS[j] for j in range(len(INPUTS)) if abs(row[j]) > 1e-12 * scale}
        assert deps[n] is not None, f"{n}: dependencies attribute missing (means 'all')"
        assert numeric <= inputs_of[n], f"{n} depends directly on {sorted(numeric - deps[n])} too"
        assert deps[n] <= set(INPUTS) | set(STATES) | set(SEAT_INTEGRATED), f"{n}: dependencies {deps[n]} beyond inputs and states"
    exact = {
        "seat_Fx": {"seat_x", "seat_vx", "Fx"},
        "seat_Fz": {"seat_z", "seat_vz", "Fz"},
        "seat_My": {"seat_pitch", "seat_pitch_rate", "My"},
    }
    # the seat displacement the body sees: the input (displacement_and_velocity) or the
    # integrated state (seat_input = velocity, issue 14): both are declared
    integrated = ["seat_x_integrated", "seat_z_integrated", "seat_pitch_integrated"]
    for axis, (n, want) in enumerate(exact.items()):
        assert inputs_of[n] == want, f"{n}: input dependencies {inputs_of[n]}, want {want}"
        states = {Q[axis], Q[axis] + "_dot", integrated[axis]}
        assert deps[n] - want == states, f"{n}: state dependencies {deps[n] - want}, want {states}"


# =============================================================================================
# Numerics against the independent scipy reference
# =============================================================================================


def _formula_errors(out: np.ndarray, V: np.ndarray, p: dict) -> tuple[dict, dict]:
    """Head accelerations and seat loads recomputed from the FMU's own outputs and inputs."""
    g = {n: out[:, IDX[n]] for n in OUTPUTS}
    v = {n: V[:, j] for j, n in enumerate(INPUTS)}
    head = np.column_stack(
        [
            g["x1_ddot"] + p["nz"] * g["theta1_ddot"] + p["hz"] * g["theta2_ddot"],
            g["z1_ddot"] - p["nx"] * g["theta1_ddot"] - p["hx"] * g["theta2_ddot"],
        ]
    )
    loads = np.column_stack(
        [
            p["kx"] * (g["x1"] - v["seat_x"]) + p["cx"] * (g["x1_dot"] - v["seat_vx"]) - v["Fx"],
            p["kz"] * (g["z1"] - v["seat_z"]) + p["cz"] * (g["z1_dot"] - v["seat_vz"]) - v["Fz"],
            p["ktheta"] * (g["theta1"] - v["seat_pitch"])
            + p["ctheta"] * (g["theta1_dot"] - v["seat_pitch_rate"])
            - v["My"],
        ]
    )
    return rel_errors(out[:, HEAD_COLS], head, HEAD), rel_errors(out[:, LOAD_COLS], loads, LOADS)


@pytest.mark.parametrize("h,duration", [(1e-3, 2.0), (2e-2, 5.0)], ids=["h=1e-3", "h=2e-2"])
def test_zoh_matches_scipy_reference(make_plant, reference, error_report, h, duration):
    V = make_inputs(h, duration, seed=7)
    plant = make_plant().start()
    at_set, after = run_master(plant, V, h)

    X = reference.simulate(V, h)  # x_0 .. x_N
    D_at = reference.derivative(X[:-1], V)  # x_i with v_i
    D_after = reference.derivative(X[1:], V)  # x_{i+1} with v_i still held

    errs = {
        "states_after_step": rel_errors(after[:, STATE_COLS], X[1:], STATES),
        "states_after_set": rel_errors(at_set[:, STATE_COLS], X[:-1], STATES),
        "accel_after_step": rel_errors(after[:, QDD_COLS], D_after[:, 5:], QDD),
        "accel_after_set": rel_errors(at_set[:, QDD_COLS], D_at[:, 5:], QDD),
    }
    errs["head_after_step"], errs["loads_after_step"] = _formula_errors(after, V, reference.p)
    errs["head_after_set"], errs["loads_after_set"] = _formula_errors(at_set, V, reference.p)

    summary = {k: max(v.values()) for k, v in errs.items()}
    print(f"\nh={h} ({len(V)} steps): max relative errors vs scipy/SPEC:")
    for k, v in summary.items():
        worst = max(errs[k], key=errs[k].get)
        print(f"  {k:18s} {v:.3e}  (worst {worst})")
    error_report[f"fmpy_vs_scipy_h={h:g}"] = {
        "steps": len(V),
        "duration_s": duration,
        "max_relative_error": summary,
        "per_variable": errs,
    }
    # the excitation actually moved every state
    assert np.all(np.max(np.abs(X), axis=0) > 0)
    bad = {k: v for k, v in summary.items() if not v <= TOL}
    assert not bad, f"errors above {TOL:g} (relative to each trajectory's max): {bad}"


def test_simulate_fmu_with_input(plant_fmu, reference, error_report):
    """fmpy's own driver: constant seat displacement and vertical actuator force."""
    h, stop = 1e-3, 1.0
    signal = np.array(
        [(0.0, 0.01, 100.0, -3.0), (stop, 0.01, 100.0, -3.0)],
        dtype=[("time", float), ("seat_x", float), ("Fz", float), ("My", float)],
    )
    res = fmpy.simulate_fmu(
        str(plant_fmu),
        start_time=0.0,
        stop_time=stop,
        output_interval=h,
        input=signal,
        output=STATES + QDD,
    )
    n = int(round(stop / h))
    assert len(res) == n + 1, f"{len(res)} samples, want {n + 1}"
    assert np.allclose(res["time"], np.arange(n + 1) * h, rtol=0, atol=1e-12)
    v = np.zeros(len(INPUTS))
    v[INPUTS.index("seat_x")] = 0.01
    v[INPUTS.index("Fz")] = 100.0
    v[INPUTS.index("My")] = -3.0
    V = np.tile(v, (n, 1))
    X = reference.simulate(V, h)
    got = np.column_stack([res[s] for s in STATES])
    errs = rel_errors(got, X, STATES)
    print(f"\nsimulate_fmu vs scipy: max relative state error {max(errs.values()):.3e}")
    error_report["simulate_fmu_vs_scipy"] = {"max_relative_error": max(errs.values()), "per_variable": errs}
    assert max(errs.values()) <= TOL, errs


def test_variable_step_sizes_match_reference(make_plant, reference, error_report):
    """canHandleVariableCommunicationStepSize: any sequence of h, revisiting earlier ones."""
    rng = np.random.default_rng(3)
    menu = [1e-3, 2e-2, 1e-6, 3.7e-3, 0.25, 1e-3, 2.0, 5e-4, 2e-2]
    hs = np.concatenate([menu, rng.choice(menu, size=200)])
    t = np.concatenate([[0.0], np.cumsum(hs)])
    V = np.hstack(
        [seat_motion(t[:-1]), rng.standard_normal((len(hs), 3)) * np.array([20.0, 50.0, 5.0])]
    )
    p = make_plant().start()
    in_vr, st_vr = p.vrs(INPUTS), p.vrs(STATES)
    got = np.empty((len(hs), len(STATES)))
    for i, h in enumerate(hs):
        p.fmu.setReal(in_vr, list(V[i]))
        p.fmu.doStep(float(t[i]), float(h))
        got[i] = p.fmu.getReal(st_vr)
    X = np.zeros((len(hs) + 1, 10))
    cache = {}
    for i, h in enumerate(hs):
        if h not in cache:
            cache[h] = reference.zoh(h)
        Ad, Bd = cache[h]
        X[i + 1] = Ad @ X[i] + Bd @ V[i]
    errs = rel_errors(got, X[1:], STATES)
    worst = max(errs.values())
    print(f"\nvariable h ({len(hs)} steps, {len(set(hs))} sizes): max relative state error {worst:.3e}")
    error_report["fmpy_vs_scipy_variable_h"] = {"steps": len(hs), "max_relative_error": worst, "per_variable": errs}
    assert worst <= TOL, errs


def test_values_set_while_instantiated_take_effect(make_plant):
    """Start values and inputs set before fmi2SetupExperiment count (fmpy.simulate_fmu does this)."""
    h = 1e-3
    V = make_inputs(h, 0.3, seed=71)
    a = make_plant("a").instantiate()
    a.set(["m1", "kz", "Fz"], [50.0, 80000.0, 100.0])
    a.initialize()
    b = make_plant("b").instantiate()
    b.fmu.setupExperiment(startTime=0.0)
    b.fmu.enterInitializationMode()
    b.set(["m1", "kz", "Fz"], [50.0, 80000.0, 100.0])
    b.fmu.exitInitializationMode()
    assert a.get(["m1", "kz", "Fz"]).tolist() == [50.0, 80000.0, 100.0]
    assert_bit_identical(a.get(OUTPUTS), b.get(OUTPUTS), "initial outputs")
    ra, rb = run_master(a, V, h)[1], run_master(b, V, h)[1]
    assert_bit_identical(ra, rb, "set while instantiated vs in initialization mode")
    rd = run_master(make_plant("defaults").start(), V, h)[1]
    assert bits(ra) != bits(rd), "m1/kz set while instantiated had no effect"


# =============================================================================================
# Independent instances
# =============================================================================================

PARAMS_B = {"m1": 50.0, "kz": 80000.0, "ktheta": 800.0}


def _run_steps(inst: Instance, V, h) -> np.ndarray:
    return run_master(inst, V, h)[1]


def test_two_instances_interleaved_do_not_interfere(make_plant):
    h = 1e-3
    Va = make_inputs(h, 0.5, seed=11)
    Vb = make_inputs(h, 0.5, seed=12)[:, ::-1].copy()  # other inputs
    a = make_plant("a").start()
    b = make_plant("b").start(PARAMS_B)
    in_vr, out_vr = a.vrs(INPUTS), a.vrs(OUTPUTS)
    out_a = np.empty((len(Va), len(OUTPUTS)))
    out_b = np.empty_like(out_a)
    for i in range(len(Va)):
        a.fmu.setReal(in_vr, list(Va[i]))
        b.fmu.setReal(in_vr, list(Vb[i]))
        a.fmu.doStep(i * h, h)
        b.fmu.doStep(i * h, h)
        out_b[i] = b.fmu.getReal(out_vr)
        out_a[i] = a.fmu.getReal(out_vr)
    a.free()
    b.free()
    alone_a = _run_steps(make_plant("a_alone").start(), Va, h)
    alone_b = _run_steps(make_plant("b_alone").start(PARAMS_B), Vb, h)
    assert_bit_identical(out_a, alone_a, "instance a interleaved vs alone")
    assert_bit_identical(out_b, alone_b, "instance b (other parameters) interleaved vs alone")
    assert bits(out_a) != bits(out_b)


def test_two_instances_on_threads(make_plant):
    h = 1e-3
    Va = make_inputs(h, 1.0, seed=21)
    Vb = make_inputs(h, 1.0, seed=22)
    a = make_plant("ta").start()
    b = make_plant("tb").start(PARAMS_B)
    results: dict = {}
    errors: list = []

    def worker(key, inst, V):
        try:
            results[key] = _run_steps(inst, V, h)
        except Exception as e:  # noqa: BLE001
            errors.append(e)

    threads = [
        threading.Thread(target=worker, args=("a", a, Va)),
        threading.Thread(target=worker, args=("b", b, Vb)),
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert not errors, errors
    alone_a = _run_steps(make_plant("ta_alone").start(), Va, h)
    alone_b = _run_steps(make_plant("tb_alone").start(PARAMS_B), Vb, h)
    assert_bit_identical(results["a"], alone_a, "thread a vs alone")
    assert_bit_identical(results["b"], alone_b, "thread b vs alone")


# =============================================================================================
# FMU state
# =============================================================================================

H_STATE = 1e-3
N_HALF = 1000  # t = 1 s


@pytest.fixture(scope="module")
def state_inputs():
    return make_inputs(H_STATE, 2.0, seed=31)


def _run_to_1s(plant, V):
    run_master(plant, V[:N_HALF], H_STATE)


def _continue(plant, V, n=None):
    stop = len(V) if n is None else N_HALF + n
    return run_master(plant, V[N_HALF:stop], H_STATE, i0=N_HALF)


def test_get_set_fmu_state_bit_identical(make_plant, state_inputs):
    V = state_inputs
    p = make_plant().start()
    _run_to_1s(p, V)
    s = p.fmu.getFMUstate()
    assert s.value is not None
    first = _continue(p, V)
    p.fmu.setFMUstate(s)
    second = _continue(p, V)
    assert_bit_identical(first[0], second[0], "outputs after set (restored vs original)")
    assert_bit_identical(first[1], second[1], "outputs after step (restored vs original)")

    # a non-NULL *state is updated in place (FMI 2.0), and then restores the newer point
    p.fmu.setFMUstate(s)
    _continue(p, V, n=500)  # now at 1.5 s
    old_ptr = s.value
    p.fmu.fmi2GetFMUstate(p.fmu.component, byref(s))
    assert s.value == old_ptr, "fmi2GetFMUstate did not reuse the state it was given"
    tail_a = run_master(p, V[N_HALF + 500 :], H_STATE, i0=N_HALF + 500)[1]
    p.fmu.setFMUstate(s)
    tail_b = run_master(p, V[N_HALF + 500 :], H_STATE, i0=N_HALF + 500)[1]
    assert_bit_identical(tail_a, tail_b, "restore of a reused state")
    assert_bit_identical(tail_a, first[1][500:], "restore of a reused state vs first run")

    p.fmu.freeFMUstate(s)
    assert s.value is None, "fmi2FreeFMUstate must set *state = NULL"
    null = c_void_p()
    p.fmu.fmi2FreeFMUstate(p.fmu.component, byref(null))  # freeing NULL is OK


def _serialized_at_1s(make_plant, V):
    p = make_plant("origin").start()
    _run_to_1s(p, V)
    s = p.fmu.getFMUstate()
    data = p.fmu.serializeFMUstate(s)
    size = c_size_t()
    p.fmu.fmi2SerializedFMUstateSize(p.fmu.component, s, byref(size))
    assert size.value == len(data) > 0
    again = p.fmu.serializeFMUstate(s)
    assert again == data, "serializing the same state twice gave different bytes"
    cont = _continue(p, V)
    p.fmu.freeFMUstate(s)
    return data, cont


@pytest.mark.parametrize("params", [None, PARAMS_B], ids=["same-params", "other-params"])
def test_deserialize_into_fresh_instance_bit_identical(make_plant, state_inputs, params):
    """The state carries everything, parameters included (FMI 2.0: the values of all variables)."""
    V = state_inputs
    data, cont = _serialized_at_1s(make_plant, V)
    q = make_plant("fresh").start(params)
    s = q.fmu.deSerializeFMUstate(data)
    q.fmu.setFMUstate(s)
    again = _continue(q, V)
    assert_bit_identical(cont[0], again[0], "deserialized: outputs after set")
    assert_bit_identical(cont[1], again[1], "deserialized: outputs after step")
    q.fmu.freeFMUstate(s)


def test_velocity_mode_state_and_serialization_carry_the_integrated_seat(make_plant, state_inputs):
    """seat_input = velocity: the integrated displacements start at 0 right after
    initialization, follow the held velocities exactly (sum of h v), and an FMU state saved at
    1 s and deserialized into a fresh default instance (the state carries the parameters)
    continues bit-identically, integrated outputs included."""
    V = state_inputs
    p = make_plant("velocity").start(VELOCITY_MODE)
    assert list(p.get(SEAT_INTEGRATED)) == [0.0, 0.0, 0.0]
    names = OUTPUTS + SEAT_INTEGRATED
    for k in range(N_HALF):
        p.set(INPUTS, V[k])
        p.step(k * H_STATE, H_STATE)
    want = np.sum(V[:N_HALF, 3:6] * H_STATE, axis=0)
    assert np.allclose(p.get(SEAT_INTEGRATED), want, rtol=1e-12, atol=0)
    s = p.fmu.getFMUstate()
    data = p.fmu.serializeFMUstate(s)
    p.fmu.freeFMUstate(s)

    def tail(inst):
        out = np.empty((len(V) - N_HALF, len(names)))
        for k in range(N_HALF, len(V)):
            inst.set(INPUTS, V[k])
            inst.step(k * H_STATE, H_STATE)
            out[k - N_HALF] = inst.get(names)
        return out

    first = tail(p)
    q = make_plant("fresh").start()
    s = q.fmu.deSerializeFMUstate(data)
    q.fmu.setFMUstate(s)
    q.fmu.freeFMUstate(s)
    assert_bit_identical(first, tail(q), "velocity mode: deserialized run vs original")


@pytest.mark.parametrize("includes_static", [False, True])
def test_seated_mass_static_load_and_vehicle_frame_loads(make_plant, reference, includes_static):
    """seated_mass, static_seat_Fz, static_seat_My from SPEC's formulas with the reference
    parameters; seat_load_on_vehicle_* are the seat loads in a z-down frame (x and z
    forces: +Fx, -Fz; moment nose-up: -My), plus the static load when asked."""
    p = reference.p
    m_t = p["m1"] + p["m2"] + p["m3"]
    static_my = p["g"] * (p["m1"] * p["d1x"] + p["m2"] * (p["nx"] + p["hx"]) + p["m3"] * p["vx"])
    inst = make_plant().start({"seat_load_includes_static": includes_static})
    seated, static_fz, got_my = inst.get(["seated_mass", "static_seat_Fz", "static_seat_My"])
    assert seated == pytest.approx(57.76264875, rel=1e-12)
    assert seated == pytest.approx(m_t, rel=1e-14)
    assert static_fz == pytest.approx(-m_t * p["g"], rel=1e-14)
    assert got_my == pytest.approx(static_my, rel=1e-12)
    V = make_inputs(1e-3, 0.2, seed=5)
    vehicle = ["seat_load_on_vehicle_x", "seat_load_on_vehicle_z_down", "seat_load_on_vehicle_My_nose_up"]
    add = np.array([0.0, m_t * p["g"], -static_my]) if includes_static else np.zeros(3)
    for k, v in enumerate(V):
        inst.set(INPUTS, v)
        inst.step(k * 1e-3, 1e-3)
        fx, fz, my = inst.get(LOADS)
        got = inst.get(vehicle)
        want = np.array([fx, -fz, -my]) + add
        assert np.allclose(got, want, rtol=1e-14, atol=1e-12), (k, got, want)
    assert abs(fz) > 1.0, "the loads are excited"


def _corruptions(data: bytes) -> dict[str, bytes]:
    def flip(i):
        b = bytearray(data)
        b[i] ^= 0xFF
        return bytes(b)

    return {
        "flip-first-byte": flip(0),
        "flip-byte-4": flip(min(4, len(data) - 1)),
        "flip-middle-byte": flip(len(data) // 2),
        "flip-last-byte": flip(len(data) - 1),
        "truncated-by-1": data[:-1],
        "truncated-half": data[: len(data) // 2],
        "extended-by-1": data + b"\x00",
        "empty": b"",
    }


CORRUPTIONS = list(_corruptions(b"0123456789").keys()) + ["controller-state"]


@pytest.mark.parametrize("kind", CORRUPTIONS)
def test_corrupt_state_refused(make_plant, state_inputs, controller_dir, kind):
    V = state_inputs
    data, cont = _serialized_at_1s(make_plant, V)
    if kind == "controller-state":
        if controller_dir is None:
            pytest.skip("PolePlacementController.fmu not built yet")
        c = Instance(controller_dir[0], "controller").start()
        try:
            cs = c.fmu.getFMUstate()
            bad = c.fmu.serializeFMUstate(cs)
            c.fmu.freeFMUstate(cs)
        finally:
            c.free()
    else:
        bad = _corruptions(data)[kind]
    assert bad != data

    q = make_plant("victim").start()
    mark = q.mark()
    expect_refusal(q.fmu.deSerializeFMUstate, bad)
    assert_logged(q, mark, "state", "serializ", "corrupt", "magic", "version", "length", "size",
                  "checksum", "crc", "byte")

    # the instance keeps working after the refusal, unchanged ...
    first = run_master(q, V[:20], H_STATE)
    ref = run_master(make_plant("untouched").start(), V[:20], H_STATE)
    assert_bit_identical(first[1], ref[1], "run after a refused deserialize vs untouched run")
    # ... and still accepts a good state
    s = q.fmu.deSerializeFMUstate(data)
    q.fmu.setFMUstate(s)
    again = _continue(q, V, n=50)
    assert_bit_identical(again[1], cont[1][:50], "good state after a refused one")
    q.fmu.freeFMUstate(s)


# =============================================================================================
# Refusals, each with a logged reason
# =============================================================================================


def _raw_instantiate(inst: Instance, name=b"plant", fmu_type=FMI2_COSIMULATION, guid="md", resource="default"):
    if guid == "md":
        guid = inst.md.guid.encode()
    if resource == "default":
        resource = Path(inst.fmu.unzipDirectory, "resources").as_uri().encode()
    comp = inst.fmu.fmi2Instantiate(name, fmu_type, guid, resource, byref(inst.callbacks), 0, 1)
    if comp is not None:
        inst.fmu.component = comp
        inst.instantiated = True
    return comp


def _other_guid(guid: str) -> bytes:
    i = next(k for k, ch in enumerate(guid) if ch in "0123456789abcdefABCDEF")
    ch = guid[i]
    repl = "1" if ch != "1" else "2"
    return (guid[:i] + repl + guid[i + 1 :]).encode()


@pytest.mark.parametrize("kind", ["modified", "empty", "NULL"])
def test_wrong_guid_refused(make_plant, kind):
    p = make_plant()
    guid = {"modified": _other_guid(p.md.guid), "empty": b"", "NULL": None}[kind]
    comp = _raw_instantiate(p, guid=guid)
    assert comp is None, f"fmi2Instantiate accepted GUID {guid!r}"
    assert_logged(p, 0, "guid")


def test_model_exchange_accepted(make_plant):
    p = make_plant()
    comp = _raw_instantiate(p, fmu_type=FMI2_MODEL_EXCHANGE)
    assert comp is not None, "fmi2Instantiate refused fmi2ModelExchange although <ModelExchange> is declared"


@pytest.mark.parametrize("fmu_type", [2, -1])
def test_unknown_fmu_type_refused(make_plant, fmu_type):
    p = make_plant()
    comp = _raw_instantiate(p, fmu_type=fmu_type)
    assert comp is None, f"fmi2Instantiate accepted fmuType {fmu_type}"
    assert_logged(p, 0, "fmutype")


STATE_MACHINE_WORDS = ("illegal", "sequence", "not allowed", "initializ", "state", "terminated")


def test_do_step_before_initialization_refused(make_plant):
    p = make_plant().instantiate()
    mark = p.mark()
    expect_refusal(p.step, 0.0, 1e-3)
    assert_logged(p, mark, *STATE_MACHINE_WORDS)

    q = make_plant("q").instantiate()
    q.fmu.setupExperiment(startTime=0.0)
    q.fmu.enterInitializationMode()
    mark = q.mark()
    expect_refusal(q.step, 0.0, 1e-3)
    assert_logged(q, mark, *STATE_MACHINE_WORDS)


def test_do_step_after_terminate_refused_and_reset_works(make_plant):
    h = 1e-3
    V = make_inputs(h, 0.1, seed=41)
    p = make_plant().start()
    run_master(p, V, h)
    p.fmu.terminate()
    mark = p.mark()
    expect_refusal(p.step, len(V) * h, h)
    assert_logged(p, mark, *STATE_MACHINE_WORDS)
    # fmi2Reset returns to instantiated: a new run equals a fresh instance's run
    p.fmu.reset()
    p.initialize()
    again = run_master(p, V, h)[1]
    fresh = run_master(make_plant("fresh").start(), V, h)[1]
    assert_bit_identical(again, fresh, "run after fmi2Reset vs fresh instance")


@pytest.mark.parametrize("offset", [0.5, -1e-3, 1e-3], ids=["ahead", "back", "one-step-ahead"])
def test_wrong_communication_point_refused(make_plant, offset):
    h = 1e-3
    p = make_plant().start()
    p.step(0.0, h)
    p.step(h, h)  # now at t = 2h
    mark = p.mark()
    expect_refusal(p.step, 2 * h + offset, h)
    assert_logged(p, mark, "communication point", "communicationpoint", "time")


@pytest.mark.parametrize("h", [0.0, -1e-3, float("nan"), float("inf")], ids=["zero", "negative", "nan", "inf"])
def test_bad_step_size_refused(make_plant, h):
    p = make_plant().start()
    mark = p.mark()
    expect_refusal(p.step, 0.0, h)
    assert_logged(p, mark, "step size", "stepsize", "communicationstepsize", "h =", "h=", "h must",
                  "positive", "finite", "nan")


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")], ids=["nan", "inf", "-inf"])
def test_non_finite_input_refused_state_unchanged(make_plant, bad):
    h = 1e-3
    V = make_inputs(h, 0.2, seed=51)
    a = make_plant("a").start()
    b = make_plant("b").start()
    for inst in (a, b):
        run_master(inst, V[:50], h)
    t = 50 * h
    mark = a.mark()
    expect_refusal(a.set, ["Fx", "seat_z"], [5.0, bad])  # Fx is fine, seat_z is not
    assert_logged(a, mark, "seat_z")
    assert_bit_identical(a.get(INPUTS), V[49], "inputs after the refused setReal")
    assert_bit_identical(a.get(OUTPUTS), b.get(OUTPUTS), "outputs after the refused setReal")
    # the next good step (inputs still held) equals a run without the attempt
    a.step(t, h)
    b.step(t, h)
    assert_bit_identical(a.get(OUTPUTS), b.get(OUTPUTS), "step after the refused setReal")
    ra = run_master(a, V[51:], h, i0=51)[1]
    rb = run_master(b, V[51:], h, i0=51)[1]
    assert_bit_identical(ra, rb, "run after the refused setReal")


@pytest.mark.parametrize(
    "name,value,words",
    [
        ("m1", -1.0, ("m1",)),
        ("J2", 0.0, ("J2",)),
        ("kz", -5.0, ("kz",)),
        ("ex", 0.5, ("ex", "ez", "unit", "direction")),
        ("kh", 0.1, ("kh",)),  # kh > g m2 hz (6.2 N m/rad) violated: head falls over
        ("ktheta", 100.0, ("ktheta",)),  # ktheta + kh > g Sx (185 N m/rad) violated
    ],
    ids=["negative-mass", "zero-inertia", "negative-spring", "non-unit-viscera-axis", "unstable-kh", "unstable-ktheta"],
)
def test_invalid_parameters_refused_at_exit_initialization(make_plant, name, value, words):
    p = make_plant().instantiate()
    p.fmu.setupExperiment(startTime=0.0)
    p.fmu.enterInitializationMode()
    p.set([name], [value])  # parameters may be set in initialization mode; checked at exit
    mark = p.mark()
    expect_refusal(p.fmu.exitInitializationMode)
    assert_logged(p, mark, *words)


def test_fixed_parameter_after_initialization_refused(make_plant, reference):
    p = make_plant().start()
    mark = p.mark()
    expect_refusal(p.set, ["m1"], [50.0])
    assert_logged(p, mark, "m1", "fixed")
    assert p.get(["m1"])[0] == reference.p["m1"], "refused value was stored anyway"
    q = make_plant("q").start()
    q.step(0.0, 1e-3)
    mark = q.mark()
    expect_refusal(q.set, ["kz"], [1.0])
    assert_logged(q, mark, "kz", "fixed")


@pytest.mark.parametrize("op", ["getReal", "setReal"])
def test_unknown_value_reference_refused(make_plant, op):
    p = make_plant().start()
    bad = max(p.vr.values()) + 1000
    mark = p.mark()
    if op == "getReal":
        expect_refusal(p.fmu.getReal, [bad])
    else:
        expect_refusal(p.fmu.setReal, [bad], [1.0])
    assert_logged(p, mark, str(bad), "value reference", "valuereference", "unknown")


# =============================================================================================
# Smaller parts of the C API contract (CHECKLIST.md)
# =============================================================================================


def test_platform_version_and_empty_arrays(make_plant):
    p = make_plant().start()
    assert p.fmu.getTypesPlatform() == "default"
    assert p.fmu.getVersion() == "2.0"
    c = p.fmu.component
    assert p.fmu.fmi2GetReal(c, None, 0, None) == 0
    assert p.fmu.fmi2SetReal(c, None, 0, None) == 0
    assert p.fmu.fmi2GetInteger(c, None, 0, None) == 0
    assert p.fmu.fmi2GetBoolean(c, None, 0, None) == 0


def _resource_forms(unzipdir: str):
    res = Path(unzipdir, "resources").resolve()
    posix = res.as_posix()
    encoded = posix.replace("_", "%5F").replace("-", "%2D")
    return {
        "file-triple-slash": ("file://" + posix).encode(),
        "trailing-slash": ("file://" + posix + "/").encode(),
        "file-single-slash": ("file:" + posix).encode(),
        "percent-encoded": ("file://" + encoded + "/").encode(),
        "NULL": None,
    }


@pytest.mark.parametrize("form", ["file-triple-slash", "trailing-slash", "file-single-slash", "percent-encoded", "NULL"])
def test_resource_location_forms_accepted(make_plant, plant_dir, form):
    p = make_plant()
    comp = _raw_instantiate(p, resource=_resource_forms(plant_dir)[form])
    assert comp is not None, f"fmi2Instantiate refused resource location form {form}: {p.messages()}"
    p.initialize()
    p.step(0.0, 1e-3)


def test_instance_name_copied_and_environment_passed_back(make_plant):
    p = make_plant()
    name = create_string_buffer(b"plantA")
    comp = _raw_instantiate(p, name=name)
    assert comp is not None
    name.value = b"XXXXXX"  # the FMU must have copied the name
    mark = p.mark()
    expect_refusal(p.step, 0.0, 1e-3)  # before initialization: logs a message
    recs = p.log[mark:]
    assert recs, "no message routed to this instance's componentEnvironment"
    assert all(r.instance == "plantA" for r in recs), [str(r) for r in recs]
