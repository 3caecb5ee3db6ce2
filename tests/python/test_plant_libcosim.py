"""The plant FMU in a second master: libcosim (Open Simulation Platform) through libcosimpy.

libcosim runs the same .fmu (it unpacks and loads it on its own) with the same piecewise constant
inputs, set before every step by an override manipulator; a last-value observer reads the outputs
after each step. The result must agree with the fmpy master loop to 1e-12.
"""

from __future__ import annotations

import numpy as np
import pytest

from support import INPUTS, OUTPUTS, STATES, make_inputs, rel_errors, run_master

libcosimpy = pytest.importorskip("libcosimpy")  # installed by scripts/setup.sh; never skipped in CI
from libcosimpy.CosimEnums import CosimExecutionState  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimManipulator import CosimManipulator  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

TOL = 1e-12
PARAMS = {"m1": 50.0, "kz": 85000.0}  # set as initial values, to exercise that path too


def run_libcosim(fmu_path, vr, V, h, params):
    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(h * 1e9))
    assert abs(step_ns * 1e-9 - h) < 1e-18
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="plant")
    index = execution.add_local_slave(local_slave=slave)
    assert index >= 0, "libcosim could not load the FMU"
    names = {s.name.decode(): s.reference for s in execution.slave_variables(index)}
    for n in INPUTS + OUTPUTS + list(params):
        assert names.get(n) == vr[n], f"libcosim sees {n} at {names.get(n)}, fmpy at {vr[n]}"
    for n, value in params.items():
        assert execution.real_initial_value(index, vr[n], value), f"initial value {n} refused"
    manipulator = CosimManipulator.create_override()
    assert execution.add_manipulator(manipulator=manipulator)
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)

    in_vr = [vr[n] for n in INPUTS]
    out_vr = [vr[n] for n in OUTPUTS]
    out = np.empty((len(V), len(OUTPUTS)))
    for i in range(len(V)):
        assert manipulator.slave_real_values(index, in_vr, list(V[i]))
        ok = execution.step()
        st = execution.status()
        assert ok and st.state != CosimExecutionState.ERROR.value, f"libcosim step {i} failed: {st}"
        out[i] = observer.last_real_values(index, out_vr)
    st = execution.status()
    assert st.current_time == len(V) * step_ns, st
    # keep the C objects alive until here
    del observer, manipulator, slave, execution
    return out


@pytest.mark.parametrize("h,duration", [(1e-3, 1.0), (2e-2, 2.0)], ids=["h=1e-3", "h=2e-2"])
def test_libcosim_agrees_with_fmpy(plant_fmu, make_plant, reference, error_report, h, duration):
    V = make_inputs(h, duration, seed=61)
    fm = make_plant("fmpy").start(PARAMS)
    fmpy_out = run_master(fm, V, h)[1]
    cosim_out = run_libcosim(plant_fmu, fm.vr, V, h, PARAMS)

    errs = rel_errors(cosim_out, fmpy_out, OUTPUTS)
    worst = max(errs, key=errs.get)
    identical = fmpy_out.tobytes() == cosim_out.tobytes()
    print(
        f"\nlibcosim vs fmpy, h={h}: max relative error {errs[worst]:.3e} ({worst}); "
        f"bit-identical: {identical}"
    )
    error_report[f"libcosim_vs_fmpy_h={h:g}"] = {
        "steps": len(V),
        "max_relative_error": errs[worst],
        "bit_identical": identical,
        "per_variable": errs,
    }
    # the run is not trivial: the states moved, and m1/kz took effect (differs from defaults)
    assert np.all(np.max(np.abs(fmpy_out[:, : len(STATES)]), axis=0) > 0)
    X = reference.simulate(V, h)
    assert not np.allclose(fmpy_out[:, : len(STATES)], X[1:], rtol=1e-6, atol=0), (
        "initial values m1/kz had no effect"
    )
    assert errs[worst] <= TOL, f"libcosim and fmpy disagree: {errs}"
