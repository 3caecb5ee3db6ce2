"""The plant's seat_input = velocity mode and two-way coupling with a vehicle of power-bond kind
(issue 14).

- (i) velocity mode alone equals an independent exact reference: the body (reference.json's A,
  B through reference_lti) plus a seat-displacement integrator, the velocity held over each
  step, discretised here by scipy's expm; and it converges to displacement_and_velocity mode
  fed the integral of the same held velocity, first order in h.
- (ii) two-way coupling with the test vehicle build/test-fmus/PowerBondVehicle.fmu
  (tests/power-bond-vehicle: chassis input `force`, outputs `velocity`, `acceleration`, all
  positive down, on a wheel and tyre): for a stiff occupant the chassis bounce frequency is the
  rigid-mass prediction sqrt(k / (m_chassis + seated_mass)); for the default occupant the run
  converges to a monolithic reference (chassis, wheel and body as one LTI system, solved
  exactly here) at first order in h.
- (iii) the same vehicle as the project's QuarterCarSeat (which has no rigid seat mount: its
  closest setting, a light seat frame on a very stiff mount) coupled in the plant's
  displacement_and_velocity mode, against the same monolithic reference.

The master loop (here, not in seatvib.cosim, which has no power-bond loop yet): at each
communication point t_k the vehicle's velocity (a state, no feedthrough) goes to the plant's
seat_vz = -velocity, then the plant's seat_load_on_vehicle_z_down (which feeds through from
seat_vz) to the vehicle's force; both then step over [t_k, t_k + h] with their inputs held.
The occupant enters the unloaded vehicle at t = 0 (seat_load_includes_static = true: its
weight seated_mass g steps onto the chassis), which excites the bounce.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from seatvib import lti as reference_lti
from support import INPUTS, OUTPUTS, REPO, STATES, make_inputs, rel_err
from seatvib.cosim import Slave

POWER_BOND_FMU = REPO / "build" / "test-fmus" / "PowerBondVehicle.fmu"
INTEGRATED = ["seat_x_integrated", "seat_z_integrated", "seat_pitch_integrated"]
VELOCITY = 2  # seat_input item: velocity
DISPLACEMENT = 1  # seat_input item: displacement_and_velocity

# the test vehicle's defaults (those of QuarterCarSeat: 300 kg, 40 kg, 2e4 N/m, 1500 N s/m,
# 2e5 N/m), written out for the monolithic reference
VEHICLE = {"chassis_mass": 300.0, "wheel_mass": 40.0, "suspension_stiffness": 2e4,
           "suspension_damping": 1500.0, "tyre_stiffness": 2e5}
BODY_SPRINGS = ["kx", "kz", "ktheta", "kh", "kv"]


@pytest.fixture(scope="module")
def lti():
    return reference_lti.load()


@pytest.fixture(scope="module")
def power_bond_fmu():
    if not POWER_BOND_FMU.is_file():
        pytest.fail(f"{POWER_BOND_FMU} is missing: build it with `bash scripts/build_fmus.sh`")
    return POWER_BOND_FMU


@pytest.fixture
def slaves():
    made: list[Slave] = []

    def factory(fmu, name, params=None):
        s = Slave(fmu, name).start(params)
        made.append(s)
        return s

    yield factory
    for s in reversed(made):
        s.free()


# ---- (i) the plant alone in velocity mode ---------------------------------------------------


def _velocity_mode_matrices(lti):
    """(A13, B13) of [x; p]' with p the integrated seat displacements, over v = INPUTS: the
    body sees p in place of the displacement inputs; p' = the seat velocity inputs."""
    B = np.hstack([lti.Bw, lti.Bu])
    A13 = np.zeros((13, 13))
    B13 = np.zeros((13, 9))
    A13[:10, :10] = lti.A
    A13[:10, 10:] = B[:, :3]
    B13[:10, 3:] = B[:, 3:]
    B13[10:, 3:6] = np.eye(3)
    return A13, B13


