"""`seatvib sweep`: a small random population run on a Dask LocalCluster (2 worker processes,
1 thread each, every task running the FMUs in its worker's process) equals the serial result
exactly, and the table round-trips through CSV and Parquet."""

from __future__ import annotations

import math
import os

import pytest

from support import CONTROLLER_ID, PLANT_ID, REPO, SEATVIB_INSTALLED
from seatvib import sweep

KW = {"seconds": 3.0, "road_seed": 5}


@pytest.fixture(scope="module")
def fmus(plant_fmu):
    d = plant_fmu.parent
    if not (d / f"{CONTROLLER_ID}.fmu").is_file():
        pytest.skip("controller FMU not built")
    assert (d / f"{PLANT_ID}.fmu").is_file()
    return sweep.fmu_blobs(d)


@pytest.fixture(scope="module")
def samples():
    return sweep.population(4, seed=11)


@pytest.fixture(scope="module")
def serial(fmus, samples):
    return sweep.run_serial(samples, fmus, **KW)


def test_population_and_grid():
    pop = sweep.population(5, seed=1)
    assert [s["sample"] for s in pop] == list(range(5))
    for s in pop:
        assert 0.8 <= s["mass_scale"] <= 1.2 and 0.8 <= s["stiffness_scale"] <= 1.2
        assert 1.0 <= s["pole_scale"] <= 1.35 and 0.7 <= s["pole_damping"] <= 0.8
    assert sweep.population(5, seed=1) == pop
    g = sweep.grid(mass_scale=[0.8, 1.2], pole_scale=[1.0, 1.2, 1.35])
    assert len(g) == 6 and {s["pole_damping"] for s in g} == {0.75}
    with pytest.raises(ValueError):
        sweep.grid(spring=[1.0])


def test_serial_metrics_are_sane(serial, samples):
    assert len(serial) == len(samples)
    assert list(serial["sample"]) == [0, 1, 2, 3]
    assert serial["stable"].all() and (serial["max_real_pole"] < 0).all()
    assert (serial["error"] == "").all()
    # the controller reduces the vertical seat-contact acceleration for every sampled occupant
    assert (serial["aw_seat_z_reduction_pct"] > 10).all()
    for c in ("aw_seat_z_open", "aw_head_pitch_closed", "Fz_peak", "worst_peak_change_dB"):
        assert serial[c].map(math.isfinite).all(), c


@pytest.mark.timeout(240)
def test_local_cluster_equals_serial(fmus, samples, serial, monkeypatch):
    if not SEATVIB_INSTALLED:  # the source tree: the workers get it on PYTHONPATH
        monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(REPO / "python" / "src"), os.environ.get("PYTHONPATH", "")]))
    cluster = sweep.local_cluster(2, 1)
    try:
        from dask.distributed import Client

        with Client(cluster) as client:
            workers = client.scheduler_info()["workers"]
            assert len(workers) == 2 and all(w["nthreads"] == 1 for w in workers.values())
            pids = set(client.run(os.getpid).values())
            assert os.getpid() not in pids and len(pids) == 2
            dist = sweep.run_dask(samples, fmus, client=client, progress=False, **KW)
    finally:
        cluster.close()
    assert list(dist.columns) == list(serial.columns)
    assert dist.equals(serial), (dist.compare(serial) if dist.shape == serial.shape else dist)


def test_table_round_trip(serial, tmp_path):
    import pandas as pd

    csv = sweep.write_table(serial, tmp_path / "s.csv")
    back = pd.read_csv(csv, keep_default_na=False)
    assert list(back["sample"]) == list(serial["sample"])
    assert back["aw_seat_z_closed"].tolist() == pytest.approx(serial["aw_seat_z_closed"].tolist(), rel=1e-12)
    pq = sweep.write_table(serial, tmp_path / "s.parquet")
    assert pd.read_parquet(pq).equals(serial)
