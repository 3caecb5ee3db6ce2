"""A monolithic Model Exchange run of QuarterCarSeat + SeatedBody5DOF + PolePlacementController
with the package's ME master (seatvib.master.SeatSystemME: fixed-step RK4 over the three FMUs'
fmi2GetDerivatives, all couplings resolved at every stage) against seatvib.monolithic, next to the co-simulation
(Gauss-Seidel) error, which is first order in h (issue 12)."""

from __future__ import annotations

import numpy as np
import pytest

from support import rel_err, require_fmu
from seatvib import fmu, master, monolithic, system
from seatvib.interface import ACTUATORS as FORCES
from test_system import BUMP, CHANNELS, CONVERGENCE_T


def me_run(h, t_end):
    """The three FMUs as seatvib.fmu ME instances coupled by seatvib.master.SeatSystemME (every
    coupling resolved at every RK4 stage), recording CHANNELS at t_k = k h."""
    opened = [fmu.open_instance(require_fmu(m), name, fmu.MODEL_EXCHANGE)
              for m, name in (("QuarterCarSeat", "vehicle"), ("SeatedBody5DOF", "plant"),
                              ("PolePlacementController", "controller"))]
    veh, plant, ctrl = opened
    n = int(round(t_end / h))
    out = {k: np.empty(n + 1) for k in CHANNELS}
    by_instance = [(veh, ["seat_z", "seat_vz", "sprung_z"]), (ctrl, FORCES)]
    by_instance.append((plant, [c for c in CHANNELS if not any(c in names for _, names in by_instance)]))

    def record(k, t, X):
        for inst, names in by_instance:
            for name, v in zip(names, inst.get(names)):
                out[name][k] = v

    try:
        veh.start(BUMP)
        plant.start()
        ctrl.start()
        master.SeatSystemME(veh, plant, ctrl).run(h, n, record)
    finally:
        for m in reversed(opened):
            m.free()
    return np.arange(n + 1) * h, out


@pytest.mark.timeout(300)
def test_monolithic_me_run_has_no_coupling_error_unlike_co_simulation(tmp_path):
    vfmu = str(require_fmu("QuarterCarSeat"))
    ctrl = str(require_fmu("PolePlacementController"))
    mono = monolithic.quarter_car_system(vfmu, closed_loop=True, vehicle_params=BUMP, controller_fmu=ctrl)
    ref = mono.simulate(CONVERGENCE_T, dt=1e-4)
    rows = []
    for h in [4e-3, 2e-3, 1e-3]:
        cs = system.simulate(vfmu, CONVERGENCE_T, h, closed_loop=True, vehicle_params=BUMP,
                             scheme="gauss-seidel")
        s = monolithic.sample(ref, cs.t)
        cs_err = max(rel_err(cs[n], s[n]) for n in CHANNELS)
        t, me = me_run(h, CONVERGENCE_T)
        s = monolithic.sample(ref, t)
        me_err = max(rel_err(me[n], s[n]) for n in CHANNELS)
        rows.append((h, cs_err, me_err))
    print("\n  h      CS Gauss-Seidel error   ME (RK4 over fmi2GetDerivatives) error")
    for h, c, m in rows:
        print(f"  {h:.0e}  {c:.3e}               {m:.3e}")
    for h, c, m in rows:
        # No coupling error: what is left is RK4's own truncation error (4th order in h, down
        # to the reference's accuracy: lsim at dt = 1e-4 of a linearly interpolated road), far
        # below the co-simulation's first-order coupling error at every h.
        assert m < c / 100, (h, c, m)
    assert rows[-1][2] < 1e-5, rows
    assert rows[-1][1] < rows[0][1] / 3  # the CS error falls (first order)