@pytest.mark.parametrize("h", [1e-3, 2e-2])
def test_velocity_mode_equals_the_exact_reference(slaves, lti, plant_fmu, h):
    """States, integrated displacements, accelerations and seat loads after every step against
    expm([[A13, B13], [0, 0]] h) of the body plus seat integrator (the displacement inputs are
    set to a multisine too: velocity mode must ignore them)."""
    V = make_inputs(h, 2.0 if h < 1e-2 else 6.0, seed=11)
    A13, B13 = _velocity_mode_matrices(lti)
    aug = np.zeros((22, 22))
    aug[:13, :13], aug[:13, 13:] = A13, B13
    e = scipy.linalg.expm(aug * h)
    Ad, Bd = e[:13, :13], e[:13, 13:]
    p = lti.p
    plant = slaves(plant_fmu, "velocity", {"seat_input": VELOCITY})
    names = STATES + INTEGRATED + OUTPUTS[10:15] + ["seat_Fx", "seat_Fz", "seat_My"]
    got = np.empty((len(V), len(names)))
    for k, v in enumerate(V):
        plant.set(INPUTS, v)
        plant.step(k * h, h)
        got[k] = plant.get(names)
    X = np.zeros((len(V) + 1, 13))
    for k, v in enumerate(V):
        X[k + 1] = Ad @ X[k] + Bd @ v
    X = X[1:]
    qdd = (X @ A13.T + V @ B13.T)[:, 5:10]
    loads = np.column_stack([
        p[k] * (X[:, a] - X[:, 10 + a]) + p[c] * (X[:, 5 + a] - V[:, 3 + a]) - V[:, 6 + a]
        for a, (k, c) in enumerate([("kx", "cx"), ("kz", "cz"), ("ktheta", "ctheta")])
    ])
    want = np.hstack([X, qdd, loads])
    errs = {n: rel_err(got[:, j], want[:, j]) for j, n in enumerate(names)}
    worst = max(errs, key=errs.get)
    print(f"\nh = {h}: velocity mode vs expm reference over {len(V)} steps, worst {worst} "
          f"{errs[worst]:.2e} (relative to the column's max)")
    assert max(errs.values()) <= 1e-12, errs


def _run_seat_z(plant, h, n, rate, displacement=None):
    """z1 after each of n steps with seat_vz = rate(t_k) held (and seat_z = displacement[k]
    when given)."""
    z1 = np.empty(n)
    for k in range(n):
        t = k * h
        names, values = ["seat_vz"], [rate(t)]
        if displacement is not None:
            names, values = ["seat_vz", "seat_z"], [rate(t), displacement[k]]
        plant.set(names, values)
        plant.step(t, h)
        z1[k] = plant.get(["z1"])[0]
    return z1


def test_velocity_mode_converges_to_displacement_mode_fed_the_integral(slaves, plant_fmu):
    """The same held seat velocity (a 2 Hz + 5 Hz multisine), once integrated by the plant
    (velocity mode: the seat ramps within each step), once given to displacement_and_velocity
    mode as its integral at the start of each step, held: the difference falls like h (first
    order: the held displacement lags the ramp by r h / 2 on average; measured 4.0e-3 of the
    response at 1 ms). Fed the exact integral of the continuous velocity instead, the
    difference is first order as well (1.2e-3 at 1 ms: the velocity mode's own integral of
    the held velocity lags by r(0) h / 2 here; it would be second order for a velocity
    starting at 0); printed and checked to be at least first order."""
    w1, w2 = 2 * np.pi * 2.0, 2 * np.pi * 5.0

    def rate(t):
        return 0.05 * np.sin(w1 * t) + 0.02 * np.cos(w2 * t)

    def integral(t):
        return 0.05 * (1 - np.cos(w1 * t)) / w1 + 0.02 * np.sin(w2 * t) / w2

    rows = []
    for h in [4e-3, 2e-3, 1e-3]:
        n = int(round(2.0 / h))
        t = np.arange(n) * h
        held_integral = np.concatenate([[0.0], np.cumsum(rate(t) * h)[:-1]])
        vel = _run_seat_z(slaves(plant_fmu, f"vel{h}", {"seat_input": VELOCITY}), h, n, rate)
        disp = _run_seat_z(slaves(plant_fmu, f"disp{h}"), h, n, rate, held_integral)
        exact = _run_seat_z(slaves(plant_fmu, f"exact{h}"), h, n, rate, integral(t))
        scale = np.max(np.abs(vel))
        rows.append((h, np.max(np.abs(vel - disp)) / scale, np.max(np.abs(vel - exact)) / scale))
    print("\n   h     |z1 vel - z1 disp(held integral)|  |z1 vel - z1 disp(exact integral)|")
    for h, e1, e2 in rows:
        print(f"  {h:.0e}   {e1:.3e}                          {e2:.3e}")
    for (_, a1, a2), (_, b1, b2) in zip(rows, rows[1:]):
        assert 1.8 < a1 / b1 < 2.2, rows  # first order in h
        assert a2 / b2 > 1.8, rows  # at least first order
    assert rows[-1][1] < 1e-2, rows


