"""`inertia simulate` and `inertia study`: through typer's CliRunner and as the installed
command in a real subprocess."""

from __future__ import annotations

import csv
import io
import json
import os
import pty
import re
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import MOTORS, PAPER_MOTOR, read_terminal, require_font
from typer.testing import CliRunner

from calc.cli import app
from calc.errors import InputError
from calc.evaluation import evaluate
from calc.files import made_here
from calc.motorfile import load_motor

MOTOR = str(PAPER_MOTOR)
TWO_SINE = ["--mode", "continuous-slip-slip", "--signal", "two-sine"]
runner = CliRunner()


def invoke(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def test_the_csv_rows_are_counted_over_the_periods_it_writes(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Continuous slip-slip at kappa = 4 converges in period 46 of the 56 simulated: the
    CSV holds 46 periods, and 200 samples of them fit a limit of 10 000 rows."""
    monkeypatch.setattr("calc.cli.simulate.MAX_ROWS", 10_000)
    result = invoke(
        "simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "4", "--format", "csv"
    )
    assert result.exit_code == 0, result.output
    periods = {row["period"] for row in csv.DictReader(io.StringIO(result.stdout))}
    assert len(periods) == 46


def test_csv_rows_beyond_the_limit_leave_no_plot(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """The periods a CSV writes are known once the run is over, and are counted then:
    a refusal there (exit code 2) left the --plot file drawn, a command that failed
    with a file of its making behind it."""
    monkeypatch.setattr("calc.cli.simulate.MAX_ROWS", 1_000)  # 46 periods of 200 rows
    plot = tmp_path / "motion.svg"
    result = invoke(
        "simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "4", "--format", "csv",
        "--plot", str(plot),
    )  # fmt: skip
    assert result.exit_code == 2
    assert result.stderr.startswith("inertia simulate: --samples: 200 samples per period")
    assert not plot.exists()
    assert list(tmp_path.iterdir()) == []


def test_json_of_an_ideal_signal_holds_the_closed_form() -> None:
    result = invoke(
        "simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "4", "--format", "json"
    )
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    for key in (
        "motor",
        "mode",
        "signal",
        "periods",
        "velocity",
        "startup_periods",
        "startup_time",
        "smoothness",
        "closed_form",
    ):
        assert key in data
    closed = evaluate(load_motor(MOTOR), slip_slip_kappa=4.0).mode("continuous-slip-slip")
    assert data["closed_form"] == json.loads(json.dumps(closed.to_dict()))
    assert data["velocity"] == pytest.approx(closed.velocity, rel=1e-9)
    assert data["startup_periods"] == closed.startup_periods == 11
    assert set(data["periods"][0]) == {"index", "mean_velocity", "v_min", "v_max", "stick_fraction"}


README = (Path(__file__).parent.parent / "README.md").read_text(encoding="utf-8")
README_WORDS = " ".join(README.split())  # its phrases wherever its lines break


SIGNAL_KEYS = ["type", "period", "frequency", "highest_frequency", "peak_acceleration"]


@pytest.mark.parametrize(
    ("signal", "options", "own"),
    [
        ("ideal", (), ["rod_acceleration"]),
        ("pullback", ("--pullback-time", "20us"),
         ["rod_acceleration", "pullback_time", "pullback_acceleration", "dwell"]),
        ("fourier", ("--harmonics", "3"), ["rod_acceleration", "harmonics"]),
        ("two-sine", (), ["ratio", "phase", "amplitude", "second_amplitude"]),
    ],
)  # fmt: skip
def test_json_signal_keys_are_those_the_readme_lists(
    signal: str, options: tuple[str, ...], own: list[str]
) -> None:
    """The README listed the keys of a Fourier signal only, rod_acceleration among them,
    which the two-sine signal does not have."""
    data = json.loads(
        invoke(
            "simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", signal, *options,
            "--format", "json",
        ).stdout
    )  # fmt: skip
    assert list(data["signal"]) == SIGNAL_KEYS + own
    start = README.index("`signal` holds")
    said = " ".join(README[start : README.index("\n\n", start)].split())
    assert all(f"`{key}`" in said for key in SIGNAL_KEYS + own)
    if signal == "two-sine":
        assert "two-sine `ratio`, `phase` (in rad), `amplitude` and `second_amplitude`" in said
        assert "and no `rod_acceleration`" in said


def test_closed_form_has_the_keys_of_a_sweep_point() -> None:
    """The README called it the mode's entry of `inertia modes`, which has ranks and, with
    an actuator section, within_limits."""
    assert "without its `ranks` and `within_limits` (the keys of a point of" in README_WORDS
    args = ("--mode", "continuous-stick-slip", "--format", "json")
    data = json.loads(invoke("simulate", str(MOTORS / "focus-drive.yaml"), *args).stdout)
    point = json.loads(
        invoke(
            "sweep", str(MOTORS / "focus-drive.yaml"), "--kappa", "1:1:1", "--format", "json"
        ).stdout
    )["points"][1]
    assert point["mode"] == "continuous-stick-slip"
    assert data["closed_form"] == point


def test_options_choose_and_shape_the_signal() -> None:
    data = json.loads(
        invoke(
            "simulate",
            MOTOR,
            "--mode",
            "continuous-slip-slip",
            "--signal",
            "two-sine",
            "--frequency",
            "2.5kHz",
            "--ratio",
            "0.25",
            "--phase",
            "-175 deg",
            "--amplitude",
            "9um",
            "--periods",
            "4",
            "--format",
            "json",
            "--direction",
            "negative",
            "--q",
            "0.9",
        ).stdout
    )
    signal = data["signal"]
    assert signal["type"] == "two-sine"
    assert signal["frequency"] == pytest.approx(2500.0)
    assert signal["ratio"] == 0.25
    assert signal["amplitude"] == pytest.approx(9e-6)
    assert data["closed_form"] is None
    assert len(data["periods"]) == 4
    assert data["direction"] == "negative"
    pull = json.loads(
        invoke(
            "simulate",
            MOTOR,
            "--mode",
            "discrete-stick-slip",
            "--signal",
            "pullback",
            "--pullback-time",
            "20 us",
            "--format",
            "json",
        ).stdout
    )
    assert pull["signal"]["pullback_time"] == pytest.approx(20e-6)
    assert pull["signal"]["dwell"] > 0


def test_a_phase_of_many_turns_is_the_phase_it_comes_to(tmp_path: Path) -> None:
    """1e20 deg is exactly 280 deg plus whole turns; in radians, 1e20·pi/180 has lost
    every digit of that phase to rounding (the slider went at +31.7 mm/s, not -4.8)."""

    def run(motor: str, *args: str) -> dict[str, Any]:
        result = invoke("simulate", motor, "--mode", "continuous-slip-slip", "--signal",
                        "two-sine", *args, "--format", "json")  # fmt: skip
        assert result.exit_code == 0, result.stderr
        data: dict[str, Any] = json.loads(result.stdout)
        return data

    plain = run(MOTOR, "--phase", "-80 deg")
    for phase in ("1e20 deg", "1e16deg", "280 deg", "-440 deg"):
        many = run(MOTOR, "--phase", phase)
        assert many["signal"]["phase"] == pytest.approx(plain["signal"]["phase"], abs=1e-15)
        assert many["velocity"] == pytest.approx(plain["velocity"], rel=1e-12)
    assert run(MOTOR, "--phase", "3.6e17 deg")["signal"]["phase"] == 0.0
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "\ndrive:\n", "\ndrive:\n  signal: {type: two-sine, phase: 1e20 deg}\n", 1
    )
    path = tmp_path / "two-sine.yaml"
    path.write_text(text, encoding="utf-8")
    assert run(str(path))["velocity"] == pytest.approx(plain["velocity"], rel=1e-12)


def test_the_motor_files_signal_unless_overridden(tmp_path) -> None:  # type: ignore[no-untyped-def]
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "\ndrive:\n", "\ndrive:\n  signal: {type: fourier, harmonics: 4}\n", 1
    )
    path = tmp_path / "fourier.yaml"
    path.write_text(text, encoding="utf-8")
    mine = json.loads(
        invoke("simulate", str(path), "--mode", "discrete-slip-slip", "--format", "json").stdout
    )
    assert mine["signal"]["type"] == "fourier"
    assert mine["signal"]["harmonics"] == 4
    more = json.loads(
        invoke(
            "simulate",
            str(path),
            "--mode",
            "discrete-slip-slip",
            "--harmonics",
            "6",
            "--format",
            "json",
        ).stdout
    )
    assert more["signal"]["harmonics"] == 6
    ideal = json.loads(
        invoke(
            "simulate",
            str(path),
            "--mode",
            "discrete-slip-slip",
            "--signal",
            "ideal",
            "--format",
            "json",
        ).stdout
    )
    assert ideal["closed_form"] is not None


def test_csv_is_the_time_series() -> None:
    result = invoke(
        "simulate",
        MOTOR,
        "--mode",
        "discrete-stick-slip",
        "--periods",
        "2",
        "--samples",
        "50",
        "--format",
        "csv",
    )
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    assert list(rows[0]) == [
        "time",
        "period",
        "rod_position",
        "rod_velocity",
        "rod_acceleration",
        "slider_position",
        "slider_velocity",
        "slider_acceleration",
        "stuck",
    ]
    times = [float(r["time"]) for r in rows]
    assert times == sorted(times)
    assert {r["period"] for r in rows} == {"1", "2"}
    assert len(rows) >= 100
    assert {r["stuck"] for r in rows} == {"0", "1"}
    assert max(float(r["rod_position"]) for r in rows) == pytest.approx(25e-6, rel=1e-6)


def test_csv_rows_at_a_period_start_are_of_the_period_that_starts() -> None:
    # a sample at k T belongs to period k + 1, whose values it holds (the rod back at 0
    # after the pull-back); time // T put some of them, where k T is rounded down, in
    # period k
    result = invoke(
        "simulate",
        MOTOR,
        "--mode",
        "continuous-slip-slip",
        "--kappa",
        "4",
        "--periods",
        "8",
        "--samples",
        "7",
        "--format",
        "csv",
    )
    assert result.exit_code == 0, result.stderr
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    period = json.loads(
        invoke(
            "simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "4", "--format", "json"
        ).stdout
    )["period"]
    starts = 0
    for row in rows:
        time, index = float(row["time"]), int(row["period"])
        assert (index - 1) * period <= time < index * period, row
        if time == (index - 1) * period:
            starts += 1
            assert float(row["rod_position"]) == 0.0, row
    assert starts == 8


@pytest.mark.parametrize("amplitude", ["12.28um", "30um"])
def test_the_largest_two_sine_amplitude_said_is_taken(amplitude: str) -> None:
    # A_2/A_1 = 0.1 at -165 deg fits up to A_1 = 12.27869 um: said to the nearest, as
    # 12.2787 um, the amplitude advised was refused in turn
    shape = ("--signal", "two-sine", "--ratio", "0.1", "--phase", "-165deg")
    refused = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", *shape,
                     "--amplitude", amplitude)  # fmt: skip
    assert refused.exit_code == 2
    words = " ".join(refused.stderr.split())
    largest = words.split("the largest A_1 that fits is ")[1].split()[0]
    assert largest == "12.2786"
    taken = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", *shape,
                   "--amplitude", largest + "um", "--periods", "1", "--format", "json")  # fmt: skip
    assert taken.exit_code == 0, taken.stderr


def test_table_output() -> None:
    out = invoke("simulate", MOTOR, "--mode", "continuous-stick-slip").stdout
    assert "continuous stick-slip, κ = 1, positive direction; ideal signal" in out
    assert "simulated" in out
    assert "table 2" in out
    assert "p_0.99 (paper)" in out
    line = next(row for row in out.splitlines() if row.lstrip().startswith("v̄∞ [mm/s]"))
    assert line.split()[-2:] == ["59.9895", "59.9895"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--mode", "stepping"], "inertia simulate: --mode: 'stepping' is not one of"),
        (
            ["--mode", "discrete-slip-slip", "--kappa", "0.5"],
            "inertia simulate: --kappa: "
            "0.5 is out of range; slip-slip modes need 1 < kappa <= 1e12",
        ),
        (  # read once the mode is known: its hint knows the mode's range
            ["--mode", "discrete-stick-slip", "--kappa", "1,5"],
            "inertia simulate: --kappa: expected a number in decimal, such as 1.0, not '1,5'; "
            "write 1.5 (a decimal point, not a comma), though 1.5 is out of range: stick-slip "
            "modes need 1e-12 < kappa <= 1",
        ),
        (
            ["--mode", "discrete-slip-slip", "--kappa", "1.00000000000000001"],
            "inertia simulate: --kappa: 1.00000000000000001 is 1 in double precision, which is "
            "out of range: slip-slip modes need 1 < kappa <= 1e12; the nearest number taken is "
            "1.0000000000000002",
        ),
        (
            ["--mode", "discrete-slip-slip", "--signal", "fourier", "--harmonics", "0"],
            "inertia simulate: --harmonics: "
            "0 is out of range; the Fourier series needs at least 1 harmonic",
        ),
        (
            ["--mode", "discrete-slip-slip", "--signal", "fourier"],
            "inertia simulate: --harmonics: the fourier signal needs the number of harmonics",
        ),
        (
            ["--mode", "discrete-slip-slip", "--harmonics", "3"],
            "inertia simulate: --harmonics: "
            "applies to the fourier signal, not to ideal; add --signal "
            "fourier",
        ),
        (
            ["--mode", "continuous-slip-slip", "--signal", "two-sine", "--amplitude", "10 um"],
            "inertia simulate: --amplitude: "
            "the two-sine signal leaves the stroke: it spans 25.9808 µm",
        ),
        (
            ["--mode", "discrete-slip-slip", "--signal", "pullback", "--pullback-time", "20 um"],
            "inertia simulate: --pullback-time: "
            "'20 um' is a length; expected a time such as '2 ms'",
        ),
        (
            ["--mode", "discrete-slip-slip", "--signal", "pullback", "--pullback-time", "-2 us"],
            "inertia simulate: --pullback-time: '-2 us' is out of range: must be positive",
        ),
        (  # not "write it with one, such as '0 s'", which would be refused next
            ["--mode", "discrete-slip-slip", "--signal", "pullback", "--pullback-time", "0"],
            "inertia simulate: --pullback-time: '0' is out of range: must be positive, with a "
            "unit, such as '2 ms'",
        ),
        (
            ["--mode", "discrete-slip-slip", "--signal", "two-sine", "--ratio", "-1"],
            "inertia simulate: --ratio: -1 is out of range: must be positive",
        ),
        (  # the file refuses an amplitude below 1 pm, as every length; the option too
            ["--mode", "continuous-slip-slip", "--signal", "two-sine", "--amplitude", "0.5pm"],
            "inertia simulate: --amplitude: 5e-13 m is out of range: must be at least 1 pm "
            "(1e-12 m), at most 1 m",
        ),
        (
            ["--mode", "discrete-slip-slip", "--signal", "two-sine", "--phase", "90"],
            "inertia simulate: --phase: '90' has no unit; write it with one, such as '90 rad' "
            "or '90 deg'",
        ),
        (
            ["--mode", "discrete-slip-slip", "--periods", "0"],
            "inertia simulate: --periods: 0 is out of range",
        ),
        (
            ["--mode", "discrete-slip-slip", "--periods", "100001"],
            "inertia simulate: --periods: "
            "100001 is out of range; at most 100000 periods are simulated",
        ),
        (  # far beyond what the simulation resolves or memory holds: refused, not run
            ["--mode", "continuous-slip-slip", "--signal", "fourier", "--harmonics", "5000"],
            "inertia simulate: --harmonics: 5000 is out of range; the Fourier series needs at "
            "least 1 harmonic, and at most 100",
        ),
        (
            ["--mode", "continuous-slip-slip", "--format", "csv", "--samples", "1000000"],
            "inertia simulate: --samples: "
            "1000000 is out of range; at most 10000 samples per period",
        ),
        (
            [
                "--mode",
                "continuous-slip-slip",
                "--format",
                "csv",
                "--samples",
                "5000",
                "--periods",
                "5000",
            ],
            "inertia simulate: --samples: 5000 samples per period for 5000 periods is more than "
            "10,000,000 rows of CSV",
        ),
        (  # --periods alone: told of it, not of --samples, which was not given
            ["--mode", "continuous-slip-slip", "--format", "csv", "--periods", "60000"],
            "inertia simulate: --periods: 200 samples per period (the default) for 60000 "
            "periods is more than 10,000,000 rows of CSV",
        ),
        (  # the table and JSON have no samples: not silently ignored
            ["--mode", "continuous-slip-slip", "--samples", "50"],
            "inertia simulate: --samples: applies to --format csv, the time series, not to "
            "table; add --format csv",
        ),
        (
            ["--mode", "continuous-slip-slip", "--format", "json", "--samples=50"],
            "inertia simulate: --samples: applies to --format csv, the time series, not to json",
        ),
        (
            ["--mode", "continuous-slip-slip", "--signal", "two-sine", "--ratio", "1e300"],
            "inertia simulate: --ratio: 1e300 is out of range: must be positive, at most 1e6",
        ),
        (  # just beyond a limit, with the digits that show it is beyond: not "1e6 ... at most 1e6"
            [*TWO_SINE, "--ratio", "1000000.0001"],
            "--ratio: 1000000.0001 is out of range: must be positive, at most 1e6",
        ),
        (
            [*TWO_SINE, "--frequency", "0.9999999uHz"],
            "inertia simulate: --frequency: 9.999999e-7 Hz is out of range: the two-sine signal is "
            "simulated from 1e-6 Hz to 1e9 Hz",
        ),
        (
            [*TWO_SINE, "--amplitude", "0.9999999pm"],
            "inertia simulate: --amplitude: 9.999999e-13 m is out of range: must be at least 1 pm",
        ),
        (
            ["--mode", "continuous-slip-slip", "--signal", "two-sine", "--frequency", "1e100 Hz"],
            "inertia simulate: --frequency: "
            "1e100 Hz is out of range: the two-sine signal is simulated "
            "from 1e-6 Hz to 1e9 Hz",
        ),
        (  # at 1e-18 s the slider came out at 5 m/s instead of 0.068
            [
                "--mode",
                "continuous-slip-slip",
                "--signal",
                "pullback",
                "--pullback-time",
                "1e-18 s",
            ],
            "inertia simulate: --pullback-time: 1e-18 s is too short for continuous "
            "slip-slip at kappa = 2: the rod would brake at more than 1e9 times a_R, beyond "
            "what the simulation resolves; give at least 2.01e-8 s, or the ideal signal for "
            "an instantaneous pull-back",
        ),
        (
            ["--mode", "continuous-slip-slip", "--signal", "pullback", "--pullback-time", "1s"],
            "inertia simulate: --pullback-time: 1 s is out of range for continuous slip-slip "
            "at kappa = 2: the pull-back is simulated up to 1000 times the ideal period "
            "T = 0.000449 s",
        ),
        (
            ["--mode", "discrete-slip-slip", "--plot", "a.jpg"],
            "inertia simulate: --plot: 'a.jpg': the file name must end in .svg, .png or .pdf",
        ),
        (
            ["--mode", "discrete-slip-slip", "--plot", "/nonexistent/dir/a.png"],
            "inertia simulate: --plot: cannot write '/nonexistent/dir/a.png'",
        ),
    ],
)
def test_bad_options_are_one_line_exit_2(args: list[str], message: str) -> None:
    result = invoke("simulate", MOTOR, *args)
    assert result.exit_code == 2
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert message in lines[0]
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ([], "inertia study: --max-frequency: give the drive-frequency limit"),
        (["--max-frequency", "5000"], "inertia study: --max-frequency: '5000' has no unit"),
        (
            ["--max-frequency", "5 kHz", "--max-harmonics", "0"],
            "inertia study: --max-harmonics: 0 is out",
        ),
        (
            ["--max-frequency", "5 kHz", "--max-harmonics", "101"],
            "inertia study: --max-harmonics: 101 is out of range; at most 100 harmonics",
        ),
        (
            ["--max-frequency", "1e-300 Hz"],
            "inertia study: --max-frequency: "
            "1e-300 Hz is out of range: the signals are simulated for "
            "limits from 2e-6 Hz to 1e9 Hz",
        ),
        (  # 1e9 beside "to 1e9 Hz" would not say what is wrong
            ["--max-frequency", "1000000.1kHz"],
            "inertia study: --max-frequency: 1.0000001e9 Hz is out of range",
        ),
        (["--max-frequency", "1.9999999uHz"], "--max-frequency: 1.9999999e-6 Hz is out of range"),
    ],
)
def test_bad_study_options(args: list[str], message: str) -> None:
    result = invoke("study", MOTOR, *args)
    assert result.exit_code == 2
    assert result.stdout == ""
    assert message in result.stderr
    assert len(result.stderr.splitlines()) == 1


def test_a_study_limit_from_the_file_is_blamed_on_the_file(tmp_path: Path) -> None:
    """Beyond what is simulated, a limit the file gives is an error at its line, not of an
    option the user never gave; the same limit as the option is the option's error."""
    text = PAPER_MOTOR.read_text(encoding="utf-8") + "actuator:\n  max_frequency: 5 GHz\n"
    path = tmp_path / "fast.yaml"
    path.write_text(text, encoding="utf-8")
    line = text.splitlines().index("  max_frequency: 5 GHz") + 1
    result = invoke("study", str(path))
    assert result.exit_code == 2
    assert result.stderr.splitlines() == [
        f"{path}:{line}:18: actuator.max_frequency: 5e9 Hz is out of range: the signals are "
        "simulated for limits from 2e-6 Hz to 1e9 Hz"
    ]
    given = invoke("study", str(path), "--max-frequency", "5 GHz")
    assert given.stderr.startswith("inertia study: --max-frequency: 5e9 Hz is out of range")
    assert (
        invoke("study", str(path), "--max-frequency", "4 kHz", "--max-harmonics", "1").exit_code
        == 0
    )


def test_study_table_takes_the_actuator_limit_by_default(tmp_path) -> None:  # type: ignore[no-untyped-def]
    text = PAPER_MOTOR.read_text(encoding="utf-8") + "actuator:\n  max_frequency: 4 kHz\n"
    if "\nactuator:" in PAPER_MOTOR.read_text(encoding="utf-8"):
        pytest.skip("the bundled motor already has an actuator section")
    path = tmp_path / "limited.yaml"
    path.write_text(text, encoding="utf-8")
    result = invoke("study", str(path), "--max-harmonics", "3")
    assert result.exit_code == 0, result.stderr
    assert "highest harmonic at most F = 4000.00 Hz" in result.stdout
    assert "fastest:" in result.stdout


def test_the_help_states_the_ranges_of_harmonics_and_ratio() -> None:
    """--harmonics said 'N >= 1' and --ratio '> 0', where 101 and 2e6 are refused; the
    help's bounds are kept apart from calc.motor's, which --help does not import."""
    from calc.cli import simulate
    from calc.motor import MAX_HARMONICS, MAX_RATIO

    assert (simulate.MAX_HARMONICS, float(simulate.MAX_RATIO)) == (MAX_HARMONICS, MAX_RATIO)
    shown = {
        command: " ".join(invoke(command, "--help").stdout.replace("│", " ").split())
        for command in ("simulate", "study")
    }
    assert "fourier: N terms, 1 <= N <= 100." in shown["simulate"]
    assert "two-sine: 0 < A_2/A_1 <= 1e6." in shown["simulate"]
    assert "1 to N harmonics, N <= 100;" in shown["study"]
    for args, message in (
        (["--signal", "fourier", "--harmonics", "101"], "--harmonics: 101 is out of range"),
        (["--signal", "two-sine", "--ratio", "2e6"], "--ratio: 2e6 is out of range"),
    ):
        result = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", *args)
        assert result.exit_code == 2
        assert message in result.stderr


def test_help_has_examples() -> None:
    for command in ("simulate", "study"):
        result = invoke(command, "--help")
        assert result.exit_code == 0
        assert "Examples" in result.stdout


@pytest.mark.slow
def test_installed_command_draws_and_prints(inertia_command: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    figures = {suffix: tmp_path / f"motion.{suffix}" for suffix in ("png", "svg", "pdf")}
    for suffix, path in figures.items():
        done = subprocess.run(
            [
                inertia_command,
                "simulate",
                MOTOR,
                "--mode",
                "discrete-slip-slip",
                "--signal",
                "fourier",
                "--harmonics",
                "3",
                "--plot",
                str(path),
                "--format",
                "json",
            ],
            capture_output=True,
            text=True,
            check=False,
        )
        assert done.returncode == 0, done.stderr
        assert json.loads(done.stdout)["signal"]["harmonics"] == 3
        start = path.read_bytes()[:8]
        assert start.startswith({"png": b"\x89PNG", "svg": b"<?xml", "pdf": b"%PDF"}[suffix])
    study_plot = tmp_path / "study.png"
    done = subprocess.run(
        [
            inertia_command,
            "study",
            MOTOR,
            "--max-frequency",
            "5kHz",
            "--max-harmonics",
            "4",
            "--plot",
            str(study_plot),
            "--format",
            "csv",
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("signal,mode,harmonics")
    assert study_plot.read_bytes().startswith(b"\x89PNG")
    bad = subprocess.run(
        [inertia_command, "simulate", MOTOR, "--mode", "discrete-slip-slip", "--kappa", "0.5"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert bad.returncode == 2
    assert bad.stdout == ""
    assert (
        bad.stderr.strip()
        == "inertia simulate: --kappa: 0.5 is out of range; slip-slip modes need 1 < kappa <= 1e12"
    )


def test_the_figures_show_what_they_say() -> None:
    from calc.simulation_plots import simulation_figure, study_figure
    from calc.study import signal_spec, simulate_drive, study

    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "pullback", pullback_time=20e-6)
    figure = simulation_figure(simulate_drive(motor, "discrete-stick-slip", signal=spec))
    position, velocity, acceleration, means = figure.axes
    assert position.get_xlabel() == ""
    assert acceleration.get_xlabel() == "t [ms]"
    assert means.get_xlabel() == "period p"
    # the rod's pull-back at -2.1 m/s is off the scale, marked with its value; the
    # slider's velocities (up to 79 mm/s) are not
    low, high = velocity.get_ylim()
    assert -100 < low < 0 < 79 < high < 100
    assert any("rod to -21" in text.get_text() for text in velocity.texts)
    ideal = simulation_figure(simulate_drive(motor, "continuous-stick-slip", periods=3))
    arrows = [a for a in ideal.axes[1].texts if a.get_text() == ""]
    assert len(arrows) == 3  # one per pull-back: the rod's velocity is infinite there
    assert ideal.axes[2].get_xlabel() == "t [ms]"  # 1.96 ms: ticks read 0-999
    drawn = study_figure(study(motor, 5000.0, max_harmonics=3, two_sine=False))
    lines = [line.get_label() for line in drawn.axes[0].get_lines()]
    assert "Fourier series of continuous slip-slip" in lines


def test_the_study_figure_shows_a_signal_that_drives_backwards() -> None:
    """A sine (N = 1) drives the slider down an inclined rod: -27 mm/s, which the axis,
    starting at 0, cut off the figure."""
    from calc.simulation_plots import study_figure
    from calc.study import study

    motor = load_motor(MOTOR).replace(orientation="30 deg")
    result = study(motor, 5000.0, max_harmonics=2, two_sine=False)
    slowest = min(c.velocity for c in result.candidates) * 1e3
    assert slowest < -20
    low, high = study_figure(result).axes[0].get_ylim()
    assert low < slowest < 0 < high
    level = study_figure(study(load_motor(MOTOR), 5000.0, max_harmonics=2, two_sine=False))
    assert level.axes[0].get_ylim()[0] == 0.0  # nothing below 0: the axis starts there


def test_the_study_figure_names_its_direction() -> None:
    """On an inclined rod the two directions give different figures, and their titles were
    the same ('drive signals with no harmonic above 5000 Hz'), as the table's header and
    the simulation's title are not."""
    from calc.simulation_plots import study_figure
    from calc.study import study

    motor = load_motor(MOTOR).replace(orientation="30 deg")
    for direction in ("positive", "negative"):
        result = study(motor, 5000.0, max_harmonics=1, two_sine=False, direction=direction)
        title = study_figure(result).get_suptitle()
        assert title.endswith(f"above 5000 Hz, {direction} direction")


def test_a_signal_that_moves_the_slider_the_wrong_way_or_not_at_all_is_said_so(
    tmp_path: Path,
) -> None:
    """A sine on an inclined rod drives the slider down it: the table gave v̄∞ = -11.7
    mm/s and 'mode observed: discrete slip-slip', and nothing said it went backwards."""
    inclined = tmp_path / "inclined.yaml"
    text = Path(MOTOR).read_text(encoding="utf-8")
    inclined.write_text(text.replace("orientation: 0 deg", "orientation: 30 deg"), encoding="utf-8")
    args = ("--mode", "continuous-slip-slip", "--signal", "fourier", "--harmonics", "1")
    down = invoke("simulate", str(inclined), *args)
    assert down.exit_code == 0, down.output
    lines = down.stdout.splitlines()
    assert lines[2] == "inclined at 30 deg: the negative direction differs (--direction negative)"
    assert lines[5] == (
        "v̄∞ < 0: this signal drives the slider backwards, against the positive direction of travel"
    )
    level = invoke("simulate", MOTOR, *args).stdout.splitlines()
    assert level[4] == "v̄∞ = 0: this signal does not move the slider on average"
    ideal = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip").stdout
    assert "this signal" not in ideal


def test_study_json_and_a_plot_that_cannot_be_written(tmp_path) -> None:  # type: ignore[no-untyped-def]
    result = invoke(
        "study",
        MOTOR,
        "--max-frequency",
        "5kHz",
        "--max-harmonics",
        "2",
        "--format",
        "json",
        "--plot",
        str(tmp_path / "study.svg"),
    )
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["candidates"][data["best"]["velocity"]]["signal"] == "two-sine"
    assert (tmp_path / "study.svg").read_text(encoding="utf-8").startswith("<?xml")
    folder = tmp_path / "taken.png"
    folder.mkdir()  # a folder where the figure should go
    result = invoke("simulate", MOTOR, "--mode", "discrete-stick-slip", "--plot", str(folder))
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith(f"inertia simulate: --plot: cannot write '{folder}'")


def test_the_command_line_knows_the_simulators_period_limit() -> None:
    from calc import simulation
    from calc.cli import simulate

    assert simulate.MAX_PERIODS == simulation.MAX_PERIODS


def test_a_plot_is_written_through_a_link_and_keeps_its_mode(tmp_path: Path) -> None:
    """--plot replaces a figure it drew whole: through a symbolic link to it, with the
    file's permissions, and only once the drawing is done."""
    target = tmp_path / "kept" / "motion.svg"
    target.parent.mkdir()
    drawn = invoke("simulate", MOTOR, "--mode", "discrete-slip-slip", "--plot", str(target))
    assert drawn.exit_code == 0, drawn.output
    first = target.read_bytes()
    target.chmod(0o640)
    link = tmp_path / "motion.svg"
    link.symlink_to(target)
    result = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", "--plot", str(link))
    assert result.exit_code == 0, result.output
    assert link.is_symlink()
    assert target.read_bytes() not in (first, b"")  # the new figure
    assert oct(target.stat().st_mode & 0o777) == oct(0o640)
    assert sorted(p.name for p in target.parent.iterdir()) == ["motion.svg"]


@pytest.mark.parametrize("suffix", [".svg", ".png", ".pdf"])
def test_a_plot_it_drew_is_replaced_without_being_asked(tmp_path: Path, suffix: str) -> None:
    plot = tmp_path / f"motion{suffix}"
    for mode in ("discrete-slip-slip", "continuous-slip-slip"):
        result = invoke("simulate", MOTOR, "--mode", mode, "--plot", str(plot))
        assert result.exit_code == 0, result.output
        assert made_here(plot)
    assert sorted(p.name for p in tmp_path.iterdir()) == [plot.name]


def kept(plot: Path) -> str:
    """What `inertia simulate` says of a --plot file it did not draw, and keeps."""
    return (
        f"inertia simulate: --plot: '{plot}' exists and is not marked as drawn by "
        "inertia-calc; not replaced (move it away, give the plot another name, or give "
        "--force to replace it)\n"
    )


@pytest.mark.parametrize("kind", ["file", "link", "dangling link"])
def test_a_plot_keeps_what_it_did_not_draw_unless_forced(tmp_path: Path, kind: str) -> None:
    """A file of the user's (a figure drawn otherwise, notes), or a link to one, or a
    link to nothing, is kept; --force replaces the link itself, never what it points to."""
    notes = tmp_path / "notes.svg"
    plot = tmp_path / "plot.svg"
    if kind == "file":
        plot.write_text("my figure")
    else:
        if kind == "link":
            notes.write_text("precious notes")
        plot.symlink_to(notes)
    before = sorted(p.name for p in tmp_path.iterdir())
    args = ("simulate", MOTOR, "--mode", "discrete-slip-slip", "--plot", str(plot))
    refused = invoke(*args)
    assert refused.exit_code == 2
    assert refused.stdout == ""
    assert refused.stderr == kept(plot)
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    if kind == "file":
        assert plot.read_text() == "my figure"
    forced = invoke(*args, "--force")
    assert forced.exit_code == 0, forced.output
    assert not plot.is_symlink()
    assert made_here(plot)
    if kind == "link":
        assert notes.read_text() == "precious notes"
    else:
        assert not notes.exists()


@pytest.mark.parametrize("drawn_meanwhile", [False, True], ids=["the user's", "a figure of ours"])
def test_a_plot_made_while_it_ran_is_kept(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, drawn_meanwhile: bool
) -> None:
    """A file made at the --plot path while the simulation ran (it was looked for at the
    start, which may be hours before the end) is kept, and the run refused, as one that
    was there at the start; one that inertia-calc drew is replaced, as ever."""
    from calc import simulation_plots

    plot, ours = tmp_path / "motion.svg", tmp_path / "earlier" / "motion.svg"
    ours.parent.mkdir()
    args = ("simulate", MOTOR, "--mode", "continuous-slip-slip", "--plot", str(ours))
    assert invoke(*args).exit_code == 0
    draw = simulation_plots.simulation_figure

    def meanwhile(report: object) -> object:
        if drawn_meanwhile:
            plot.write_bytes(ours.read_bytes())
        else:
            plot.write_text("my figure")
        return draw(report)  # type: ignore[arg-type]

    monkeypatch.setattr(simulation_plots, "simulation_figure", meanwhile)
    result = invoke("simulate", MOTOR, "--mode", "discrete-slip-slip", "--plot", str(plot))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["earlier", "motion.svg"]
    if drawn_meanwhile:
        assert result.exit_code == 0, result.output
        assert made_here(plot)
        assert plot.read_bytes() != ours.read_bytes()  # the discrete slip-slip run's
        return
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == kept(plot)
    assert plot.read_text() == "my figure"


def test_study_keeps_a_plot_it_did_not_draw(tmp_path: Path) -> None:
    plot = tmp_path / "study.png"
    plot.write_bytes(b"my picture")
    args = ("study", MOTOR, "--max-frequency", "5kHz", "--max-harmonics", "1", "--plot", str(plot))
    assert invoke(*args).exit_code == 2
    assert plot.read_bytes() == b"my picture"
    assert invoke(*args, "--force").exit_code == 0
    assert made_here(plot)


@pytest.mark.parametrize("command", [["simulate", "--mode", "discrete-slip-slip"],
                                     ["study", "--max-frequency", "5kHz"]])  # fmt: skip
def test_force_without_a_plot_is_refused(command: list[str]) -> None:
    """--force alone did nothing, in silence, as --samples without --format csv did: a
    user who meant --plot learns it before the run, not after it."""
    result = invoke(command[0], MOTOR, *command[1:], "--force")
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == (
        f"inertia {command[0]}: --force: applies to the --plot file, and no --plot is given; "
        "add --plot FILE or leave --force out\n"
    )


@pytest.mark.parametrize(
    ("plot", "message"),
    [
        (".png", "'.png' is a file type with no name; give the plot a name, such as 'plot.png'"),
        ("out/.SVG", "'out/.SVG' is a file type with no name; give the plot a name, such as "
         "'out/plot.SVG'"),  # was told it "must end in .svg, .png or .pdf"
        ("afile/x.png", "cannot write 'afile/x.png': 'afile' is a file, not a folder; give "
         "the plot a path in a folder"),
        ("afile/sub/x.png", "cannot write 'afile/sub/x.png': 'afile' is a file, not a folder; "
         "give the plot a path in a folder"),
        ("out/sub/x.png", "cannot write 'out/sub/x.png': no folder 'out/sub'; create it first, "
         "or give the plot a path in a folder that exists"),
        ("dl/sub/x.png", "cannot write 'dl/sub/x.png': 'dl' is a link to nothing, not a "
         "folder; give the plot a path in a folder"),  # was told to create it
        # a name ending in '/', a folder's: 'out.svg/' wrote the file out.svg
        ("x.svg/", "'x.svg/' ends in '/', as a folder does; give the plot a file name, such "
         "as 'x.svg'"),
        ("out/", "'out/' ends in '/', as a folder does; give the plot a file name, such as "
         "'out/plot.svg'"),
    ],
)  # fmt: skip
def test_a_plot_named_by_its_type_or_below_a_file_is_said_so(
    plot: str, message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A file where a folder of the plot's path should be was called "no folder
    'afile/sub'"; '.png' was told to end in .png."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("mine")
    (tmp_path / "out").mkdir()
    (tmp_path / "dl").symlink_to("nowhere")
    result = invoke("simulate", str(PAPER_MOTOR), "--mode", "discrete-slip-slip", "--plot", plot)
    assert (result.exit_code, result.stderr) == (2, f"inertia simulate: --plot: {message}\n")
    assert result.stdout == ""
    assert (tmp_path / "afile").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["afile", "dl", "out"]


def test_the_plot_does_not_replace_the_motor_file(tmp_path: Path) -> None:
    motor = tmp_path / "m.svg"  # a motor file with an unusual name
    motor.write_bytes(Path(MOTOR).read_bytes())
    result = invoke("simulate", str(motor), "--mode", "discrete-stick-slip", "--plot", str(motor))
    assert result.exit_code == 2
    assert (
        result.stderr
        == f"inertia simulate: --plot: '{motor}' is the motor file; give the plot another name\n"
    )
    assert motor.read_bytes() == Path(MOTOR).read_bytes()


def test_beyond_a_kappa_of_1e6_the_table_says_that_rounding_grows() -> None:
    """Up to kappa = 1e6 the simulation keeps to table 2 within 1e-9 (v̄∞, ς∞, x̄∞), for
    every bundled motor, slip-slip mode and direction (measured: 1.2e-10; the larger
    figures of the note were measured alike, by hand); beyond, the table says so."""
    from conftest import MOTORS

    from calc.motorfile import load_motor
    from calc.study import PRECISE_KAPPA, simulate_drive

    for path in sorted(MOTORS.glob("*.yaml")):
        motor = load_motor(path)
        for mode in ("discrete-slip-slip", "continuous-slip-slip"):
            for direction in ("positive", "negative"):
                data = simulate_drive(
                    motor, mode, kappa=PRECISE_KAPPA, direction=direction
                ).to_dict()
                for key in ("velocity", "smoothness", "step"):
                    assert data[key] == pytest.approx(data["closed_form"][key], rel=1e-9)
    note = "κ above 1e6: rounding grows with κ"
    args = ("simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa")
    assert note in invoke(*args, "1e12").stdout
    assert note not in invoke(*args, "1e6").stdout


@pytest.mark.parametrize(
    ("contact_force", "mode", "kappa", "off"),
    [
        # mu0 = 10 mu_d: the slider's speeds span 1e-13 of the rod's; half of table 2's
        (None, "discrete-slip-slip", "1e12", "50"),
        # a_d+ within 1e-12 of zero: 4.7 times table 2's, whole per cent (was '3.7e+02')
        ("0.392400000000012 N", "continuous-slip-slip", "10", "370"),
    ],
)
def test_a_simulation_off_table_2_past_rounding_says_so(
    tmp_path: Path, contact_force: str | None, mode: str, kappa: str, off: str
) -> None:
    """Where the slider's speeds come near those the simulator takes for contact, the
    ideal signal's v̄∞ is off table 2's by more than rounding: the table says so, under
    the header. The paper's motor at kappa = 1e12 (3e-5 off, the rounding the kappa
    note tells) and at 4 are not."""
    if contact_force is None:
        text = PAPER_MOTOR.read_text(encoding="utf-8").replace("static: 0.176", "static: 1.6")
    else:
        text = (MOTORS / "vertical-lift.yaml").read_text(encoding="utf-8")
        text = re.sub(r"(?m)^contact_force: .*$", f"contact_force: {contact_force}", text)
    motor = tmp_path / "m.yaml"
    motor.write_text(text, encoding="utf-8")
    note = (
        f"the simulated v̄∞ is {off} % off table 2's, past rounding: the slider's\n"
        "speeds are too near those the simulation takes for contact; table 2 holds here\n"
    )
    shown = invoke("simulate", str(motor), "--mode", mode, "--kappa", kappa).stdout
    assert note in shown
    table = shown[: shown.index("\n\n")]  # the header, where the note stands
    assert note in table + "\n"
    for kappa in ("1e12", "4"):
        args = ("simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", kappa)
        assert "past rounding" not in invoke(*args).stdout


def test_a_slider_that_can_just_climb_is_simulated_to_rounding(tmp_path: Path) -> None:
    """Discrete slip-slip on the lift with a_d+ = 1e-9 m/s^2 (F_M = 0.39240000004 N): the
    slider, whose speeds are some 1000 times the contact limit, comes to rest within
    rounding of each period's end. That rounding was carried into the next period and grew
    in every one, up to the contact limit: v̄∞ was 0.059 % off eq. (43), said so under the
    header, and the mode was observed as continuous slip-slip."""
    text = (MOTORS / "vertical-lift.yaml").read_text(encoding="utf-8")
    text = re.sub(r"(?m)^contact_force: .*$", "contact_force: 0.39240000004 N", text)
    motor = tmp_path / "m.yaml"
    motor.write_text(text, encoding="utf-8")
    args = ("simulate", str(motor), "--mode", "discrete-slip-slip", "--kappa", "1.5")
    assert "past rounding" not in invoke(*args).stdout
    data = json.loads(invoke(*args, "--format", "json").stdout)
    assert data["observed_mode"] == "discrete-slip-slip"
    assert data["steady"]["v_min"] == 0.0
    # the few periods simulated round to 1e-15; the closed form is eq. (43)
    assert data["velocity"] == pytest.approx(data["closed_form"]["velocity"], rel=1e-12)


def test_an_extreme_within_rounding_of_zero_is_shown_as_zero() -> None:
    """Discrete stick-slip on the lift: the slider comes to rest as each period ends, T
    rounded a hair before it stops. v_min was computed as 1.4e-17 m/s beside v_max =
    0.0549 m/s; it is the rod's 0 now that a slider in contact starts the next period at
    the rod's velocity, and an extreme as small beside the other is still shown as 0
    (JSON as computed)."""
    from calc.study import _extremes

    args = ("simulate", str(MOTORS / "vertical-lift.yaml"), "--mode", "discrete-stick-slip")
    steady = json.loads(invoke(*args, "--format", "json").stdout)["steady"]
    assert steady["v_min"] == 0.0
    assert "0.00000 … 54.8762" in invoke(*args).stdout
    assert _extremes(1.4e-17, steady["v_max"], 1e3) == "0.00000 … 54.8762"
    assert _extremes(-steady["v_max"], -1.4e-17, 1e3) == "-54.8762 … 0.00000"


def test_a_slider_that_gets_nowhere_is_at_rest_in_table_and_json() -> None:
    """A pure sine (one harmonic) swings the slider by ±12.7 mm/s and gets it nowhere.
    JSON gave v̄∞ = 0 and ς∞ = 0 but x̄∞ = -2.5e-21 m, and the table the rounding they
    came from, v̄∞ = -5.57e-15 mm/s (backwards) and ς∞ = 2.2e-16."""
    args = ("simulate", MOTOR, "--mode", "continuous-slip-slip", "--signal", "fourier",
            "--harmonics", "1")  # fmt: skip
    data = json.loads(invoke(*args, "--format", "json").stdout)
    assert data["steady"]["v_max"] > 0.01
    assert (data["velocity"], data["step"], data["smoothness"]) == (0.0, 0.0, 0.0)
    rows = {line.split("  ")[0].strip(): line.split() for line in invoke(*args).stdout.splitlines()}
    assert rows["v̄∞ [mm/s]"][-1] == "0.00000"
    assert rows["x̄∞ [µm]"][-1] == "0.00000"
    assert rows["ς∞"][-1] == "0"


def test_a_slider_that_stops_as_the_period_ends_does_not_stick() -> None:
    """Discrete slip-slip on the lift: the slider comes to rest just as each period ends,
    and sticks for no time. Its velocity there, taken as a step of a_d^- from its peak,
    came out at -3.5e-18 m/s, and each period carried it into the next until, in period 3,
    the slider stopped 2.2e-19 s before T: a CSV row said `stuck = 1` there, and the JSON
    gave a stick fraction of 2.1e-16 in steady state but 0 in periods 1 and 2."""
    args = ("simulate", str(MOTORS / "vertical-lift.yaml"), "--mode", "discrete-slip-slip",
            "--kappa", "3")  # fmt: skip
    data = json.loads(invoke(*args, "--format", "json").stdout)
    assert data["steady"]["stick_fraction"] == 0.0
    assert data["steady"]["v_min"] == 0.0
    assert all(period["stick_fraction"] == 0.0 for period in data["periods"])
    rows = list(csv.DictReader(io.StringIO(invoke(*args, "--format", "csv").stdout)))
    assert {row["stuck"] for row in rows} == {"0"}
    stuck = next(row for row in invoke(*args).stdout.splitlines() if "stuck [% of T]" in row)
    assert stuck.split()[-2:] == ["0", "-"]


def test_a_slider_that_never_slips_is_in_no_mode() -> None:
    """One harmonic at kappa = 0.1323: the rod never accelerates past what stiction holds,
    the slider moves with it all period and gets nowhere. That is no mode of operation
    (the README: stick-slip sticks for part of a period), not discrete stick-slip."""
    args = ("simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "fourier",
            "--harmonics", "1", "--kappa", "0.1323")  # fmt: skip
    data = json.loads(invoke(*args, "--format", "json").stdout)
    assert data["steady"]["stick_fraction"] == 1.0
    assert data["velocity"] == 0.0
    assert data["observed_mode"] is None
    assert "mode observed           none: it gets nowhere" in invoke(*args).stdout
    # one harmonic of continuous slip-slip: the slider slips back as far as forward, and
    # gets nowhere too (it was said to be in discrete slip-slip)
    sine = json.loads(invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", "--signal",
                             "fourier", "--harmonics", "1", "--format", "json").stdout)  # fmt: skip
    assert sine["steady"]["stick_fraction"] < 0.5
    assert abs(sine["velocity"]) < 1e-15
    assert sine["observed_mode"] is None
    # at kappa = 1e-10 the slider sticks for all but 1.1e-10 of a period, and steps
    tiny = json.loads(invoke("simulate", MOTOR, "--mode", "discrete-stick-slip", "--kappa",
                             "1e-10", "--format", "json").stdout)  # fmt: skip
    assert tiny["steady"]["stick_fraction"] > 1.0 - 1e-9
    assert tiny["observed_mode"] == "discrete-stick-slip"
    assert tiny["step"] == pytest.approx(25e-6, rel=1e-9)


def _on_a_terminal(inertia: str, *args: str) -> tuple[str, str, str]:
    """`inertia ARGS` with stderr on a terminal (a pty) and stdout in a file; its stdout,
    what the terminal showed, and the stderr of the same run with no terminal."""
    leader, follower = pty.openpty()
    # stdout to a file, not a pipe, which would fill while the terminal is read
    with tempfile.TemporaryFile() as output:
        process = subprocess.Popen(
            [inertia, *args], stdout=output, stderr=follower, stdin=subprocess.DEVNULL,
            close_fds=True,
        )  # fmt: skip
        os.close(follower)
        shown = read_terminal(leader)
        assert process.wait(timeout=120) == 0
        os.close(leader)
        output.seek(0)
        stdout = output.read().decode("utf-8")
    piped = subprocess.run([inertia, *args], capture_output=True, text=True, check=True)
    assert piped.stdout == stdout
    return stdout, shown.decode("utf-8", "replace"), piped.stderr


@pytest.mark.slow
def test_a_long_run_says_how_far_it_has_come_on_a_terminal(inertia_command: str) -> None:
    """A line on stderr, rewritten as the run goes and gone at its end, on a terminal
    only; stdout is the same either way."""
    stdout, shown, stderr = _on_a_terminal(
        inertia_command, "simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "1000",
        "--format", "json",
    )  # fmt: skip
    assert json.loads(stdout)["simulated_periods"] == 12280
    assert "simulating: 12,280 periods, the last one at " in shown
    assert stderr == ""
    stdout, shown, stderr = _on_a_terminal(
        inertia_command, "study", MOTOR, "--max-frequency", "5kHz", "--max-harmonics", "3"
    )
    assert "simulating: the two-sine search" in shown
    assert "fastest:" in stdout
    assert stderr == ""


def test_the_period_panel_ticks_whole_periods() -> None:
    """Past 20 periods, each no longer ticked, the ticks are still whole periods (they
    were 2.5, 7.5, ...)."""
    from calc import load_motor, simulate_drive
    from calc.simulation_plots import simulation_figure

    report = simulate_drive(load_motor(MOTOR), "continuous-slip-slip", kappa=2.0)
    assert report.simulation.shown_periods > 20
    panel = simulation_figure(report).axes[-1]
    assert panel.get_xlabel() == "period p"
    ticks = [t for t in panel.get_xticks() if 0.5 <= t <= report.simulation.shown_periods]
    assert len(ticks) >= 3
    assert all(float(t).is_integer() for t in ticks), ticks


def test_nulls_of_simulate_and_study_are_those_the_readme_names() -> None:
    """A pure sine on the level rod gets nowhere: no start-up, where the README showed
    numbers only; the two-sine candidate of the study derives from no mode."""
    data = json.loads(
        invoke(
            "simulate", MOTOR, "--mode", "continuous-slip-slip", "--signal", "fourier",
            "--harmonics", "1", "--format", "json",
        ).stdout
    )  # fmt: skip
    nulls = {k for k, v in data.items() if v is None}
    assert nulls == {"startup_periods", "startup_time", "closed_form", "observed_mode"}
    assert data["startup"] == {c: {"periods": None, "time": None} for c in ("paper", "exact")}
    assert (
        "`startup_periods` and `startup_time`, and those under `startup`, are `null`"
        in README_WORDS
    )
    study = json.loads(
        invoke(
            "study", MOTOR, "--max-frequency", "5kHz", "--max-harmonics", "2", "--format", "json"
        ).stdout
    )
    pure_sine, two_sine = study["candidates"][0], study["candidates"][-1]
    assert pure_sine["harmonics"] == 1
    assert {k for k, v in pure_sine.items() if v is None} == {
        "startup_periods", "startup_time", "observed_mode",
    }  # fmt: skip
    assert {k for k, v in two_sine.items() if v is None} == {"mode", "kappa", "ideal_velocity"}
    assert "`mode`, `kappa` and `ideal_velocity` are `null` for the two-sine" in README_WORDS
    assert "its `startup_periods` and `startup_time`, as in `inertia simulate`" in README_WORDS


def test_time_series_columns_are_those_the_readme_lists() -> None:
    """The README named no column of the time series."""
    text = invoke(
        "simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "2", "--samples", "4",
        "--format", "csv",
    ).stdout  # fmt: skip
    rows = list(csv.reader(io.StringIO(text)))
    start = README_WORDS.index("SI base units, the columns `time`")
    listed = re.findall(r"`([a-z_]+)`", README_WORDS[start : README_WORDS.index("|", start)])
    assert rows[0] == listed
    assert {r[1] for r in rows[1:]} == {"1", "2"}
    assert {r[-1] for r in rows[1:]} == {"0", "1"}


@pytest.mark.parametrize(("pullback", "unit", "factor"), [(2e-3, "ms", 1e-3), (20e-6, "µs", 1e-6)])
def test_a_signal_says_its_times_in_the_unit_that_reads_them(
    pullback: float, unit: str, factor: float
) -> None:
    """A 2 kg slider on a 1 mm stroke rests 49 ms between its pull-backs: said as
    'rest 4.945e4 µs' and 'pull-back in 2000 µs', it is now in ms, as T beside it."""
    from calc.study import describe_signal, signal_spec, simulate_drive

    heavy = load_motor(MOTOR).replace(slider_mass="2 kg", stroke="1 mm", contact_force="30 N")
    spec = signal_spec(heavy, "pullback", pullback_time=pullback)
    signal = simulate_drive(heavy, "discrete-stick-slip", signal=spec).signal
    text = describe_signal(signal)
    rest = signal.parameters["dwell"]
    assert 1e-3 <= rest < 1  # in ms, whatever the pull-back
    assert f"pull-back in {pullback / factor:.4g} {unit} at" in text
    assert text.endswith(f", rest {rest * 1e3:.4g} ms")


def test_a_two_sine_says_its_amplitude_in_the_unit_that_reads_it() -> None:
    """On a stroke of 0.5 m, A_1 read '1.925e5 µm'."""
    from calc.study import describe_signal, signal_spec, simulate_drive

    long = load_motor(MOTOR).replace(stroke="0.5 m")
    signal = simulate_drive(long, "discrete-slip-slip", signal=signal_spec(long, "two-sine")).signal
    amplitude = signal.parameters["amplitude"]
    assert 0.001 <= amplitude < 1
    assert f", A_1 = {amplitude * 1e3:.4g} mm, A_2/A_1 = " in describe_signal(signal)


def test_a_pullback_longer_than_a_fiftieth_of_the_period_is_kept_off_the_scale() -> None:
    """A 20 µs pull-back takes 4 % of the continuous slip-slip period: its -2.4 m/s and
    ±2.6e5 m/s² were inside the percentiles that set the scale, and the slider's 80 mm/s
    and ±113 m/s² were drawn flat along zero."""
    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "pullback", pullback_time=20e-6)
    figure = simulation_figure(simulate_drive(motor, "continuous-slip-slip", signal=spec))
    _, velocity, acceleration, _ = figure.axes
    low, high = velocity.get_ylim()
    assert -50 < low < 0
    assert 112 < high < 200  # the rod's 112 mm/s, the slider's 80
    low, high = acceleration.get_ylim()
    assert -300 < low < -113  # the slider's -113 m/s²
    assert 248 < high < 500  # a_R = 248 m/s²

    def labels(axes: Any) -> list[str]:  # the arrows are annotations without text
        return [text.get_text() for text in axes.texts if text.get_text()]

    assert labels(velocity) == ["rod to -2447 mm/s"]
    # written as in the title ("±2.61e5 m/s²"), not as -2.61e+05 beneath it
    assert labels(acceleration) == ["rod to -2.61e5 m/s²"]
    assert "±2.61e5 m/s²" in figure.get_suptitle()


@pytest.mark.parametrize(
    ("mode", "options", "labels"),
    [
        ("continuous-slip-slip", {"kappa": 1e9, "periods": 3},
         ["x [µm]", "ẋ [10³ m/s]", "ẍ [10⁹ m/s²]", "mean velocity [10³ m/s]", "t [ns]"]),
        ("continuous-slip-slip", {"signal": ("two-sine", {"frequency": 1e-6}), "periods": 3},
         ["x [µm]", "ẋ [pm/s]", "ẍ [fm/s²]", "mean velocity [pm/s]", "t [10⁶ s]"]),
    ],
)  # fmt: skip
def test_no_axis_of_the_figure_hides_a_multiplier(
    mode: str, options: dict[str, Any], labels: list[str]
) -> None:
    """Axes went to 1.2e11 m/s² and 3e9 ms, to 1e-15 m/s² and 1e-7 mm/s: matplotlib put
    "1e11" or "1e-15" at the top of the axis, away from its unit, where it is missed;
    the unit is chosen instead so that the ticks read 1-999."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    if "signal" in options:
        kind, values = options.pop("signal")
        options["signal"] = signal_spec(motor, kind, **values)
    figure = simulation_figure(simulate_drive(motor, mode, **options))
    FigureCanvasAgg(figure).draw()
    drawn = [a.get_ylabel() for a in figure.axes] + [figure.axes[2].get_xlabel()]
    assert drawn == labels
    for axes in figure.axes:
        for axis in (axes.xaxis, axes.yaxis):
            assert axis.get_offset_text().get_text() == ""
    for axes in figure.axes[:3]:  # the time panels: their largest ticks read 1-999
        for axis in (axes.xaxis, axes.yaxis):
            low, high = sorted(axis.get_view_interval())
            largest = max(abs(t) for t in axis.get_majorticklocs() if low <= t <= high)
            assert 1 <= largest < 1000, (axes.get_ylabel(), largest)


def test_the_legends_cover_no_curve() -> None:
    """The period panel's legend sat in its lower right corner, over the converged
    periods of a start-up from above (a two-sine signal in discrete stick-slip) and over
    v̄∞; the first panel's in its upper left, over the rod's first peak. Both are above
    their panels now, outside them."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "two-sine")
    figure = simulation_figure(simulate_drive(motor, "discrete-stick-slip", signal=spec))
    renderer = FigureCanvasAgg(figure).get_renderer()
    figure.draw(renderer)
    legends = [(axes, axes.get_legend()) for axes in figure.axes if axes.get_legend()]
    assert [figure.axes.index(axes) for axes, _ in legends] == [0, 3]
    for axes, legend in legends:
        box, frame = legend.get_window_extent(renderer), axes.get_window_extent(renderer)
        assert box.y0 >= frame.y1 - 0.5, (box, frame)
        assert figure.bbox.contains(box.x0, box.y0)
        assert figure.bbox.contains(box.x1, box.y1)


def test_a_start_up_is_legible_among_many_periods() -> None:
    """With 100 000 periods shown the start-up of 6 periods took the leftmost 0.006 % of
    the period panel; past 200 periods its axis is logarithmic."""
    from calc.simulation_plots import simulation_figure
    from calc.study import simulate_drive

    report = simulate_drive(load_motor(MOTOR), "continuous-slip-slip", kappa=2.0, periods=300)
    panel = simulation_figure(report).axes[-1]
    assert panel.get_xscale() == "log"
    assert panel.get_xlabel() == "period p (logarithmic)"
    to_fraction = panel.transData + panel.transAxes.inverted()
    at = to_fraction.transform((report.simulation.startup_periods(), 0.0))[0]
    assert 0.2 < at < 0.5
    few = simulation_figure(simulate_drive(load_motor(MOTOR), "continuous-slip-slip", periods=200))
    assert few.axes[-1].get_xscale() == "linear"


@pytest.mark.parametrize(
    ("mode", "options"),
    [
        ("discrete-slip-slip", {"signal": "two-sine"}),  # from above, p_q = 1
        ("discrete-stick-slip", {"signal": "two-sine"}),  # from above, p_q = 1, 3 periods
        ("continuous-stick-slip", {"signal": "two-sine"}),  # from below, p_q = 2
        ("discrete-slip-slip", {"harmonics": 5}),
        ("continuous-slip-slip", {"kappa": 2.0}),  # 30 periods and more
        ("continuous-slip-slip", {"kappa": 2.0, "periods": 300}),  # logarithmic
        ("continuous-slip-slip", {"kappa": 2.0, "periods": 6}),  # p_q = 6, the last shown
        ("discrete-stick-slip", {}),  # ideal: every period the same
    ],
)
def test_the_start_up_label_covers_no_marker(mode: str, options: dict[str, Any]) -> None:
    """The label of p_q was put on the side of the panel away from v̄∞; where p_q = 1 in a
    start-up from above, that is where the first period's marker is, and the label
    covered it, and the line from it to the next. Drawn, its box now keeps clear of every
    marker (its disc of ms/2), of the lines joining them and of the horizontal lines, and
    stays inside the panel."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    if "signal" in options:
        options["signal"] = signal_spec(motor, options.pop("signal"))
    elif "harmonics" in options:
        options["signal"] = signal_spec(motor, "fourier", harmonics=options.pop("harmonics"))
    figure = simulation_figure(simulate_drive(motor, mode, **options))
    renderer = FigureCanvasAgg(figure).get_renderer()
    figure.draw(renderer)
    panel = figure.axes[-1]
    (label,) = [t for t in panel.texts if t.get_text().startswith("p_0.99 = ")]
    box, frame = label.get_window_extent(renderer), panel.get_window_extent(renderer)
    assert frame.x0 <= box.x0 <= box.x1 <= frame.x1
    assert frame.y0 <= box.y0 <= box.y1 <= frame.y1
    for line in panel.lines:
        if line.get_marker() in ("None", None, ""):  # v̄∞, q·v̄∞ and the like; p_q's own
            y0, y1 = panel.transData.transform(np.column_stack([[1.0, 1.0], line.get_ydata()]))
            assert not (box.y0 < y0[1] == y1[1] < box.y1), (line.get_label(), box)
            continue
        radius = line.get_markersize() / 2 * figure.dpi / 72
        points = panel.transData.transform(line.get_xydata())
        for x, y in points:
            nearest_x, nearest_y = min(max(x, box.x0), box.x1), min(max(y, box.y0), box.y1)
            assert (x - nearest_x) ** 2 + (y - nearest_y) ** 2 > radius**2, (x, y, box)
        across = np.linspace(box.x0, box.x1, 50)  # the joining line, where it runs under it
        drawn = (across >= points[0, 0]) & (across <= points[-1, 0])
        heights = np.interp(across[drawn], points[:, 0], points[:, 1])
        assert not ((heights > box.y0) & (heights < box.y1)).any(), (line.get_label(), box)


def test_the_start_up_label_is_placed_beside_a_series_with_no_finite_value() -> None:
    """A series of mean velocities none of which is finite draws no line to keep clear of;
    np.interp, given no points to join, raised ValueError and no plot was written."""
    from matplotlib.figure import Figure

    from calc.simulation_plots import _startup_label

    axes = Figure().add_subplot()
    exact, paper = np.array([1.0, 2.0, 2.0]), np.full(3, np.nan)
    axes.plot([1, 2, 3], exact, "o-")
    _startup_label(axes, 2, "p_0.99 = 2", (exact, paper), [2.0, 1.98])
    assert [t.get_text() for t in axes.texts] == ["p_0.99 = 2"]


def test_the_start_up_label_takes_an_empty_edge_before_a_gap() -> None:
    """In discrete stick-slip under five harmonics the label squeezed between two lines
    near v̄∞, while the panel's other edge was empty; it goes there now."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "fourier", harmonics=5)
    figure = simulation_figure(simulate_drive(motor, "discrete-stick-slip", signal=spec))
    renderer = FigureCanvasAgg(figure).get_renderer()
    figure.draw(renderer)
    panel = figure.axes[-1]
    (label,) = [t for t in panel.texts if t.get_text().startswith("p_0.99 = ")]
    box, frame = label.get_window_extent(renderer), panel.get_window_extent(renderer)
    low, high = (box.y0 - frame.y0) / frame.height, (box.y1 - frame.y0) / frame.height
    assert low < 0.1 or high > 0.9, (low, high)


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs a /proc file system")
@pytest.mark.parametrize("command", [["simulate", "--mode", "discrete-slip-slip"],
                                     ["study", "--max-frequency", "5kHz"]])  # fmt: skip
def test_a_folder_that_takes_no_file_is_refused_before_the_run(
    command: list[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """/proc exists and, for root, every permission says it may be written; the plot
    failed only after the whole run. Now it fails before anything is run."""
    from calc import study

    def never(*args: object, **kwargs: object) -> None:
        raise AssertionError("ran before the plot was checked")

    monkeypatch.setattr(study, "simulate_drive", never)
    monkeypatch.setattr(study, "study", never)
    result = invoke(command[0], MOTOR, *command[1:], "--plot", "/proc/figure.svg")
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == (
        f"inertia {command[0]}: --plot: cannot write '/proc/figure.svg': "
        "No such file or directory\n"
    )


@pytest.mark.parametrize("mode", ["continuous-slip-slip", "continuous-stick-slip"])
def test_the_arrows_of_the_last_pullback_are_drawn_whole(mode: str) -> None:
    """The pull-back that ends the last period drawn sat on the axes' right edge, and its
    arrows were cut in half there."""
    from calc.simulation_plots import simulation_figure
    from calc.study import simulate_drive

    figure = simulation_figure(simulate_drive(load_motor(MOTOR), mode))
    top = figure.axes[0]
    low, high = top.get_xlim()
    arrows = [a.xy[0] for ax in figure.axes[:3] for a in ax.texts if a.get_text() == ""]
    assert arrows
    assert max(arrows) < high - 0.01 * (high - low)  # a head spans about 0.4 % either side
    assert low == 0.0


@pytest.mark.parametrize(
    "command",
    [
        ["simulate", MOTOR, "--mode", "continuous-slip-slip"],
        ["study", MOTOR, "--max-frequency", "5kHz"],
    ],
)
def test_a_plot_in_a_folder_the_system_refuses_is_said_so(
    tmp_path: Path, command: list[str]
) -> None:
    """Path.is_dir() raises for ENAMETOOLONG (and EACCES), not only returns False."""
    plot = tmp_path / ("x" * 300) / "plot.svg"
    result = invoke(*command, "--plot", str(plot))
    assert result.exit_code == 2, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert result.stderr.startswith("inertia ")
    assert "--plot: cannot write" in result.stderr
    assert "File name too long" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_a_start_up_beyond_the_periods_simulated_is_said_so() -> None:
    """At kappa = 1e9 table 2 gives p_0.99 = 2532843603, far beyond the 100000 periods
    simulated: the table showed '-', as it does for what it does not give at all."""
    rows = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "1e9").stdout
    assert "p_0.99 (paper)                      > 100000             2532843603" in rows
    assert "p_0.99 (exact)                      > 100000                      -" in rows
    assert "T·p_0.99 [µs] (paper)              > 2008.15               50863241" in rows
    assert "T = 0.0200815 µs" in rows  # and 100000 of them are 2008.15 µs
    still = invoke("simulate", MOTOR, "--mode", "continuous-slip-slip", "--signal", "fourier",
                   "--harmonics", "1").stdout  # fmt: skip
    assert "p_0.99 (paper)                              -" in still  # no headway: no p_q


def test_a_slider_sliding_backwards_all_period_is_continuous() -> None:
    """A sine on the vertical lift: the slider slides down all period, never stopping or
    turning (v_max < 0), so its motion is continuous slip-slip, backwards; it was said
    to be discrete slip-slip, which judged the stops against the positive direction."""
    args = ("simulate", str(MOTORS / "vertical-lift.yaml"), "--mode", "continuous-slip-slip",
            "--signal", "fourier", "--harmonics", "1", "--format", "json")  # fmt: skip
    data = json.loads(invoke(*args).stdout)
    assert data["velocity"] < 0.0
    assert data["steady"]["v_max"] < 0.0
    assert data["steady"]["stick_fraction"] == 0.0
    assert data["observed_mode"] == "continuous-slip-slip"


def test_the_period_panel_draws_the_threshold_of_the_paper_criterion() -> None:
    """Criterion (60) compares (v_max + v_min)/2 with q times its own steady value, which
    for a real signal is not v̄∞: under a two-sine in discrete stick-slip the squares
    settle at 10.35 mm/s, below the 0.99·v̄∞ line drawn (10.60), while p_0.99 = 1 said
    they had all reached the threshold. The threshold used is drawn where it differs."""
    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    report = simulate_drive(motor, "discrete-stick-slip", signal=signal_spec(motor, "two-sine"))
    steady = report.simulation.steady
    assert steady.paper_mean < report.q * steady.velocity
    panel = simulation_figure(report).axes[-1]
    labels = panel.get_legend_handles_labels()[1]
    assert "0.99·(v_max + v_min)/2 steady" in labels
    line = panel.get_lines()[labels.index("0.99·(v_max + v_min)/2 steady")]
    assert line.get_ydata()[0] == pytest.approx(0.99 * steady.paper_mean * 1e3)
    # the ideal signals' (v_max + v_min)/2 settles at v̄∞: one threshold, as before
    ideal = simulation_figure(simulate_drive(motor, "continuous-slip-slip")).axes[-1]
    assert len(ideal.get_legend_handles_labels()[1]) == 4
    exact = simulate_drive(motor, "discrete-stick-slip", signal=signal_spec(motor, "two-sine"),
                           startup_criterion="exact")  # fmt: skip
    assert len(simulation_figure(exact).axes[-1].get_legend_handles_labels()[1]) == 4


def test_the_period_panel_of_a_slider_that_gets_nowhere_draws_no_threshold() -> None:
    """A two-sine at 1 µHz moves the slider nowhere (v̄∞ = 0, no p_q): the panel drew the
    threshold 0.99·(v_max + v_min)/2 of a start-up there is none of, at -26 pm/s, and
    0.99·v̄∞ on top of v̄∞."""
    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "two-sine", frequency=1e-6)
    report = simulate_drive(motor, "continuous-slip-slip", signal=spec)
    assert not report.simulation.moves
    assert report.simulation.steady.paper_mean < 0.0
    labels = simulation_figure(report).axes[-1].get_legend_handles_labels()[1]
    assert labels == ["v̄_p = displacement / T", "(v_max + v_min)/2", "v̄∞"]


def test_a_two_sine_of_its_own_frequency_says_no_kappa() -> None:
    """κ sets a two-sine's period only where it has no frequency of its own: with
    --frequency 2kHz the header and the plot's title said 'κ = 2' (and at --kappa 1e7 that
    rounding grows with it), though any κ gives the same motion. Its JSON said
    '"kappa": 2.0' (now null, as the study's two-sine), and a --kappa given with it was
    taken and had no effect (now refused)."""
    from calc.simulation_plots import simulation_figure
    from calc.study import signal_spec, simulate_drive

    own = invoke("simulate", MOTOR, *TWO_SINE, "--frequency", "2kHz").stdout.splitlines()
    assert own[1].startswith("continuous slip-slip, positive direction; two-sine signal")
    assert "κ" not in "\n".join(own)
    assert (
        json.loads(
            invoke("simulate", MOTOR, *TWO_SINE, "--frequency", "2kHz", "--format", "json").stdout
        )["kappa"]
        is None
    )
    derived = invoke("simulate", MOTOR, *TWO_SINE).stdout.splitlines()
    assert derived[1].startswith("continuous slip-slip, κ = 2, positive direction; two-sine")
    assert (
        json.loads(invoke("simulate", MOTOR, *TWO_SINE, "--format", "json").stdout)["kappa"] == 2.0
    )
    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "two-sine", frequency=2000.0)
    title = simulation_figure(simulate_drive(motor, "continuous-slip-slip", signal=spec))
    assert title.get_suptitle().startswith(
        "Hunstig 2013 test motor: continuous slip-slip, positive direction\ntwo-sine signal"
    )


def _without_a_home(tmp_path: Path) -> dict[str, str]:
    """The environment of a home that cannot be written (a file is in its place), with a
    temporary folder of the test's own."""
    (tmp_path / "home").write_text("a file where the home would be\n", encoding="utf-8")
    (tmp_path / "tmp").mkdir()
    return {
        **{k: v for k, v in os.environ.items() if not k.startswith(("MPL", "XDG_"))},
        "HOME": str(tmp_path / "home"),
        "TMPDIR": str(tmp_path / "tmp"),
    }


def test_a_figure_without_a_folder_for_matplotlib_is_drawn_quietly_and_none_is_left(
    inertia_command: str, tmp_path: Path
) -> None:
    """--plot where the home cannot be written: matplotlib said so in two lines of
    warnings, where a temporary folder could be made; now it is quiet, its folder removed
    at the end. (study takes the same folder, in the --plot check both commands share.)"""
    env = _without_a_home(tmp_path)
    figure = tmp_path / "figure.svg"
    done = subprocess.run(
        [inertia_command, "simulate", MOTOR, "--mode", "continuous-slip-slip",
         "--plot", str(figure)],
        capture_output=True, text=True, check=False, env=env,
    )  # fmt: skip
    assert (done.returncode, done.stderr) == (0, "")
    assert figure.is_file()
    assert list((tmp_path / "tmp").iterdir()) == []


@pytest.mark.parametrize("command", ["simulate", "study"])
def test_a_figure_matplotlib_could_not_start_for_is_one_line_before_the_run(
    tmp_path: Path, command: str
) -> None:
    """Where no temporary folder can be made either, matplotlib failed on import with a
    traceback; now that is one line naming what to set, with nothing written, and it is
    said with the other --plot checks, before the motor is read and the run begun (a
    study's search took seconds first, and a motor file that is not there was said
    first, so that the user met the second error only after mending the first)."""
    env = _without_a_home(tmp_path)
    figure = tmp_path / "figure.svg"
    done = subprocess.run(
        [sys.executable, "-c",
         "import sys, tempfile; tempfile.tempdir = sys.argv.pop(1); "
         "from calc.__main__ import main; main()",
         str(tmp_path / "missing"), command, str(tmp_path / "no-motor.yaml"),
         *(["--mode", "continuous-slip-slip"] if command == "simulate" else []),
         "--plot", str(figure)],
        capture_output=True, text=True, check=False, env=env,
    )  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr.startswith(f"inertia {command}: MPLCONFIGDIR: is not set, and ")
    assert done.stderr.count("\n") == 1
    assert not figure.exists()


@pytest.mark.parametrize("command", ["simulate", "study"])
def test_a_matplotlib_folder_that_cannot_be_written_is_one_line_before_the_run(
    inertia_command: str, tmp_path: Path, command: str
) -> None:
    """MPLCONFIGDIR set to a file: matplotlib warned in two lines and drew with a
    temporary folder it left behind; now one line says what to set, before the motor is
    read (one that is not there is not said first) and the run begun."""
    (tmp_path / "file").write_text("not a folder\n", encoding="utf-8")
    figure = tmp_path / "figure.svg"
    done = subprocess.run(
        [inertia_command, command, str(tmp_path / "no-motor.yaml"),
         *(["--mode", "continuous-slip-slip"] if command == "simulate" else []),
         "--plot", str(figure)],
        capture_output=True, text=True, check=False,
        env={**os.environ, "MPLCONFIGDIR": str(tmp_path / "file")},
    )  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"inertia {command}: MPLCONFIGDIR: '{tmp_path / 'file'}' cannot be written: it is "
        "not a folder; matplotlib, which draws the figures, keeps its settings and font list "
        "there; set MPLCONFIGDIR to a folder that can be written, or unset it\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_a_figure_is_the_same_bytes_in_every_run_whatever_a_matplotlibrc_says(
    inertia_command: str, tmp_path: Path
) -> None:
    """--plot drew in the settings of the user's matplotlibrc: `text.usetex: True` (a
    paper writer's) made it fail with a traceback where LaTeX is not installed, and a
    dark axes.facecolor hid the black lines; and an SVG's ids were new in every run. Now
    the figure drawn with such a file is the same bytes as one drawn without it, in
    another run. (study draws through the same function, simulate._save.) An MPLBACKEND
    matplotlib does not know, which failed it on import, is not read: no window is
    drawn."""
    settings = tmp_path / "settings"
    settings.mkdir()
    (settings / "matplotlibrc").write_text(
        "text.usetex: True\naxes.facecolor: black\nlines.linewidth: 5\nfont.family: serif\n",
        encoding="utf-8",
    )
    figures = []
    theirs = {"MPLCONFIGDIR": str(settings), "MPLBACKEND": "no-such-backend"}
    for name, env in (("theirs", theirs), ("plain", {})):
        figure = tmp_path / f"{name}.svg"
        done = subprocess.run(
            [inertia_command, "simulate", MOTOR, "--mode", "continuous-slip-slip",
             "--plot", str(figure)],
            capture_output=True, text=True, check=False, env={**os.environ, **env},
        )  # fmt: skip
        assert (done.returncode, done.stderr) == (0, "")
        figures.append(figure.read_bytes())
    assert figures[0] == figures[1]


def test_a_matplotlibrc_matplotlib_cannot_read_is_one_line_before_the_run(
    inertia_command: str, tmp_path: Path
) -> None:
    """A matplotlibrc in the working folder with a comment in Latin-1 ('# café'):
    matplotlib stopped on it with a traceback as it was imported, after the run (exit
    code 1), though the figures do not use its settings. Now one line says where, before
    the motor is read, and nothing is written."""
    (tmp_path / "matplotlibrc").write_bytes(b"lines.linewidth: 2\n# caf\xe9\n")
    done = subprocess.run(
        [inertia_command, "simulate", str(tmp_path / "no-motor.yaml"), "--mode",
         "continuous-slip-slip", "--plot", "figure.svg"],
        capture_output=True, text=True, check=False, cwd=tmp_path,
    )  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        "matplotlibrc:2:6: matplotlib, which draws the figures, cannot read its settings "
        "here: byte 0xe9 is not UTF-8 (it is 'é' in Latin-1 and Windows-1252, which the "
        "file may be saved in); save the file as UTF-8\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["matplotlibrc"]


def test_the_matplotlibrc_found_is_the_one_matplotlib_reads(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """files._matplotlibrc looks where matplotlib's matplotlib_fname does, in its order:
    the working folder's, then $MATPLOTLIBRC as a file or a folder holding one, then the
    folder of settings (here the test process's, which has none), else none of the
    user's (matplotlib's own)."""
    import itertools

    import matplotlib

    from calc.files import _matplotlibrc

    monkeypatch.setenv("MPLCONFIGDIR", matplotlib.get_configdir())  # as matplotlib took it
    assert not os.path.exists(os.path.join(matplotlib.get_configdir(), "matplotlibrc"))
    for here, given in itertools.product((False, True), ("", "file", "folder", "empty")):
        case = tmp_path / f"{here}-{given}"
        (case / "folder").mkdir(parents=True)
        (case / "empty").mkdir()
        for place in [case / "file", case / "folder" / "matplotlibrc"] + here * [
            case / "matplotlibrc"
        ]:
            place.write_text("lines.linewidth: 2\n", encoding="utf-8")
        monkeypatch.chdir(case)
        if given:
            monkeypatch.setenv("MATPLOTLIBRC", str(case / given))
        else:
            monkeypatch.delenv("MATPLOTLIBRC", raising=False)
        theirs = matplotlib.matplotlib_fname()
        ours = _matplotlibrc()
        expected = (
            None if theirs == str(Path(matplotlib.get_data_path(), "matplotlibrc")) else theirs
        )
        assert ours == expected, (here, given)
        assert (ours is None) == (not here and given in {"", "empty"}), (here, given)


def test_a_matplotlibrc_matplotlib_would_wait_on_or_not_open_is_refused(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A pipe as the matplotlibrc: matplotlib waited on it for ever as it was imported;
    a socket it cannot open, and stopped with a traceback. Each is one line now."""
    import socket

    from calc.files import _readable_matplotlibrc

    monkeypatch.delenv("MATPLOTLIBRC", raising=False)
    monkeypatch.chdir(tmp_path)
    os.mkfifo("matplotlibrc")
    with pytest.raises(InputError) as raised:
        _readable_matplotlibrc()  # returns at once: the pipe is not opened
    assert str(raised.value) == (
        "matplotlibrc: matplotlib, which draws the figures, cannot read its settings here: "
        "it is a pipe, read as it starts; move it away"
    )
    os.remove("matplotlibrc")
    with socket.socket(socket.AF_UNIX) as listening:
        listening.bind("matplotlibrc")  # relative: a socket's path is short
        with pytest.raises(InputError) as raised:
            _readable_matplotlibrc()
    assert str(raised.value) == (
        "matplotlibrc: matplotlib, which draws the figures, cannot read its settings here: "
        "No such device or address; move it away or make it readable"
    )


def test_matplotlibs_warnings_of_a_matplotlibrc_go_unsaid_by_the_command_alone(
    tmp_path: Path,
) -> None:
    """A matplotlibrc with a bad value, a key matplotlib does not know and one written
    twice: matplotlib warns of each line as it is imported, in each process of a batch,
    though the command's figures do not use the file. The command leaves them unsaid; a
    script's own figures use the file, so for it the warnings stand."""
    (tmp_path / "matplotlibrc").write_text(
        "lines.linewidth: wide\nno.such.key: 1\naxes.grid: True\naxes.grid: False\n",
        encoding="utf-8",
    )
    said = []
    for command in ("", "unsaid_matplotlibrc(); "):
        done = subprocess.run(
            [sys.executable, "-c",
             f"from calc.files import matplotlib_folder, unsaid_matplotlibrc; {command}"
             "matplotlib_folder(); import matplotlib"],
            capture_output=True, text=True, check=True, cwd=tmp_path,
        )  # fmt: skip
        said.append(done.stderr)
    assert "Bad value in file 'matplotlibrc', line 1" in said[0]
    assert "Bad key no.such.key in file matplotlibrc, line 2" in said[0]
    assert "Duplicate key in file 'matplotlibrc', line 4" in said[0]
    assert said[1] == ""


def test_a_kappa_that_would_not_change_a_two_sine_of_its_own_frequency_is_refused(
    tmp_path: Path,
) -> None:
    """--kappa 1e7 with --frequency 2kHz was taken and changed nothing; refused now,
    naming where the frequency was given, as in the Python API."""
    from calc.study import signal_spec, simulate_drive

    given = invoke("simulate", MOTOR, *TWO_SINE, "--frequency", "2kHz", "--kappa", "1e7")
    assert (given.exit_code, given.stdout) == (2, "")
    assert given.stderr == (
        "inertia simulate: --kappa: has no effect on a two-sine signal with a frequency of "
        "its own (--frequency); leave it out, or leave out the frequency to have kappa set "
        "the period\n"
    )
    text = (
        Path(MOTOR)
        .read_text()
        .replace("drive:\n", "drive:\n  signal: {type: two-sine, frequency: 2 kHz}\n", 1)
    )
    line = text.splitlines().index("  signal: {type: two-sine, frequency: 2 kHz}") + 1
    (tmp_path / "m.yaml").write_text(text)
    written = invoke("simulate", str(tmp_path / "m.yaml"), "--mode", "continuous-slip-slip",
                     "--kappa", "3")  # fmt: skip
    assert written.exit_code == 2
    assert f"(drive.signal.frequency at line {line});" in written.stderr
    # without --kappa the file's frequency is simulated
    assert invoke("simulate", str(tmp_path / "m.yaml"), "--mode", "continuous-slip-slip")\
        .exit_code == 0  # fmt: skip
    motor = load_motor(MOTOR)
    spec = signal_spec(motor, "two-sine", frequency=2000.0)
    with pytest.raises(InputError, match=r"^kappa: has no effect .* \(--frequency\);"):
        simulate_drive(motor, "continuous-slip-slip", kappa=3.0, signal=spec)
    assert simulate_drive(motor, "continuous-slip-slip", signal=spec).to_dict()["kappa"] is None


def test_characters_its_font_lacks_are_said_in_one_line(
    inertia_command: str, tmp_path: Path
) -> None:
    """--plot of a motor named in characters DejaVu Sans lacks (a name in Chinese; here
    of the private use area, which no font has): matplotlib warned twice per character
    and figure, two lines each with a line of the tool's source; now one line names them,
    once the figure is written, and the command ends as it would (0)."""
    from test_datasheet_batch import NO_GLYPHS

    text = PAPER_MOTOR.read_text(encoding="utf-8")
    named = re.sub(r"(?m)^name: .*$", f'name: "Motor {NO_GLYPHS}"', text, count=1)
    motor = tmp_path / "boxed.yaml"
    motor.write_text(named, encoding="utf-8")
    figure = tmp_path / "figure.png"
    done = subprocess.run(
        [inertia_command, "simulate", str(motor), "--mode", "continuous-slip-slip",
         "--plot", str(figure), "--format", "json"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["motor"]["name"] == f"Motor {NO_GLYPHS}"
    assert figure.read_bytes().startswith(b"\x89PNG")
    assert done.stderr == (
        f"inertia simulate: --plot: '{figure}': DejaVu Sans has no '{NO_GLYPHS}' (U+F0041, "
        "U+F0042), nor has any other installed font that matplotlib draws: drawn as boxes; "
        "install a font that has them (Chinese, Japanese, Korean: Debian's fonts-noto-cjk) "
        "and draw it again\n"
    )


def _named(tmp_path: Path, name: str) -> Path:
    """The paper's motor under another name, in a file of ``tmp_path``."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    motor = tmp_path / "named.yaml"
    motor.write_text(re.sub(r"(?m)^name: .*$", f'name: "{name}"', text, count=1), "utf-8")
    return motor


def _fonts_of(pdf: Path) -> list[str]:
    """The fonts a PDF's page draws in, without the subset's prefix (ABCDEF+)."""
    from pypdf import PdfReader

    fonts = PdfReader(pdf).pages[0]["/Resources"]["/Font"].values()
    return sorted({str(font.get_object()["/BaseFont"]).split("+")[-1] for font in fonts})


@pytest.mark.parametrize("kind", ["png", "svg", "pdf"])
def test_a_name_in_chinese_is_drawn_in_an_installed_font_that_has_it(
    inertia_command: str, tmp_path: Path, kind: str
) -> None:
    """The figures named only DejaVu Sans, so a motor named in Chinese was drawn with
    boxes, and said so, even with a Chinese font installed (which the datasheet's PDF
    found); now its characters are drawn in that font, and nothing is said. (study, whose
    search takes seconds, only in the PDF, whose fonts are looked at: it draws through
    the same functions, simulate._save and fallback_fonts.add_fallback_fonts.)"""
    require_font()
    motor = _named(tmp_path, "焦点驱动")
    commands = [["simulate", "--mode", "continuous-slip-slip"]]
    if kind == "pdf":
        commands.append(["study", "--max-frequency", "5kHz", "--max-harmonics", "3"])
    for command in commands:
        figure = tmp_path / f"{command[0]}.{kind}"
        done = subprocess.run(
            [inertia_command, command[0], str(motor), *command[1:], "--plot", str(figure)],
            capture_output=True, text=True, check=False,
        )  # fmt: skip
        assert (done.returncode, done.stderr) == (0, "")
        assert figure.stat().st_size > 0
        if kind == "pdf":  # the characters' outlines, in the font that has them
            assert _fonts_of(figure) == ["DejaVuSans", "WenQuanYiMicroHei"]


def test_what_no_installed_font_has_is_said_with_the_fonts_tried(
    inertia_command: str, tmp_path: Path
) -> None:
    """A name of Chinese and a character no font has (of the private use area): the
    Chinese is drawn in the installed font that has it, and the line about the box
    names both fonts the character was looked for in."""
    require_font()
    motor = _named(tmp_path, "焦点 \U000f0041")
    figure = tmp_path / "figure.png"
    done = subprocess.run(
        [inertia_command, "simulate", str(motor), "--mode", "continuous-slip-slip",
         "--plot", str(figure)],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0
    assert done.stderr == (
        f"inertia simulate: --plot: '{figure}': DejaVu Sans and WenQuanYi Micro Hei have no "
        "'\U000f0041' (U+F0041), nor has any other installed font that matplotlib draws: "
        "drawn as boxes; install a font that has them (Chinese, Japanese, Korean: Debian's "
        "fonts-noto-cjk) and draw it again\n"
    )


def test_other_warnings_of_drawing_are_not_lost() -> None:
    import warnings

    from calc.cli.simulate import _missing_glyphs

    def draw() -> list[tuple[str, str]]:
        with _missing_glyphs() as missing:
            warnings.warn("Glyph 28966 (\\N{CJK UNIFIED IDEOGRAPH-7126}) missing from font(s) "
                          "DejaVu Sans.", UserWarning, stacklevel=1)  # fmt: skip
            warnings.warn("something else", RuntimeWarning, stacklevel=1)
        return missing

    with pytest.warns(RuntimeWarning, match="something else"):
        missing = draw()
    assert missing == [("焦", "DejaVu Sans")]

    def fail() -> None:
        with _missing_glyphs():
            warnings.warn("before it failed", RuntimeWarning, stacklevel=1)
            raise OSError("disk full")

    with (
        pytest.warns(RuntimeWarning, match="before it failed"),
        pytest.raises(OSError, match="disk full"),
    ):
        fail()


def test_the_rows_of_periods_simulated_to_converge_are_told_of_samples() -> None:
    """Periods not given, the rows are of those simulated until they converged: the
    option to change is --samples, or --periods to show fewer."""
    from calc.cli.simulate import _check_rows
    from calc.errors import InputError

    with pytest.raises(InputError) as told:
        _check_rows(200, 60_000, samples_given=False, periods_given=False)
    (problem,) = told.value.problems
    assert (problem.field, problem.message) == (
        "--samples",
        "200 samples per period (the default) for 60000 periods (those simulated to converge) "
        "is more than 10,000,000 rows of CSV (about 1 GB); give fewer --samples or --periods",
    )
    _check_rows(200, 50_000, samples_given=False, periods_given=False)  # 10^7 rows: taken
