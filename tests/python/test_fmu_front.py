"""seatvib.fmu, the one place that opens an FMU instance: dispatch on fmiVersion and interface,
refusals with a reason, and the seat-port check for either interface (issue 12)."""

from __future__ import annotations

import shutil

import pytest

from support import require_fmu
from seatvib import fmu, system


@pytest.mark.parametrize("model_id", ["SeatedBody5DOF", "PolePlacementController", "QuarterCarSeat",
                                      "HalfCarSeat"])
def test_open_instance_dispatches_on_the_interface(model_id):
    path = require_fmu(model_id)
    assert fmu.interfaces(path) == [fmu.CO_SIMULATION, fmu.MODEL_EXCHANGE]
    with fmu.open_instance(path, "cs") as cs:
        assert type(cs) is fmu.Slave and cs.interface == fmu.CO_SIMULATION
        cs.start()
        cs.step(0.0, 1e-3)
    with fmu.open_instance(path, "me", fmu.MODEL_EXCHANGE) as me:
        assert type(me) is fmu.MEInstance
        me.start()
        assert me.nx == len(me.md.derivatives)
        assert me.nz == (3 if model_id == "PolePlacementController" else 0)
        if me.nx:
            me.set_time(1e-3)
            me.set_states(me.states())
            assert me.derivatives().shape == (me.nx,)
        assert me.event_indicators().shape == (me.nz,)
        assert me.completed_integrator_step() is False


def test_open_instance_refuses_what_it_cannot_open(tmp_path):
    with pytest.raises(ValueError, match="interface must be one of"):
        fmu.open_instance(require_fmu("SeatedBody5DOF"), "x", "Scheduled")
    # FMI 3.0 archives open as Slave3 / MEInstance3: tests/python/test_fmi3.py
    # a CS-only FMU: the plant's archive with the <ModelExchange> element removed
    cs_only = tmp_path / "cs_only"
    shutil.copytree(fmu.extracted(require_fmu("SeatedBody5DOF")), cs_only)
    md = cs_only / "modelDescription.xml"
    text = md.read_text(encoding="utf-8")
    start = text.index("<ModelExchange")
    end = text.index("/>", start) + 2
    md.write_text(text[:start] + text[end:], encoding="utf-8")
    assert fmu.interfaces(cs_only) == [fmu.CO_SIMULATION]
    with pytest.raises(ValueError, match="no ModelExchange interface declared"):
        fmu.open_instance(cs_only, "x", fmu.MODEL_EXCHANGE)


def test_seat_port_check_for_either_interface():
    for vehicle in ("QuarterCarSeat", "HalfCarSeat"):
        path = require_fmu(vehicle)
        for interface in fmu.INTERFACES:
            assert system.check_seat_port(path, interface).model_identifier == vehicle