# ---- (ii) two-way coupling with the power-bond vehicle --------------------------------------


def couple_power_bond(plant: Slave, vehicle: Slave, h: float, n: int) -> np.ndarray:
    """The chassis velocity (positive down) at t_0 .. t_n of the two-way coupled run (the
    scheme of the module docstring)."""
    veh_out, veh_in = vehicle.port(["velocity"]), vehicle.port(["force"])
    plant_in, plant_out = plant.port(["seat_vz"]), plant.port(["seat_load_on_vehicle_z_down"])
    v = np.empty(n + 1)
    for k in range(n):
        v[k] = vehicle.fetch(veh_out)[0]
        plant.put(plant_in, [-v[k]])
        vehicle.put(veh_in, [plant.fetch(plant_out)[0]])
        t = k * h
        plant.step(t, h)
        vehicle.step(t, h)
    v[n] = vehicle.fetch(veh_out)[0]
    return v


def bounce_frequency(t: np.ndarray, y: np.ndarray, t_from: float) -> float:
    """Mean frequency from the zero crossings of y (linearly interpolated) after t_from."""
    keep = t >= t_from
    t, y = t[keep], y[keep]
    s = np.signbit(y)
    i = np.nonzero(s[1:] != s[:-1])[0]
    crossings = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
    assert len(crossings) >= 6, "too few zero crossings"
    return (len(crossings) - 1) / (2.0 * (crossings[-1] - crossings[0]))


def test_stiff_occupant_bounces_at_the_rigid_mass_frequency(slaves, lti, plant_fmu, power_bond_fmu):
    """Body springs x100 (the body's modes above 40 Hz: nearly a rigid mass), no suspension
    damping: the chassis bounce frequency is within 1 % of sqrt(k / (m_chassis +
    seated_mass)), k the chassis-to-road stiffness k_s k_t / (k_s + k_t) (the wheel's inertia
    neglected; the exact two-mass value with a rigid occupant is printed too)."""
    h, duration = 1e-3, 20.0
    stiff = {n: 100.0 * lti.p[n] for n in BODY_SPRINGS}
    plant = slaves(plant_fmu, "stiff", {"seat_input": VELOCITY, "seat_load_includes_static": True,
                                        **stiff})
    vehicle = slaves(power_bond_fmu, "vehicle", {"suspension_damping": 0.0})
    seated = plant.get(["seated_mass"])[0]
    n = int(round(duration / h))
    v = couple_power_bond(plant, vehicle, h, n)
    assert np.all(np.isfinite(v)) and np.max(np.abs(v)) > 1e-3
    f = bounce_frequency(np.arange(n + 1) * h, v, 1.0)
    ks, kt, mc, mw = (VEHICLE[k] for k in ("suspension_stiffness", "tyre_stiffness",
                                           "chassis_mass", "wheel_mass"))
    k_series = ks * kt / (ks + kt)
    f_rigid = np.sqrt(k_series / (mc + seated)) / (2 * np.pi)
    M = np.diag([mc + seated, mw])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    f_two_mass = np.sqrt(np.min(scipy.linalg.eigh(K, M, eigvals_only=True))) / (2 * np.pi)
    f_alone = np.sqrt(k_series / mc) / (2 * np.pi)
    print(f"\nstiff occupant (seated_mass {seated:.4f} kg): bounce {f:.5f} Hz; rigid-mass "
          f"prediction {f_rigid:.5f} Hz ({100 * (f / f_rigid - 1):+.3f} %); two-mass rigid "
          f"occupant {f_two_mass:.5f} Hz; chassis alone {f_alone:.5f} Hz")
    assert abs(f / f_rigid - 1) < 0.01
    assert abs(f / f_alone - 1) > 0.05, "the occupant's mass must show"


