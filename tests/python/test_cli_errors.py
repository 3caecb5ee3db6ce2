"""Bad input to every `seatvib` command (issue 20): a parameter the FMU refuses (kz = -5 in an
.ssv), a malformed .ssv, a malformed CSV, a missing FMU. Each is reported in one line that names
the command, the file and the reason; the exit status is non-zero; no traceback is printed; and
the FMU instances are freed in a legal sequence (no "illegal call sequence" in the FMUs' log,
which seatvib.fmu keeps even when it does not print it). `--debug` shows the traceback.

The matrix runs in-process (`seatvib.cli.main`, output captured at the file descriptors); one
case runs as a subprocess of the installed `seatvib` command, the way a user sees it.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from support import require_fmu
from seatvib import cli, fmu
from seatvib.interface import PLANT_ID
from seatvib.resources import PRESETS

pytestmark = pytest.mark.timeout(300)

KZ_REASON = "parameter kz = -5 must be > 0 (it is a spring stiffness)"


@pytest.fixture(scope="module")
def bad(tmp_path_factory):
    """The bad inputs: kz.ssv (kz = -5, valid SSP), broken.ssv (not XML), bad.csv (a NaN
    modulus), empty/ (a folder without FMUs)."""
    require_fmu(PLANT_ID)
    d = tmp_path_factory.mktemp("bad-input")
    text = (PRESETS / "spec-default.ssv").read_text()
    start = text.index('name="kz"><ssv:Real value="') + len('name="kz"><ssv:Real value="')
    end = text.index('"', start)
    (d / "kz.ssv").write_text(text[:start] + "-5" + text[end:])
    (d / "broken.ssv").write_text("<ssv:ParameterSet garbage\n")
    (d / "bad.csv").write_text("frequency_hz,modulus,phase_deg\n1.0,nan,0\n2.0,1,0\n")
    (d / "empty").mkdir()
    return d


# commands that take --params, with small arguments (OUT is replaced by a folder of the test)
PARAMS_COMMANDS = {
    "report": ["report", "--seconds", "3", "--no-measure", "--out", "OUT"],
    "comfort": ["comfort", "--seconds", "3"],
    "transmissibility": ["transmissibility", "--n", "5"],
    "apparent-mass": ["apparent-mass", "--no-measure"],
    "modes": ["modes"],
    "sweep": ["sweep", "--scheduler", "serial", "--seconds", "2", "--mass-scale", "1", "--out", "OUT/s.csv"],
    "fit": ["fit", "--fit", "kz", "--max-nfev", "3", "--out", "OUT/fit"],
    "ssp": ["ssp", "--out", "OUT"],
}
# every command that opens an FMU, for the missing-FMU case
FMU_COMMANDS = {
    **PARAMS_COMMANDS,
    "fit": ["fit", "--fit", "kz", "--max-nfev", "3", "--validate", "fmu", "--out", "OUT/fit"],
    "osp": ["osp", "--out", "OUT"],
    "demo": ["demo", "--duration", "1", "--out", "OUT"],
    "fmu-path": ["fmu-path", PLANT_ID],
}


def run_cli(argv, capfd, tmp_path):
    """(exit status, stdout + stderr, the FMU log messages) of `seatvib ARGV` in-process."""
    argv = [str(tmp_path / "out") if a == "OUT" else a.replace("OUT/", f"{tmp_path / 'out'}/") for a in argv]
    del fmu._log_records[:]
    capfd.readouterr()
    try:
        code = cli.main(argv)
    except SystemExit as e:  # the commands' own SystemExit(message) for option errors
        code = e.code if isinstance(e.code, int) else 1
        if not isinstance(e.code, int):
            print(e.code, file=sys.stderr)
    out, err = capfd.readouterr()
    log = [rec[3] for rec in fmu._log_records]
    return code, out + err, log


def check_report(command, code, text, log, *needles):
    assert code != 0, f"seatvib {command} exited 0:\n{text}"
    assert "Traceback" not in text, text
    assert not any("illegal call sequence" in m for m in log), log
    assert "illegal call sequence" not in text, text
    lines = [ln for ln in text.splitlines() if ln.strip()]
    report = [ln for ln in lines if ln.startswith(f"seatvib {command}: ")]
    assert len(report) == 1, f"no one-line report of seatvib {command}:\n{text}"
    assert len(lines) <= 2, f"more than two lines:\n{text}"
    for needle in needles:
        assert needle in report[0], f"{needle!r} not in {report[0]!r}"


@pytest.mark.parametrize("command", sorted(PARAMS_COMMANDS))
def test_a_parameter_the_fmu_refuses(command, bad, capfd, tmp_path):
    code, text, log = run_cli([*PARAMS_COMMANDS[command], "--params", str(bad / "kz.ssv")], capfd, tmp_path)
    # the FMU's reason where an FMU refused it, else the same rule checked in Python first
    reason = "kz = -5" if command in ("fit", "ssp") else KZ_REASON
    check_report(command, code, text, log, str(bad / "kz.ssv"), reason)


@pytest.mark.parametrize("command", sorted(PARAMS_COMMANDS))
def test_a_malformed_ssv(command, bad, capfd, tmp_path):
    code, text, log = run_cli([*PARAMS_COMMANDS[command], "--params", str(bad / "broken.ssv")], capfd, tmp_path)
    check_report(command, code, text, log, str(bad / "broken.ssv"), "not readable XML")


def test_a_malformed_csv(bad, capfd, tmp_path):
    argv = ["fit", "--fit", "kz", "--target", f"apparent_mass_z={bad / 'bad.csv'}", "--out", "OUT/fit"]
    code, text, log = run_cli(argv, capfd, tmp_path)
    check_report("fit", code, text, log, f"{bad / 'bad.csv'}, line 2", "modulus = 'nan' is not a finite number")


@pytest.mark.parametrize("command", sorted(FMU_COMMANDS))
def test_a_missing_fmu(command, bad, capfd, tmp_path):
    code, text, log = run_cli([*FMU_COMMANDS[command], "--fmu-dir", str(bad / "empty")], capfd, tmp_path)
    check_report(command, code, text, log, str(bad / "empty"), ".fmu not found", "--fmu-dir")


@pytest.mark.parametrize("argv", [["comfort", "--seconds", "2"], ["report", "--seconds", "1", "--out", "OUT"],
                                  ["sweep", "--seconds", "1", "--out", "OUT/s.csv"]])
def test_a_road_run_no_longer_than_its_skipped_start(argv, capfd, tmp_path):
    code, text, log = run_cli(argv, capfd, tmp_path)
    check_report(argv[0], code, text, log, f"--seconds {argv[2]} must exceed")


def test_a_missing_vehicle_file(capfd, tmp_path):
    code, text, log = run_cli(["demo", "--vehicle", str(tmp_path / "none.fmu"), "--duration", "1",
                               "--out", "OUT"], capfd, tmp_path)
    check_report("demo", code, text, log, "none.fmu", "not found")


def test_an_unknown_fmu_name(capfd, tmp_path):
    """A name we do not ship is reported as that, not as a build that is missing."""
    code, text, log = run_cli(["fmu-path", "NoSuchModel"], capfd, tmp_path)
    check_report("fmu-path", code, text, log, "no FMU named 'NoSuchModel'", PLANT_ID)
    assert "install the wheel" not in text and "build_fmus" not in text, text


def test_the_installed_command_prints_one_line_and_debug_the_traceback(bad):
    """As a user runs it: `seatvib comfort --params kz.ssv` in a process of its own."""
    exe = Path(sys.executable).with_name("seatvib")
    cmd = [str(exe)] if exe.is_file() else [sys.executable, "-m", "seatvib.cli"]
    args = ["comfort", "--seconds", "3", "--params", str(bad / "kz.ssv")]
    proc = subprocess.run(cmd + args, capture_output=True, text=True, timeout=120, cwd=bad)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 1, text
    assert text.strip().splitlines() == [f"seatvib comfort: {bad / 'kz.ssv'}: PolePlacementController refused "
                                         f"fmi2ExitInitializationMode: design model: {KZ_REASON}"], text
    debug = subprocess.run(cmd + ["--debug"] + args, capture_output=True, text=True, timeout=120, cwd=bad)
    assert debug.returncode != 0
    assert "Traceback" in debug.stderr and "FmuCallError" in debug.stderr, debug.stderr
    assert "illegal call sequence" not in debug.stdout + debug.stderr, debug.stdout + debug.stderr


def test_a_refused_instance_is_freed_without_terminate(bad):
    """seatvib.fmu frees an instance whose initialization was refused without fmi2Terminate
    (the FMU logs "illegal call sequence" for a terminate in initialization mode)."""
    from seatvib import cosim
    from seatvib.ssv import plant_params

    plant = require_fmu(PLANT_ID)
    del fmu._log_records[:]
    fmu.echo_log(False)
    try:
        with pytest.raises(fmu.FmuCallError) as e:
            with cosim.Slave(plant, "refused") as s:
                s.start(plant_params(bad / "kz.ssv"))
    finally:
        fmu.echo_log(True)
    assert str(e.value) == f"{PLANT_ID} refused fmi2ExitInitializationMode: {KZ_REASON}"
    assert s.freed and not s.initialized and s.failed
    messages = [rec[3] for rec in fmu._log_records if rec[0] == "refused"]
    assert messages and not any("illegal call sequence" in m for m in messages), messages
