"""seatvib: analysis front of the seated-body FMUs (SeatedBody5DOF, PolePlacementController) and
the vehicle FMUs (QuarterCarSeat, HalfCarSeat).

Modules: `interface` (the FMUs' variable names and identifiers), `fmu` (the one place that
opens an FMU instance, for either interface: `open_instance`, `Slave`, `MEInstance`), `master`
(the master loops: plant, plant + controller, vehicle -> plant <-> controller in Gauss-Seidel or
Jacobi, and the Model Exchange RK4 loop with state events), `cosim` (FMU paths, the seat
excitations, the road one through the QuarterCarSeat FMU, and frequency responses measured
through the FMUs; re-exports `fmu` and `master` names), `system` (vehicle -> plant <-> controller:
set-up, seat-port check and results around `master.run_system`), `ssp`
(SSP packages and other masters), `monolithic` (the coupled system as one state space),
`iso2631` (ISO 2631-1 weightings and metrics), `frequency` (the SPEC model and its frequency
responses), `comfort` (the road comfort channels and actuator summary), `plots`, `report`,
`sweep` (Dask), `demo` (`seatvib demo`), `resources` (the packaged data: FMUs, presets,
reference data), `cli` (the `seatvib` command).

``seatvib.fmu_path("SeatedBody5DOF")`` is the installed FMI 2.0 archive (``fmi3=True``: the FMI
3.0 one), ready for ``fmpy.simulate_fmu``.
"""

from .resources import fmu_path, preset, presets

__version__ = "0.1.0"
__all__ = ["__version__", "fmu_path", "preset", "presets"]