def monolithic(lti, h: float, n: int, vehicle: dict | None = None) -> np.ndarray:
    """The chassis velocity (down +) at t_0 .. t_n of chassis + wheel + body as one LTI system
    (the body's seat motion is the chassis motion, z up = -z down; the chassis force is the
    body's dynamic seat load in z down plus its weight from t = 0), solved exactly (expm)."""
    vp = {**VEHICLE, **(vehicle or {})}
    p = lti.p
    mc, mw = vp["chassis_mass"], vp["wheel_mass"]
    ks, cs, kt = vp["suspension_stiffness"], vp["suspension_damping"], vp["tyre_stiffness"]
    m_t = p["m1"] + p["m2"] + p["m3"]
    # states [z_c, z_w, v_c, v_w, x_body (10)], z down for the vehicle, the body's own axes
    A = np.zeros((14, 14))
    A[0, 2] = A[1, 3] = 1.0
    body = slice(4, 14)
    A[body, body] = lti.A
    A[body, 0] = -lti.Bw[:, 1]  # seat_z = -z_c
    A[body, 2] = -lti.Bw[:, 4]  # seat_vz = -v_c
    # force down on the chassis = -seat_Fz = -(kz (z1 + z_c) + cz (z1' + v_c))
    force = np.zeros(14)
    force[4 + 1], force[0] = -p["kz"], -p["kz"]
    force[4 + 6], force[2] = -p["cz"], -p["cz"]
    A[2] = force / mc
    A[2, 0] += -ks / mc
    A[2, 1] += ks / mc
    A[2, 2] += -cs / mc
    A[2, 3] += cs / mc
    A[3, 0], A[3, 1], A[3, 2], A[3, 3] = ks / mw, -(ks + kt) / mw, cs / mw, -cs / mw
    b = np.zeros(14)
    b[2] = m_t * p["g"] / mc
    aug = np.zeros((15, 15))
    aug[:14, :14], aug[:14, 14] = A, b
    step = scipy.linalg.expm(aug * h)
    x = np.zeros(15)
    x[14] = 1.0
    v = np.empty(n + 1)
    for k in range(n + 1):
        v[k] = x[2]
        x = step @ x
    return v


def test_default_occupant_converges_to_the_monolithic_reference(slaves, lti, plant_fmu,
                                                                power_bond_fmu):
    """Default occupant on the default test vehicle, two-way coupled: the chassis velocity
    over 3 s against the monolithic reference, at three step sizes: first order in h (the
    co-simulation's order: the seat load is held over each step)."""
    duration = 3.0
    rows = []
    for h in [4e-3, 2e-3, 1e-3]:
        n = int(round(duration / h))
        plant = slaves(plant_fmu, f"plant{h}", {"seat_input": VELOCITY,
                                                "seat_load_includes_static": True})
        vehicle = slaves(power_bond_fmu, f"vehicle{h}")
        v = couple_power_bond(plant, vehicle, h, n)
        ref = monolithic(lti, h, n)
        rows.append((h, rel_err(v, ref), np.max(np.abs(ref))))
    print("\n   h     max|v - v_monolithic| / max|v_monolithic|   (max |v| = "
          f"{rows[0][2]:.4f} m/s)")
    for h, e, _ in rows:
        print(f"  {h:.0e}   {e:.3e}")
    for (_, a, _), (_, b, _) in zip(rows, rows[1:]):
        assert 1.8 < a / b < 2.2, rows
    assert rows[-1][1] < 5e-3, rows


# ---- (iii) the project's QuarterCarSeat at its closest to a rigid seat mount ------------------

# QuarterCarSeat has no rigid-mount option: its closest setting is a light seat frame on a very
# stiff, overdamped mount (time constants 5 us and 0.2 ms, far below the steps), with the sprung
# mass chosen so that sprung mass + seat frame = the test vehicle's chassis mass.
SEAT_FRAME = 0.1
QUARTER_CAR = {"sprung_mass": VEHICLE["chassis_mass"] - SEAT_FRAME, "seat_mass": SEAT_FRAME,
               "seat_stiffness": 1e8, "seat_damping": 2e4,
               "unsprung_mass": VEHICLE["wheel_mass"],
               "suspension_stiffness": VEHICLE["suspension_stiffness"],
               "suspension_damping": VEHICLE["suspension_damping"],
               "tyre_stiffness": VEHICLE["tyre_stiffness"], "road_mode": 4}


def couple_quarter_car(plant: Slave, car: Slave, h: float, n: int, static_fz: float) -> np.ndarray:
    """The QuarterCarSeat sprung-mass velocity, z DOWN (-sprung_vz), at t_0 .. t_n with the
    plant in displacement_and_velocity mode: the car's seat motion (states) to the plant, the
    plant's seat_Fz plus its static part static_seat_Fz (the same weight step as the
    power-bond runs) to the car, both held over each step."""
    motion = ["seat_z", "seat_vz"]
    car_out, car_in = car.port(motion), car.port(["seat_Fz"])
    sprung = car.port(["sprung_vz"])
    plant_in, plant_out = plant.port(motion), plant.port(["seat_Fz"])
    v = np.empty(n + 1)
    for k in range(n):
        v[k] = -car.fetch(sprung)[0]
        plant.put(plant_in, car.fetch(car_out))
        car.put(car_in, [plant.fetch(plant_out)[0] + static_fz])
        t = k * h
        plant.step(t, h)
        car.step(t, h)
    v[n] = -car.fetch(sprung)[0]
    return v


def test_quarter_car_seat_with_the_stiffest_mount_agrees(slaves, lti, plant_fmu, power_bond_fmu):
    """QuarterCarSeat set to the test vehicle (its closest to a rigid mount) with the plant in
    displacement_and_velocity mode, against the monolithic reference and against the
    power-bond coupling, at three step sizes: both converge to the reference at first order,
    and to each other."""
    from seatvib.interface import VEHICLES
    from support import require_fmu

    car_fmu = require_fmu(VEHICLES["quarter"])
    duration = 3.0
    rows = []
    for h in [4e-3, 2e-3, 1e-3]:
        n = int(round(duration / h))
        ref = monolithic(lti, h, n)
        plant = slaves(plant_fmu, f"qc-plant{h}")
        static_fz = plant.get(["static_seat_Fz"])[0]
        car = slaves(car_fmu, f"car{h}", QUARTER_CAR)
        v_qc = couple_quarter_car(plant, car, h, n, static_fz)
        pb_plant = slaves(plant_fmu, f"pb-plant{h}", {"seat_input": VELOCITY,
                                                      "seat_load_includes_static": True})
        v_pb = couple_power_bond(pb_plant, slaves(power_bond_fmu, f"pb{h}"), h, n)
        rows.append((h, rel_err(v_qc, ref), rel_err(v_pb, ref), rel_err(v_qc, v_pb)))
    print("\n   h     QuarterCarSeat vs monolithic   power-bond vs monolithic   QuarterCarSeat vs "
          "power-bond  (max relative)")
    for h, a, b, c in rows:
        print(f"  {h:.0e}   {a:.3e}                      {b:.3e}                  {c:.3e}")
    for (_, a, _, c), (_, b, _, d) in zip(rows, rows[1:]):
        assert 1.6 < a / b < 2.4, rows  # QuarterCarSeat coupling: first order too
        assert c / d > 1.6, rows  # the two couplings approach each other
    # holding the seat displacement over the step (displacement_and_velocity) costs more than
    # ramping it from the held velocity (velocity mode): measured 2.0e-2 vs 3.2e-3 at 1 ms
    assert rows[-1][1] < 3e-2 and rows[-1][2] < 5e-3 and rows[-1][3] < 3e-2, rows
