"""`inertia size`: the JSON contract, the table, one-line errors, the installed command."""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path
from typing import Any

import pytest
from conftest import MOTORS, PAPER_MOTOR
from typer.testing import CliRunner

from calc.cli import app
from calc.evaluation import evaluate
from calc.modes import Mode, plain_exponent
from calc.motorfile import load_motor, parse_motor
from calc.templating import significant

MOTOR = str(PAPER_MOTOR)
runner = CliRunner()
CONTRACT = ["mode", "feasible", "value", "unit", "indicators", "reason"]
A0 = 0.176 * 0.986266 / 1.4e-3  # eq. (6), table 1


def invoke(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, ["size", *args])


def _json(*args: str):  # type: ignore[no-untyped-def]
    result = invoke(*args, "--format", "json")
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)


def test_table_writes_a_value_beyond_its_actuator_limit_beyond_it(tmp_path: Path) -> None:
    """Just above kappa = 1 continuous slip-slip runs at 1574.7236 Hz; against a
    max_frequency of 1574.72 Hz the table showed 1574.72, the limit, over 'no: f, a_R'.
    It reads beyond it, as `inertia modes` writes it."""
    motor = tmp_path / "lim.yaml"
    motor.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8")
        + "actuator:\n  max_frequency: 1574.72 Hz\n  max_acceleration: 123.98772 m/s^2\n",
        encoding="utf-8",
    )
    args = (str(motor), "--target-velocity", "50mm/s", "--mode", "continuous-slip-slip")
    frequency = _json(*args)["modes"][0]["indicators"]["frequency"]
    assert frequency > 1574.72  # the case at hand: beyond the limit, and 6 digits of it
    assert f"{frequency:.6g}" == "1574.72"
    table = invoke(*args).stdout
    assert "\n f [Hz]             1574.724\n" in table, table
    assert "\n within limits    no: f, a_R\n" in table


def test_table_of_an_actuator_section_that_sets_no_limit(tmp_path: Path) -> None:
    """``actuator: {}`` sets no limit, as `inertia check` says of it; the table had a row
    'within limits' of 'yes' in every mode. A limit of the frequency alone keeps it."""
    motor = tmp_path / "m.yaml"
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    motor.write_text(text + "actuator: {}\n", encoding="utf-8")
    table = invoke(str(motor), "--target-velocity", "50 mm/s").stdout
    assert "within limits" not in table, table
    motor.write_text(text + "actuator:\n  max_frequency: 5 kHz\n", encoding="utf-8")
    assert "within limits" in invoke(str(motor), "--target-velocity", "50 mm/s").stdout


def test_json_contract() -> None:
    data = _json(MOTOR, "--target-velocity", "50 mm/s")
    assert {"motor", "targets", "vary", "modes"} <= set(data)
    assert data["motor"] == {"name": "Hunstig 2013 test motor", "file": MOTOR}
    assert data["targets"] == {"velocity": 0.05, "startup_time": None, "smoothness": None}
    assert data["vary"] == "kappa"
    assert [entry["mode"] for entry in data["modes"]] == [m.value for m in Mode]
    for entry in data["modes"]:
        assert list(entry)[: len(CONTRACT)] == CONTRACT
        assert entry["unit"] == ""
    stepping, carried, sliding = data["modes"][0], data["modes"][1], data["modes"][3]
    assert (stepping["feasible"], stepping["value"], stepping["indicators"]) == (False, None, None)
    assert stepping["reason"] == (
        "discrete stick-slip velocity is limited to 39.4 mm/s at kappa = 1 (eq. 20); "
        "no kappa <= 1 reaches 50 mm/s"
    )
    assert stepping["unreachable"] == ["velocity"]
    assert stepping["max_velocity"]["at"] == 1.0
    assert carried["feasible"]
    assert carried["reason"] is None
    assert carried["attained"]
    core = evaluate(load_motor(MOTOR), stick_slip_kappa=carried["value"]).mode(
        Mode(carried["mode"])
    )
    assert carried["indicators"] == json.loads(json.dumps(core.to_dict()))
    assert carried["indicators"]["velocity"] == pytest.approx(0.05, rel=1e-12)
    # continuous slip-slip meets 50 mm/s over the whole range kappa > 1
    assert (sliding["value"], sliding["attained"]) == (1.0, False)
    assert sliding["ranges"] == [
        {"low": 1.0, "high": None, "low_included": False, "high_included": False}
    ]
    assert sliding["evaluated_at"] == pytest.approx(1 + 1e-9, rel=1e-15)
    assert sliding["max_velocity"] == {"value": None, "at": None, "attained": False}
    assert set(sliding["figures"]) == {
        "frequency", "peak_rod_velocity", "actuator_force", "actuator_force_min",
    }  # fmt: skip
    assert sliding["limits"] is None
    assert "continuous slip-slip velocity is not" in data["conclusion"]


def test_table_for_the_bundled_motor() -> None:
    result = invoke(MOTOR, "--target-velocity", "50 mm/s")
    assert result.exit_code == 0
    out = result.stdout
    # 80 columns, but for the first line, which names the file by its path
    assert max(len(line) for line in out.splitlines()[1:]) <= 80
    assert out.startswith("Hunstig 2013 test motor")
    flat = " ".join(out.split())
    assert (
        "discrete stick-slip velocity is limited to 39.4 mm/s at kappa = 1 (eq. 20); "
        "no kappa <= 1 reaches 50 mm/s." in flat
    )
    assert "continuous stick-slip: least kappa: 0.7612; the targets hold for" in flat
    assert "Stick-slip velocity is limited in principle" in flat
    rows = {line[:18].strip(): line[18:].split() for line in out.splitlines()}
    assert rows["κ"] == ["—", "0.761189", "—", ">", "1"]
    assert rows["v̄∞ [mm/s]"] == ["—", "50.0000", "—", "57.2627"]


def test_other_parameters() -> None:
    data = _json(MOTOR, "--target-velocity", "50 mm/s", "--vary", "stroke", "--stick-kappa", "0.5")
    assert data["vary"] == "stroke"
    stepping = data["modes"][0]
    assert stepping["unit"] == "m"
    # eq. (20): v̄∞ = sqrt(x a_R / 2) at kappa = 0.5
    assert stepping["value"] == pytest.approx(2 * 0.05**2 / (0.5 * A0), rel=1e-12)
    assert stepping["indicators"]["kappa"] == 0.5
    mass = _json(MOTOR, "--target-velocity", "50 mm/s", "--vary", "slider_mass")
    assert all(entry["unit"] == "kg" and entry["feasible"] for entry in mass["modes"])
    table = invoke(MOTOR, "--target-velocity", "50 mm/s", "--vary", "contact_force").stdout
    assert "sizing contact force for v̄∞ ≥ 50 mm/s at κ = 1 (stick-slip), 2 (slip-slip)" in table
    assert "F_M [N]" in table
    # one mode sized: the kappa of its family only, not that of the other, unused
    for mode, at in (
        ("continuous-slip-slip", "2 (slip-slip)"),
        ("discrete-stick-slip", "1 (stick-slip)"),
    ):
        table = invoke(
            MOTOR, "--target-velocity", "50 mm/s", "--vary", "stroke", "--mode", mode
        ).stdout
        assert table.splitlines()[1] == f"sizing stroke for v̄∞ ≥ 50 mm/s at κ = {at}"


def test_mode_direction_and_startup_options() -> None:
    data = _json(
        MOTOR, "--target-velocity", "0.1 m/s", "--max-startup-time", "2ms",
        "--mode", "continuous-slip-slip", "--direction", "negative", "--q", "0.9",
        "--startup-criterion", "exact",
    )  # fmt: skip
    assert [entry["mode"] for entry in data["modes"]] == ["continuous-slip-slip"]
    assert (data["direction"], data["q"], data["startup_criterion"]) == ("negative", 0.9, "exact")
    assert data["targets"]["startup_time"] == 0.002
    (entry,) = data["modes"]
    assert entry["feasible"] is False
    assert entry["unreachable"] == []
    assert entry["reason"].startswith("no kappa > 1 meets all targets at once: v̄∞ >= 0.1 m/s")


def test_actuator_limits(tmp_path: Path) -> None:
    motor = tmp_path / "limited.yaml"
    motor.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8")
        + "actuator:\n  max_frequency: 5 kHz\n  max_acceleration: 3000 m/s^2\n",
        encoding="utf-8",
    )
    data = _json(str(motor), "--target-velocity", "100 mm/s")
    sliding = data["modes"][3]["limits"]
    assert sliding["max_frequency"] == 5000.0
    assert sliding["max_acceleration"] == 3000.0
    # the fastest within 5 kHz: T = sqrt(2 x / a_R) = 0.2 ms, eq. (46)
    assert sliding["fastest"]["kappa"] == pytest.approx(2 * 25e-6 * 5e3**2 / A0, rel=1e-12)
    assert sliding["fastest"]["frequency"] == pytest.approx(5e3, rel=1e-12)
    assert sliding["targets_fit"]
    assert sliding["attained"]
    assert sliding["within_limits"] == {"frequency": True, "acceleration": True}
    stepping = data["modes"][0]["limits"]
    assert stepping["targets_fit"] is False
    assert stepping["within_limits"] is None
    slow = _json(str(motor), "--target-velocity", "140 mm/s")["modes"][3]
    assert slow["feasible"]
    assert slow["limits"]["within_limits"]["frequency"] is False
    assert slow["limits"]["targets_fit"] is False
    assert "f <= 5 kHz needs 1 < kappa <= 10.08" in slow["limits"]["reason"]
    table = invoke(str(motor), "--target-velocity", "140 mm/s").stdout
    assert "within limits" in table
    assert "no: f" in table
    assert "actuator limits (max_frequency 5 kHz, max_acceleration 3000 m/s^2)" in table
    rows = {line[:18].strip(): line[18:].split() for line in table.splitlines()}
    assert rows["within limits"] == ["—", "—", "—", "no:", "f"]
    fits = invoke(str(motor), "--target-velocity", "100 mm/s").stdout
    assert " ".join(fits.split()).count("the targets fit, from kappa = 5.506") == 1


def test_where_the_targets_fit_within_the_limits(tmp_path: Path) -> None:
    """The limits end the range where the targets hold (at 5 kHz, kappa = 10.08): the
    answer said only 'the targets fit, from kappa = 5.506', and a designer who took
    kappa = 20 from 'the targets hold for kappa >= 5.506' above it failed the check."""
    motor = tmp_path / "limited.yaml"
    motor.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8")
        + "actuator:\n  max_frequency: 5 kHz\n  max_acceleration: 3000 m/s^2\n",
        encoding="utf-8",
    )
    flat = " ".join(invoke(str(motor), "--target-velocity", "100 mm/s").stdout.split())
    assert (
        "the targets fit, from kappa = 5.506 (within the limits they hold for "
        "5.506 <= kappa <= 10.08)." in flat
    )
    sliding = _json(str(motor), "--target-velocity", "100 mm/s")["modes"][3]
    assert sliding["ranges"][0]["high"] is None  # without the limits: no end
    (fit,) = sliding["limits"]["ranges"]
    # the end is where f = 5 kHz, as the fastest kappa is: one root, found by two
    # searches, each to a few units in the last place
    assert fit["high"] == pytest.approx(sliding["limits"]["fastest"]["kappa"], rel=1e-12)
    assert fit["low"] == sliding["ranges"][0]["low"]
    requirements = {"mode": "continuous-slip-slip", "min_velocity": "100 mm/s"}
    for kappa, passes in ((10.08, True), (10.09, False), (5.506, True)):  # the ends as shown
        written = _write_motor(tmp_path / f"k{kappa}.yaml", motor, requirements=requirements,
                               **{"drive.slip_slip_kappa": kappa})  # fmt: skip
        assert _passes_check(written) is passes, kappa
    # where the limits cut nothing (continuous stick-slip: 0.7612 <= kappa <= 1, at most
    # 1.57 kHz), nothing more is said; continuous slip-slip's kappa > 1 ends at 10.08
    free = " ".join(invoke(str(motor), "--target-velocity", "50 mm/s").stdout.split())
    assert (
        "continuous stick-slip: fastest within the limits: kappa = 1, 1.57 kHz, 60.0 mm/s; "
        "the targets fit, from kappa = 0.7612. " in free
    )
    assert free.count("within the limits they hold") == 1
    assert "(within the limits they hold for 1 < kappa <= 10.08)" in free


def test_the_fastest_within_the_limits_is_shown_on_its_side_of_them(tmp_path: Path) -> None:
    """Three digits put it beyond them: '750 Hz' within a limit of 749.9 Hz, '40.0 mm/s'
    short of a target of 40 mm/s."""
    motor = tmp_path / "limited.yaml"
    motor.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8") + "actuator:\n  max_frequency: 749.9 Hz\n",
        encoding="utf-8",
    )
    flat = " ".join(invoke(str(motor), "--target-velocity", "40 mm/s").stdout.split())
    # discrete stick-slip at kappa = 1: f = 749.868 Hz, within the limit
    assert "discrete stick-slip: fastest within the limits: kappa = 1, 749.87 Hz, 39.4" in flat
    # continuous stick-slip up to the limit, found by root finding: at it, as written
    assert "continuous stick-slip: fastest within the limits: kappa = 0.2267, 749.9 Hz," in flat
    lift = " ".join(invoke(str(MOTORS / "vertical-lift.yaml"), "--target-velocity", "40 mm/s")
                    .stdout.split())  # fmt: skip
    # 39.9574 mm/s at kappa = 1, which reaches no 40 mm/s
    assert (
        "continuous stick-slip: fastest within the limits: kappa = 1, 0.915 kHz, 39.96 mm/s;"
        in lift
    )


def test_limits_no_operating_point(tmp_path: Path) -> None:
    """Below a0+ = 124 m/s², no slip-slip kappa keeps within the acceleration limit."""
    motor = tmp_path / "weak.yaml"
    motor.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8") + "actuator:\n  max_acceleration: 100 m/s^2\n",
        encoding="utf-8",
    )
    data = _json(str(motor), "--target-velocity", "10 mm/s")
    stuck, sliding = data["modes"][1], data["modes"][3]
    assert stuck["limits"]["fastest"]["kappa"] == pytest.approx(100 / A0, rel=1e-14)
    assert stuck["limits"]["targets_fit"]
    assert stuck["limits"]["within_limits"] == {"frequency": None, "acceleration": True}
    assert sliding["feasible"]
    assert sliding["limits"]["fastest"] is None
    assert sliding["limits"]["reason"] == (
        "continuous slip-slip rod acceleration rises as kappa rises: it is at least "
        "124 m/s^2 just above kappa = 1; no kappa > 1 keeps within 100 m/s^2"
    )
    flat = " ".join(invoke(str(motor), "--target-velocity", "10 mm/s").stdout.split())
    assert "continuous slip-slip: no kappa keeps within the actuator limits; the targets do" in flat
    assert "within limits yes yes no: a_R no: a_R" in flat


def test_table_header_names_every_target() -> None:
    out = invoke(
        MOTOR, "--target-velocity", "50 mm/s", "--max-startup-time", "2 ms",
        "--min-smoothness", "1.5",
    ).stdout  # fmt: skip
    assert "sizing kappa for v̄∞ ≥ 50 mm/s, T·p_0.99 ≤ 2 ms, ς∞ ≥ 1.5" in out


def test_table_header_gives_the_smoothness_target_in_full() -> None:
    """A target the paper's motor just misses in continuous stick-slip (1.5999999999999999
    at kappa = 1) is not said as the 1.6 it is not."""
    out = invoke(MOTOR, "--target-velocity", "1 mm/s", "--min-smoothness", "1.6000001").stdout
    assert "sizing kappa for v̄∞ ≥ 1 mm/s, ς∞ ≥ 1.6000001\n" in out
    assert "no kappa <= 1 reaches 1.6000001" in " ".join(out.split())


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--target-velocity", "50"], "inertia size: --target-velocity: '50' has no unit"),
        (["--target-velocity", "50 g"], "inertia size: --target-velocity: '50 g' is a mass"),
        (  # an option's '#' is no comment: "write '50 mm/s #x'" would be refused next
            ["--target-velocity", "50 mm/s#x"],
            "inertia size: --target-velocity: '50 mm/s#x': cannot read the unit 'mm/s#x'; "
            "expected a velocity such as '30 mm/s'",
        ),
        (["--target-velocity", "-5 mm/s"], "inertia size: --target-velocity: '-5 mm/s' is out of"),
        (["--target-velocity", "5 mm/s", "--max-startup-time", "2"], "--max-startup-time: '2'"),
        (  # no unit makes 0 positive: not 'write it with one, such as 0 m/s'
            ["--target-velocity", "0"],
            "inertia size: --target-velocity: '0' is out of range: must be positive, with a "
            "unit, such as '30 mm/s'",
        ),
        (
            ["--target-velocity", "5 mm/s", "--min-smoothness", "0"],
            "inertia size: --min-smoothness: 0",
        ),
        (  # nan is told as inf is, not 'it must be positive'
            ["--target-velocity", "5 mm/s", "--min-smoothness", "nan"],
            "inertia size: --min-smoothness: nan is out of range: a target must be positive "
            "and finite",
        ),
        (  # inf is positive: what it is not is finite
            ["--target-velocity", "5 mm/s", "--min-smoothness", "inf"],
            "inertia size: --min-smoothness: inf is out of range: a target must be positive "
            "and finite",
        ),
        (  # far outside, the start-up search divided by zero or overflowed
            ["--target-velocity", "5 mm/s", "--max-startup-time", "1e-300 s"],
            "inertia size: --max-startup-time: 1e-300 s is out of range: a start-up time is sized "
            "from 1e-12 s to 1e6 s",
        ),
        (
            ["--target-velocity", "5 mm/s", "--max-startup-time", "1e300 s"],
            "inertia size: --max-startup-time: 1e300 s is out of range",
        ),
        (
            ["--target-velocity", "5 mm/s", "--max-startup-time", "1000000.1 s"],
            "inertia size: --max-startup-time: 1000000.1 s is out of range",  # not "1e6 s"
        ),
        (["--target-velocity", "5 mm/s", "--q", "1"], "inertia size: --q: 1 is out of range"),
        (["--target-velocity", "5 mm/s", "--stick-kappa", "0.5"], "--stick-kappa: has no effect"),
        (  # the one mode sized is slip-slip: the stick-slip kappa was ignored in silence
            [
                "--target-velocity=5 mm/s",
                "--vary=stroke",
                "--mode=continuous-slip-slip",
                "--stick-kappa=0.5",
            ],
            "inertia size: --stick-kappa: has no effect with --mode continuous-slip-slip, which "
            "runs at --slip-kappa; leave it out, or give --slip-kappa",
        ),
        (
            [
                "--target-velocity=5 mm/s",
                "--vary=stroke",
                "--mode=discrete-stick-slip",
                "--slip-kappa=3",
            ],
            "inertia size: --slip-kappa: has no effect with --mode discrete-stick-slip, which "
            "runs at --stick-kappa; leave it out, or give --stick-kappa",
        ),
        (
            ["--target-velocity", "5 mm/s", "--vary", "stroke", "--slip-kappa", "1"],
            "inertia size: --slip-kappa: 1 is out of range; slip-slip modes need 1 < kappa <= 1e12",
        ),
        (
            ["--target-velocity", "5 mm/s", "--vary", "mass"],
            "inertia size: --vary: 'mass' is not one of",
        ),
        (
            ["--target-velocity", "5 mm/s", "--mode", "fast"],
            "inertia size: --mode: 'fast' is not one of",
        ),
        ([], "inertia size: --target-velocity: is required"),
    ],
)
def test_bad_options_are_one_line_exit_2(args: list[str], message: str) -> None:
    result = invoke(MOTOR, *args)
    assert result.exit_code == 2
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert message in lines[0]


def test_slider_mass_without_contact_force(tmp_path: Path) -> None:
    motor = tmp_path / "resting.yaml"
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "contact_force: 1 N", "contact_force: 0 N"
    )
    motor.write_text(text.replace("orientation: 0 deg", "orientation: 180 deg"), encoding="utf-8")
    result = invoke(str(motor), "--target-velocity", "5 mm/s", "--vary", "slider_mass")
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith("inertia size: --vary: with contact_force 0 N the slider mass")


def test_help_has_examples() -> None:
    result = invoke("--help")
    assert result.exit_code == 0
    assert "Examples" in result.stdout
    assert "--target-velocity" in result.stdout


def test_installed_command(inertia_command: str) -> None:
    done = subprocess.run(
        [inertia_command, "size", MOTOR, "--target-velocity", "100 mm/s", "--format", "json"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    modes = json.loads(done.stdout)["modes"]
    assert [m["feasible"] for m in modes] == [False, False, False, True]
    assert modes[1]["reason"].startswith("continuous stick-slip velocity is limited to 60.0 mm/s")
    bad = subprocess.run(
        [inertia_command, "size", MOTOR, "--target-velocity", "fast"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert bad.returncode == 2
    assert bad.stdout == ""
    assert bad.stderr == (
        "inertia size: --target-velocity: 'fast' does not start with a number; expected a "
        "velocity such as '30 mm/s'\n"
    )


@pytest.mark.parametrize(
    ("velocity", "least", "said"),
    [
        ("50000 m/s", 1.613063e12, "1.614e12"),  # rounded up, as every least value
        ("39368.2 m/s", 1.0000055e12, "1.001e12"),  # not 'kappa >= 1e12, beyond ... (1e12)'
    ],
)
def test_a_kappa_beyond_the_largest_taken_is_an_answer_not_an_error(
    velocity: str, least: float, said: str
) -> None:
    """50 km/s needs kappa = 1.6e12 in continuous slip-slip (39368.09 m/s at 1e12): above
    MAX_KAPPA, so it is said, not evaluated (where the motor file or --slip-kappa could
    not take it), rounded up so that it stays beyond."""
    result = CliRunner().invoke(
        app, ["size", str(PAPER_MOTOR), "--target-velocity", velocity,
              "--mode", "continuous-slip-slip", "--format", "json"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    (answer,) = json.loads(result.stdout)["modes"]
    assert answer["value"] == pytest.approx(least, rel=1e-6)  # what they need, to 7 digits
    assert (answer["feasible"], answer["attained"], answer["indicators"]) == (False, None, None)
    assert answer["reason"] == (
        f"the targets need kappa >= {said}, beyond the largest kappa this tool takes (1e12)"
    )


def test_a_startup_limit_met_far_out_is_an_answer_not_a_traceback() -> None:
    """2.132e5 s: T p_q crosses it at kappa = 1.757e16 in continuous slip-slip, where
    p_q steps by ~5 from one float to the next; the search used to stall there. The
    range is said up to the largest kappa a motor file takes, and so is the JSON's."""
    args = (MOTOR, "--target-velocity", "50mm/s", "--max-startup-time", "2.132e5s")
    result = invoke(*args)
    assert result.exit_code == 0, result.output
    flat = " ".join(result.stdout.split())
    assert (
        "continuous slip-slip: the targets hold for 1 < kappa <= 1e12 (the largest this tool "
        "takes), so already just above kappa = 1 (57.3 mm/s)"
    ) in flat
    answer = json.loads(invoke(*args, "--format", "json").stdout)["modes"][3]
    assert answer["ranges"] == [
        {"low": 1.0, "high": 1e12, "low_included": False, "high_included": True}
    ]


@pytest.mark.parametrize(("limit", "said"), [
    ("5ms", "the targets hold for 1 < kappa <= 1e12 (the largest this tool takes)"),
    ("1e-12s", "the targets need kappa >= 4.033e17, beyond the largest kappa this tool takes"),
])  # fmt: skip
def test_a_tiny_q_with_a_startup_limit_is_an_answer(limit: str, said: str) -> None:
    """--q 1e-300: p_q = 1 far beyond any kappa (the first period's mean is ~ v̄∞ / kappa),
    and the kappa where even the fastest possible start, q v̄∞ / a_d^+, exceeds the limit
    overflows: the search had no upper end and stopped in a NotImplementedError's
    traceback. At 1e-12 s, T = sqrt(2 x_R,max / a_R) <= 1e-12 s needs kappa >= 4.033e17
    (eq. 46)."""
    args = ("--target-velocity", "30mm/s", "--max-startup-time", limit, "--q", "1e-300")
    result = invoke(MOTOR, *args, "--mode", "continuous-slip-slip")
    assert result.exit_code == 0, result.output
    assert said in " ".join(result.stdout.split())


def test_ranges_end_where_a_motor_file_stops_taking_values() -> None:
    """A 1 mm/s target with 10 s to start up holds, by the closed forms, for strokes up
    to 1405 m in discrete stick-slip; a motor file takes strokes up to 1 m, so the range
    ends there, said as such. kappa > 1 in continuous slip-slip has no end and is left
    so. A range narrower than four digits is said with the digits that keep its ends
    apart (38653776.73 to .88, where the start-up time dips below 10 s again)."""
    stroke = invoke(
        MOTOR, "--target-velocity", "1mm/s", "--max-startup-time", "10s", "--vary", "stroke"
    )
    flat = " ".join(stroke.stdout.split())
    assert (
        "least stroke: 0.01614 um; the targets hold for 0.01614 um <= stroke <= 1e6 um "
        "(the largest this tool takes)."
    ) in flat
    assert "kappa > 1" in " ".join(invoke(MOTOR, "--target-velocity", "1mm/s").stdout.split())
    kappa = invoke(MOTOR, "--target-velocity", "1mm/s", "--max-startup-time", "10s")
    flat = " ".join(kappa.stdout.split())
    assert (
        "the targets hold for 1 < kappa <= 3.865e7 or 38653776.73 <= kappa <= 38653776.88,"
    ) in flat


def test_range_ends_are_shown_rounded_inward() -> None:
    """The least kappa for 21 mm/s in discrete stick-slip is 0.2845443 (eq. 20). Rounded
    to the nearest it would read 0.2845 and 0.284544, at which the motor misses 21 mm/s;
    it is said as 0.2846 and shown as 0.284545, which meet it, as does the JSON value."""
    motor = load_motor(MOTOR)

    def velocity(kappa: float) -> float:
        modes = [Mode.DISCRETE_STICK_SLIP]
        return evaluate(motor, stick_slip_kappa=kappa, modes=modes).modes[0].velocity

    out = invoke(MOTOR, "--target-velocity", "21mm/s").stdout
    flat = " ".join(out.split())
    assert "discrete stick-slip: least kappa: 0.2846; the targets hold for 0.2846 <= kappa" in flat
    rows = {line[:18].strip(): line[18:].split() for line in out.splitlines()}
    assert rows["κ"][0] == "0.284545"
    value = _json(MOTOR, "--target-velocity", "21mm/s")["modes"][0]["value"]
    assert value == pytest.approx(2 * 0.021**2 / (25e-6 * A0), rel=1e-15)  # eq. (20)
    assert velocity(value) >= 0.021
    assert velocity(0.2846) >= 0.021
    assert velocity(0.284545) >= 0.021
    assert velocity(0.2845) < 0.021
    assert velocity(0.284544) < 0.021


# Actuator limits where the fastest point within them used to come out one unit in the
# last place outside (found by sampling f_max and a_max for the bundled focus drive).
@pytest.mark.parametrize(
    ("max_frequency", "max_acceleration", "direction"),
    [
        (19747.469499596507, 3924.366859860409, "positive"),
        (9947.725090943633, 4928.265737637699, "negative"),
        (7876.40677561241, 4852.806980814642, "positive"),
        (13919.701256930395, 3326.0804229329788, "negative"),
    ],
)
def test_fastest_within_limits_keeps_within_them(
    tmp_path: Path, max_frequency: float, max_acceleration: float, direction: str
) -> None:
    """As the core checks them: 1/T <= f_max and a_R <= a_max, with no rounding slack."""
    import re

    text = (MOTORS / "focus-drive.yaml").read_text(encoding="utf-8")
    text = re.sub(r"max_frequency:.*", f"max_frequency: {max_frequency!r} Hz", text)
    text = re.sub(r"max_acceleration:.*", f"max_acceleration: {max_acceleration!r} m/s^2", text)
    motor = tmp_path / "limited.yaml"
    motor.write_text(text, encoding="utf-8")
    data = _json(str(motor), "--target-velocity", "10 mm/s", "--direction", direction)
    sliding = data["modes"][3]["limits"]["fastest"]
    assert sliding["frequency"] <= max_frequency
    assert sliding["rod_acceleration"] <= max_acceleration
    # and at the limit: one unit in the last place of kappa further is outside
    assert sliding["frequency"] == pytest.approx(max_frequency, rel=1e-12) or sliding[
        "rod_acceleration"
    ] == pytest.approx(max_acceleration, rel=1e-12)


def test_an_answer_beyond_what_a_motor_file_takes_is_said() -> None:
    """50 m/s needs a stroke of kilometres (v̄∞ goes as its square root): said, not an
    error about a field the user did not write."""
    result = invoke(MOTOR, "--target-velocity", "50m/s", "--vary", "stroke")
    assert result.exit_code == 0, result.stderr
    flat = " ".join(result.stdout.split())
    # what it reaches at the longest stroke taken, 1 m: v̄∞ grows as the square root of
    # the stroke (NOTES.md on eq. 62), from the paper's motor's 25 um
    at_25_um = evaluate(load_motor(MOTOR)).mode("continuous-stick-slip").velocity
    at_1_m = f"{at_25_um * math.sqrt(1.0 / 25e-6):.3g}"
    assert at_1_m == "12"
    assert (
        "continuous stick-slip: the targets need stroke = 1.737e7 um, beyond what a motor "
        "file takes: the velocity is 12.0 m/s at the largest stroke this tool takes (1e6 um)"
        in flat
    )
    data = json.loads(invoke(MOTOR, "--target-velocity", "50m/s", "--vary", "stroke",
                             "--format", "json").stdout)  # fmt: skip
    beyond = next(m for m in data["modes"] if m["mode"] == "continuous-stick-slip")
    assert (beyond["feasible"], beyond["attained"]) == (False, None)
    assert beyond["value"] == pytest.approx(17.367205504374355, rel=1e-12)
    assert beyond["reason"].startswith("the targets need stroke = 1.737e7 um")


def test_a_value_beyond_what_a_file_takes_names_the_target_that_fails_there() -> None:
    """A start-up time of 1 us needs a contact force above 1 MN: what is said is the
    start-up time at 1 MN, which misses it, not the velocity, which meets its target."""
    result = invoke(MOTOR, "--target-velocity", "1mm/s", "--max-startup-time", "1us",
                    "--vary", "contact_force", "--mode", "discrete-stick-slip")  # fmt: skip
    assert result.exit_code == 0, result.stderr
    flat = " ".join(result.stdout.split())
    text = (
        Path(MOTOR)
        .read_text(encoding="utf-8")
        .replace("contact_force: 1 N", "contact_force: 1e6 N")
    )
    at_1_mn = evaluate(parse_motor(text, "m.yaml")).mode("discrete-stick-slip")
    assert at_1_mn.startup_time > 1e-6
    assert (
        "the targets need contact force = 1.754e6 N, beyond what a motor file takes: the "
        f"start-up time is {at_1_mn.startup_time * 1e6:.3g} us at the largest contact force "
        "this tool takes (1e6 N)" in flat
    )


def test_one_more_range_is_one_range() -> None:
    """Continuous slip-slip meets 1 mm/s within 1 ms (q = 0.5, exact) in four ranges of
    kappa: three are written out, and the fourth is '1 more range'."""
    result = invoke(MOTOR, "--target-velocity", "1mm/s", "--max-startup-time", "1ms", "--q",
                    "0.5", "--startup-criterion", "exact", "--format", "json")  # fmt: skip
    answer = next(
        m for m in json.loads(result.stdout)["modes"] if m["mode"] == "continuous-slip-slip"
    )
    assert len(answer["ranges"]) == 4
    assert "<= 8.895 or 1 more range, so already" in answer["statement"]


def test_a_slider_mass_under_the_limits_fits_up_to_the_heaviest(tmp_path: Path) -> None:
    """Sizing the slider mass, the least demanding value is the heaviest slider: the
    targets fit up to it, not from it."""
    motor = tmp_path / "m.yaml"
    motor.write_text(
        Path(MOTOR).read_text(encoding="utf-8")
        + "actuator: {max_frequency: 1 kHz, max_acceleration: 200 m/s^2}\n",
        encoding="utf-8",
    )
    result = invoke(str(motor), "--target-velocity", "30mm/s", "--vary", "slider_mass")
    flat = " ".join(result.stdout.split())
    assert "the targets fit, up to slider mass = 2.387 g" in flat
    assert "the targets fit, from slider mass" not in flat


def test_a_slider_on_top_fits_the_limits_at_any_mass(tmp_path: Path) -> None:
    """A slider resting on a level rod (gamma = 180 deg) that meets 5 mm/s at any mass
    meets it within a_R <= 300 m/s^2 too, from the mass at which a_R = 300 m/s^2
    (F_M / m_S = 300 / (kappa mu_0) - g, eq. (6)): the limits once said the targets
    did not fit, as they 'need slider mass = inf g', with 'within limits: yes' above."""
    motor = tmp_path / "m.yaml"
    text = Path(MOTOR).read_text(encoding="utf-8")
    text = text.replace("orientation: 0 deg", "orientation: 180 deg")
    motor.write_text(text + "actuator: {max_acceleration: 300 m/s^2}\n", encoding="utf-8")
    args = (str(motor), "--target-velocity", "5mm/s", "--vary", "slider_mass")
    answer = _json(*args, "--mode", "continuous-slip-slip")["modes"][0]
    assert answer["feasible"]
    assert answer["value"] is None  # any mass, evaluated at 1000 kg
    assert answer["limits"]["within_limits"]["acceleration"]
    limits = answer["limits"]
    assert (limits["targets_fit"], limits["value"], limits["reason"]) == (True, None, None)
    (span,) = limits["ranges"]
    assert span["high"] is None
    assert span["low"] == pytest.approx(1.0 / (300.0 / (2.0 * 0.176) - 9.81), rel=1e-9)
    flat = " ".join(invoke(*args).stdout.split())
    assert "inf g" not in flat
    assert (
        "the targets fit, up to any slider mass (within the limits they hold for slider "
        "mass >= 1.187 g)" in flat
    )


def test_a_two_sine_signal_in_the_file_does_not_bound_the_stroke(tmp_path: Path) -> None:
    """Sizing uses the ideal signals: a two-sine amplitude that fits the file's 25 um does
    not make the smaller strokes sized for 10 mm/s invalid."""
    motor = tmp_path / "m.yaml"
    text = Path(MOTOR).read_text(encoding="utf-8")
    signal = "drive:\n  signal: {type: two-sine, amplitude: 9 um}\n"
    motor.write_text(text.replace("drive:\n", signal, 1), encoding="utf-8")
    plain = json.loads(invoke(MOTOR, "--target-velocity", "10mm/s", "--vary", "stroke",
                              "--format", "json").stdout)  # fmt: skip
    sized = json.loads(invoke(str(motor), "--target-velocity", "10mm/s", "--vary", "stroke",
                              "--format", "json").stdout)  # fmt: skip
    assert [m["value"] for m in sized["modes"]] == [m["value"] for m in plain["modes"]]
    assert all(m["feasible"] for m in sized["modes"])


# -- values copied from the output into a motor file -----------------------------------------


def _write_motor(path: Path, source: Path, **changes: Any) -> Path:
    """``source`` with top-level fields (or ``drive.*``, ``actuator``, ``requirements``)
    replaced; written as JSON, which is YAML."""
    from ruamel.yaml import YAML

    data = YAML(typ="safe").load(source.read_text(encoding="utf-8"))
    for key, value in changes.items():
        if key.startswith("drive."):
            data.setdefault("drive", {})[key.removeprefix("drive.")] = value
        elif value is None:
            data.pop(key, None)
        else:
            data[key] = value
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def _passes_check(path: Path) -> bool:
    from calc.check import Status, check_file

    result = check_file(str(path))
    assert result.status is not Status.INVALID, result.findings
    return result.status is Status.OK


_KAPPA_FIELD = {True: "drive.slip_slip_kappa", False: "drive.stick_slip_kappa"}
_COPIED = [
    # (motor, actuator, target, vary, direction); the first two are where the fastest
    # kappa was said rounded outward (3.438 for 3.43790..., 0.8067 for 0.80667...)
    ("vertical-lift.yaml", None, "40mm/s", "kappa", "negative"),
    ("hunstig2013.yaml", {"max_acceleration": "100.0183 m/s^2"}, "10mm/s", "kappa", "positive"),
    ("hunstig2013.yaml", {"max_frequency": "5 kHz", "max_acceleration": "3000 m/s^2"},
     "100mm/s", "kappa", "positive"),
    ("focus-drive.yaml", {"max_frequency": "9947.725090943633 Hz",
                          "max_acceleration": "4928.265737637699 m/s^2"},
     "10mm/s", "kappa", "negative"),
    ("positioning-stage.yaml", None, "25mm/s", "stroke", "positive"),
    ("positioning-stage.yaml", None, "1 um/s", "contact_force", "positive"),
    ("positioning-stage.yaml", None, "20mm/s", "slider_mass", "positive"),
    ("hunstig2013.yaml", {"max_frequency": "1 kHz", "max_acceleration": "200 m/s^2"},
     "30mm/s", "slider_mass", "positive"),
    ("vertical-lift.yaml", None, "21mm/s", "contact_force", "negative"),
    ("hunstig2013.yaml", None, "21mm/s", "kappa", "positive"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "actuator", "target", "vary", "direction"), _COPIED)
def test_every_printed_value_copied_into_the_file_passes_check(
    tmp_path: Path, name: str, actuator: Any, target: str, vary: str, direction: str
) -> None:
    """Whatever the table and the sentences print for a value a motor file takes (the
    least demanding value, where the targets fit under the limits, the fastest kappa
    within them), written into the file as printed, passes `inertia check` with the
    targets as requirements: every such value is rounded towards its feasible side."""
    import re

    source = MOTORS / name
    if actuator is not None:
        source = _write_motor(tmp_path / "source.yaml", source, actuator=actuator)
    args = [str(source), "--target-velocity", target, "--vary", vary, "--direction", direction]
    out = invoke(*args).stdout
    flat = " ".join(out.split())
    answers = _json(*args)["modes"]
    loaded = load_motor(source)
    written, limited = getattr(loaded, vary, None), loaded.actuator is not None
    rows = {line[:18].strip(): re.split(r"\s{2,}", line[18:].strip()) for line in out.splitlines()}
    value_row = next(v for k, v in rows.items() if k.startswith(("κ", "x_R", "F_M", "m_S")))
    copied = 0
    for column, answer in enumerate(answers):
        mode = Mode(answer["mode"])
        wanted = {"min_velocity": target, "mode": mode.value, "direction": direction}

        def passes(
            text: str, limits: bool, requirements: dict[str, str], mode: Mode = mode
        ) -> bool:
            field = _KAPPA_FIELD[mode.slip_slip] if vary == "kappa" else vary
            value: Any = float(text) if field.startswith("drive.") else text
            dropped = {} if limits else {"actuator": None}
            path = _write_motor(
                tmp_path / f"{mode.value}.yaml", source, requirements=requirements,
                **dropped, **{field: value},
            )  # fmt: skip
            return _passes_check(path)

        def in_file_unit(number: str) -> str:
            return number if written is None else f"{number} {written.unit}"

        label = re.escape(mode.label)
        fastest = re.search(rf"{label}: fastest within the limits: kappa = ([\d.e+-]+),", flat)
        if fastest and limited:
            kappa_field = _KAPPA_FIELD[mode.slip_slip]
            path = _write_motor(
                tmp_path / "fastest.yaml", source,
                requirements={"mode": mode.value, "direction": direction},
                **{kappa_field: float(fastest[1])},
            )  # fmt: skip
            assert _passes_check(path), (mode, fastest[1])
            copied += 1
        if not answer["feasible"] or not answer["attained"]:
            continue
        least = re.search(rf"{label}: (?:least|heaviest) [\w ]+: ([\d.e+-]+)", flat)
        assert least, flat
        for text in (least[1], value_row[column]):
            assert passes(in_file_unit(text), False, wanted), (mode, text)
            copied += 1
        fit = re.search(rf"{label}: fastest [^.]*?the targets fit, (?:from|up to) [\w ]+ = "
                        r"([\d.e+-]+)", flat)  # fmt: skip
        if fit and answer["limits"]["attained"]:
            assert passes(in_file_unit(fit[1]), True, wanted), (mode, fit[1])
            copied += 1
    assert copied > 0


# -- the ends of what a motor file takes ---------------------------------------------------

STAGE = str(MOTORS / "positioning-stage.yaml")  # level rod: m_S 12 g, F_M 3 N, mu_d 0.18
G = 9.81


def test_a_target_below_the_least_value_taken_is_met_there() -> None:
    """1 um/s needs less friction than mu_d F_c / m_S = 1e-6 m/s^2, the least a motor file
    takes: the answer is that least value (F_M = m_S (1e-6 / mu_d + g), or the heaviest
    slider F_M / (1e-6 / mu_d + g)), which meets the target; for kappa, just above 1e-12."""
    slow = ["--target-velocity", "1 um/s"]
    least_force = 0.012 * (1e-6 / 0.18 + G)  # F_c / m_S = F_M / m_S - g on a level rod
    (force,) = _json(STAGE, *slow, "--vary", "contact_force", "--mode",
                     "continuous-stick-slip")["modes"]  # fmt: skip
    # the loader's own arithmetic may put the computed end a few units in the last place
    # outside, and the answer is moved inward by as many: 1e-14 relative covers 64 ulp
    assert (force["feasible"], force["attained"]) == (True, True)
    assert force["value"] == pytest.approx(least_force, rel=1e-14)
    assert force["evaluated_at"] == force["value"]
    assert force["indicators"]["velocity"] >= 1e-6
    assert force["ranges"][0]["low"] == force["value"]
    flat = " ".join(invoke(STAGE, *slow, "--vary", "contact_force").stdout.split())
    assert "does not take" not in flat
    assert "continuous stick-slip: least contact force: 0.1178 N, the least this tool" in flat
    heaviest = 3.0 / (1e-6 / 0.18 + G)
    for mass in _json(STAGE, *slow, "--vary", "slider_mass")["modes"]:
        assert mass["feasible"], mass["reason"]
        assert mass["value"] == pytest.approx(heaviest, rel=1e-14)
        assert mass["indicators"]["velocity"] >= 1e-6
    (kappa,) = _json(STAGE, "--target-velocity", "4e-9 m/s", "--mode",
                     "discrete-stick-slip")["modes"]  # fmt: skip
    assert (kappa["feasible"], kappa["value"], kappa["attained"]) == (True, 1e-12, False)
    assert kappa["evaluated_at"] == pytest.approx(1e-12 * (1 + 1e-9), rel=1e-15)
    # eq. (20): v̄∞ = sqrt(x a_R / 2), a_R = kappa mu_0 F_c / m_S
    a0 = 0.22 * (3.0 - 0.012 * G) / 0.012
    assert kappa["indicators"]["velocity"] == pytest.approx(
        math.sqrt(15e-6 * kappa["evaluated_at"] * a0 / 2), rel=1e-12
    )
    assert "just above kappa = 1e-12, the least this tool takes" in kappa["statement"]


def test_open_ends_are_evaluated_where_they_are_named() -> None:
    """An answer 'just above' an end is evaluated 1e-9 inside it, at the value taken
    nearest it; a stroke that any stroke beats (the root underflows) at the file's."""
    tiny = ["--target-velocity", "1e-300 m/s"]
    (stroke,) = _json(MOTOR, *tiny, "--vary", "stroke", "--mode", "continuous-slip-slip")["modes"]
    assert (stroke["value"], stroke["attained"], stroke["evaluated_at"]) == (0.0, False, 25e-6)
    core = evaluate(load_motor(MOTOR), modes=[Mode.CONTINUOUS_SLIP_SLIP]).modes[0]
    assert stroke["indicators"] == json.loads(json.dumps(core.to_dict()))
    assert stroke["statement"] == (
        "the targets hold for every stroke: any stroke meets them (at stroke = 25 um: 0.0683 m/s)"
    )
    table = invoke(MOTOR, *tiny, "--vary", "stroke").stdout
    rows = {line[:18].strip(): line[18:].split() for line in table.splitlines()}
    assert rows["x_R,max [µm]"] == ["any"] * 4
    for force in _json(MOTOR, *tiny, "--vary", "contact_force")["modes"]:
        least = 1.4e-3 * (1e-6 / 0.16 + G)
        assert force["value"] == pytest.approx(least, rel=1e-14)  # as above
        assert force["evaluated_at"] == force["value"]
    for answer in _json(MOTOR, "--target-velocity", "50 mm/s")["modes"]:
        if answer["feasible"] and not answer["attained"]:
            assert answer["evaluated_at"] == pytest.approx(answer["value"] * (1 + 1e-9), rel=1e-15)


@pytest.mark.parametrize(
    ("args", "said"),
    [
        (["--target-velocity", "1e17 m/s", "--mode", "continuous-slip-slip"],
         "at the largest kappa this tool takes (1e12); 1e17 m/s needs a kappa beyond it"),
        (["--target-velocity", "1e300 m/s", "--vary", "stroke"],
         "at the largest stroke this tool takes (1e6 um); 1e300 m/s needs a stroke beyond it"),
        (["--target-velocity", "1e300 m/s", "--vary", "contact_force"],
         "at the largest contact force this tool takes (1e6 N); 1e300 m/s needs a contact "
         "force beyond it"),
    ],
)  # fmt: skip
def test_a_target_beyond_an_unbounded_velocity_names_the_largest_value_taken(
    args: list[str], said: str
) -> None:
    """Velocity grows without bound with kappa (eq. 57), the stroke and the contact force,
    but not beyond the largest the tool takes: the answer says what is reached there,
    the core's v̄∞ at that value, never 'inf'."""
    table, data = invoke(MOTOR, *args).stdout, _json(MOTOR, *args)
    assert "inf" not in table
    assert "inf" not in json.dumps(data)
    motor = load_motor(MOTOR)
    beyond = [a for a in data["modes"] if a["reason"] and a["reason"].endswith(said[-40:])]
    assert beyond
    for answer in beyond:
        mode = Mode(answer["mode"])
        assert said in answer["reason"]
        if "kappa" in said:
            top = evaluate(motor, slip_slip_kappa=1e12, modes=[mode]).modes[0].velocity
        else:
            field = "stroke: 1 m" if "stroke" in said else "contact_force: 1000000 N"
            top = evaluate(motor.replace(**dict([field.split(": ")])), modes=[mode])
            top = top.modes[0].velocity
        assert (
            f"but is {plain_exponent(significant(top, 3))} m/s at the largest" in (answer["reason"])
        )


LIFT = str(MOTORS / "vertical-lift.yaml")


def test_a_fit_at_one_value_is_said_as_one_value() -> None:
    """Lowering the lift in continuous stick-slip, 1 ms for p_q = 2 periods is T = 0.5 ms,
    the period of the 2 kHz limit: the targets fit under it at one stroke only, not from
    it upward (at 8.73 um the start-up takes longer than 1 ms)."""
    result = invoke(LIFT, "--target-velocity", "20mm/s", "--vary", "stroke", "--direction",
                    "negative", "--max-startup-time", "1ms", "--mode",
                    "continuous-stick-slip")  # fmt: skip
    assert result.exit_code == 0
    flat = " ".join(result.stdout.split())
    assert "the targets fit only at stroke = 8.72625 um." in flat
    assert "the targets fit, from stroke" not in flat


def test_a_fit_at_one_value_the_core_does_not_meet_is_no_fit() -> None:
    """Lowering the lift in continuous slip-slip, 4 ms for p_q = 8 periods meets the
    2 kHz limit at one contact force only, where the core's evaluation is a few units in
    the last place over 2 kHz: the targets do not fit under the limits."""
    data = _json(LIFT, "--target-velocity", "30mm/s", "--vary", "contact_force",
                 "--direction", "negative", "--max-startup-time", "4ms", "--mode",
                 "continuous-slip-slip")  # fmt: skip
    limits = data["modes"][0]["limits"]
    assert (limits["targets_fit"], limits["value"], limits["attained"]) == (False, None, None)
    assert limits["reason"].startswith("no contact force meets all targets at once: ")
    assert "start-up within 4 ms needs contact force >= 2.874 N" in limits["reason"]
    assert "f <= 2 kHz needs 0.3924 N < contact force <= 2.873 N" in limits["reason"]


def test_a_stroke_below_what_a_motor_file_takes_gives_way_to_1_pm() -> None:
    """A motor file takes strokes from 1 pm: where the least stroke is below it, or every
    stroke up to a start-up limit meets the targets, the answer is 1 pm, the least this
    tool takes, not a stroke the file refuses, nor 'any stroke'."""
    for velocity in ("1e-9 m/s", "1e-300 m/s"):
        data = _json(MOTOR, "--target-velocity", velocity, "--max-startup-time", "1ms",
                     "--vary", "stroke")  # fmt: skip
        for answer in data["modes"]:
            assert answer["feasible"], answer["statement"]
            assert (answer["value"], answer["attained"]) == (1e-12, True)
            assert answer["statement"].startswith(
                "least stroke: 1e-6 um, the least this tool takes; the targets hold for "
                "1e-6 um <= stroke <= "
            )
            assert "any stroke" not in answer["statement"]
            text = Path(MOTOR).read_text(encoding="utf-8")
            least = parse_motor(text.replace("stroke: 25 um", "stroke: 1e-6 um"))
            core = evaluate(least, modes=[Mode(answer["mode"])]).modes[0]
            assert core.startup_time <= 1e-3
            assert answer["indicators"] == json.loads(json.dumps(core.to_dict()))
    for answer in _json(MOTOR, "--target-velocity", "5e-324 m/s")["modes"][:2]:  # kappa
        assert "just above kappa = 1e-12, the least this tool takes" in answer["statement"]


@pytest.mark.parametrize(
    ("options", "said"),
    [
        (["--target-velocity", "39.37mm/s", "--mode", "discrete-stick-slip"],
         "velocity is limited to 39.368 mm/s at kappa = 1 (eq. 20); no kappa <= 1 reaches "
         "39.37 mm/s"),
        (["--target-velocity", "1mm/s", "--max-startup-time", "1.27ms", "--mode",
          "continuous-stick-slip"],
         "start-up time is at least 1.2701 ms at kappa = 1 (eq. 31); no kappa <= 1 starts up "
         "within 1.27 ms"),
        (["--target-velocity", "1mm/s", "--min-smoothness", "1.6001", "--mode",
          "continuous-stick-slip"],
         "smoothness is limited to 1.6 at kappa = 1 (eq. 32); no kappa <= 1 reaches 1.6001"),
    ],
)  # fmt: skip
def test_a_missed_target_is_said_apart_from_the_best_value(options: list[str], said: str) -> None:
    """The best value a mode reaches is said with the digits that show it short of the
    target: not 'limited to 39.4 mm/s; no kappa <= 1 reaches 39.37 mm/s', nor a target of
    1.6001 as 1.6."""
    (answer,) = _json(MOTOR, *options)["modes"]
    assert answer["statement"].endswith(said)


@pytest.mark.parametrize(("q", "cite"), [("0.99", " (eq. 31)"), ("0.5", "")])
def test_a_missed_start_up_cites_eq_31_only_where_p_is_the_papers(q: str, cite: str) -> None:
    """Continuous stick-slip starts up at best at kappa = 1, in p = 2 periods at q = 0.99:
    eq. (31), T·p = 2T. At q = 0.5 it starts up in one, T·p = T, which eq. (31) is not:
    the sentence cited it all the same, as table 2 of the datasheet did."""
    options = ["--target-velocity", "1mm/s", "--max-startup-time", "0.1ms", "--q", q]
    (answer,) = _json(MOTOR, *options, "--mode", "continuous-stick-slip")["modes"]
    at_one = evaluate(load_motor(MOTOR), q=float(q)).mode("continuous-stick-slip")
    assert (at_one.kappa, at_one.startup_periods) == (1.0, 2 if q == "0.99" else 1)
    assert f"at kappa = 1{cite}; no kappa <= 1 starts up within 0.1 ms" in answer["statement"]


@pytest.mark.parametrize("mode", ["discrete-stick-slip", "continuous-stick-slip"])
def test_a_target_at_the_velocity_limit_is_told_the_limit(mode: str) -> None:
    """The highest v̄∞ of a stick-slip mode, at kappa = 1, is the core's: a target copied
    from it is met there. A target a unit in the last place above the core's value at
    kappa = 1 (0.05998947166023807 m/s, which the sizing's own arithmetic gives there) is
    missed by the core and said to be beyond the limit, not 'needs kappa = 1'."""
    top = _json(MOTOR, "--target-velocity", "1mm/s", "--mode", mode)["modes"][0]
    core = evaluate(load_motor(MOTOR), stick_slip_kappa=1.0).mode(Mode(mode)).velocity
    assert top["max_velocity"] == {"value": core, "at": 1.0, "attained": True}
    copied = _json(MOTOR, "--target-velocity", f"{core!r}m/s", "--mode", mode)["modes"][0]
    assert copied["feasible"]
    assert copied["ranges"][-1]["high"] == 1.0
    above = math.nextafter(core, math.inf)
    missed = _json(MOTOR, "--target-velocity", f"{above!r}m/s", "--mode", mode)["modes"][0]
    assert not missed["feasible"]
    assert missed["unreachable"] == ["velocity"]
    assert "is limited to" in missed["reason"]
    assert "at kappa = 1 (eq." in missed["reason"]
    assert "meets all targets at once" not in missed["reason"]


NEAR_STALL = """\
name: Barely climbing
rod_mass: 0.007187 kg
slider_mass: 0.000238 kg
stroke: 6.715e-06 m
contact_force: 0.00691875 N
friction:
  dynamic: 0.336
  static: 0.484
orientation: -51.5 deg
drive:
  stick_slip_kappa: 0.953
  slip_slip_kappa: 26.666
"""


def test_an_end_found_less_precisely_still_meets_the_target_exactly(tmp_path: Path) -> None:
    """With a_d+ near 0 (the slider barely climbs) the root of 9.24 mm/s lay more than 64
    units in the last place outside: the JSON value gave 9.2399999999998 mm/s, and
    `inertia check` failed it. The nearest kappa that meets it is found farther out."""
    motor = tmp_path / "near-stall.yaml"
    motor.write_text(NEAR_STALL, encoding="utf-8")
    args = ("--target-velocity", "9.24mm/s", "--direction", "negative")
    (sliding,) = _json(str(motor), *args, "--mode", "continuous-slip-slip")["modes"]
    kappa = sliding["value"]
    assert sliding["indicators"]["velocity"] >= 9.24e-3
    requirements = {"mode": "continuous-slip-slip", "direction": "negative",
                    "min_velocity": "9.24 mm/s"}  # fmt: skip
    written = _write_motor(tmp_path / "sized.yaml", motor, requirements=requirements,
                           **{"drive.slip_slip_kappa": kappa})  # fmt: skip
    assert _passes_check(written)
    # and it is the least: the float below misses (a few floats, as the search left it)
    below = math.nextafter(kappa, 0.0)
    result = evaluate(load_motor(written), direction="negative", slip_slip_kappa=below,
                      modes=[Mode.CONTINUOUS_SLIP_SLIP])  # fmt: skip
    assert result.modes[0].velocity < 9.24e-3


def test_under_the_limits_a_stroke_beyond_a_meter_is_no_fit(tmp_path: Path) -> None:
    """Without the limits the answer said the targets need 50.49 m, beyond what a motor
    file takes; under them it said 'the targets fit, from stroke = 50.49 m' (and
    targets_fit: true). And a range under the limits went on to 15.5 m, where the one
    without them ended at 1 m, 'the largest this tool takes'."""
    far = tmp_path / "far.yaml"
    far.write_text(
        NEAR_STALL.replace("orientation: -51.5 deg", "orientation: 34.2 deg")
        .replace("0.000238 kg", "0.004732 kg").replace("0.007187 kg", "0.003048 kg")
        .replace("6.715e-06 m", "1.6892e-05 m").replace("0.00691875 N", "0.12055 N")
        .replace("0.336", "0.318").replace("0.484", "0.559").replace("0.953", "0.327")
        .replace("26.666", "8.403")
        + "actuator:\n  max_frequency: 74.85 Hz\n  max_acceleration: 79.37 m/s^2\n",
        encoding="utf-8",
    )  # fmt: skip
    args = (str(far), "--target-velocity", "5.945253mm/s", "--vary", "stroke", "--mode",
            "discrete-slip-slip")  # fmt: skip
    (answer,) = _json(*args)["modes"]
    assert not answer["feasible"]
    assert "beyond what a motor file takes" in answer["reason"]
    limits = answer["limits"]
    assert (limits["targets_fit"], limits["attained"], limits["ranges"]) == (False, None, [])
    flat = " ".join(invoke(*args).stdout.split())
    assert "the targets cannot be met even without the limits." in flat
    assert "the targets fit" not in flat
    limited = tmp_path / "limited.yaml"
    limited.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8") + "actuator:\n  max_frequency: 5 kHz\n",
        encoding="utf-8",
    )
    args = (str(limited), "--target-velocity", "50mm/s", "--max-startup-time", "1s", "--vary",
            "stroke", "--mode", "continuous-stick-slip")  # fmt: skip
    (answer,) = _json(*args)["modes"]
    assert answer["ranges"][-1]["high"] == 1.0  # 1 m, the largest stroke a file takes
    assert answer["limits"]["ranges"] == answer["ranges"]
    assert "1.549e7" not in invoke(*args).stdout


def test_a_large_kappa_and_smoothness_are_written_as_modes_writes_them() -> None:
    """40 m/s needs kappa = 1.03236e6 in continuous slip-slip, where ς∞ is 1135596: the
    table wrote 1.03236e+06 and 1.1356e+06, where `inertia modes` writes the kappa with a
    plain exponent and the sentence below says 1.033e6."""
    out = invoke(MOTOR, "--target-velocity", "40 m/s", "--mode", "continuous-slip-slip").stdout
    rows = {line[:18].strip(): line[18:].split() for line in out.splitlines()}
    assert rows["κ"] == ["1.03236e6"]
    assert rows["ς∞"] == ["1135596"]
    assert "e+" not in out


def test_fastest_within_limits_is_among_the_kappas_a_file_takes(tmp_path: Path) -> None:
    """The fastest point within the limits is sought over 1e-12 < kappa <= 1e12, where it
    was sought over every kappa and then evaluated, and refused, outside: a frequency
    limit of 1 mHz, below the 1.57 mHz the paper's motor is driven at in stick-slip at
    kappa = 1e-12, exited 2 with 'stick_slip_kappa: 4.03e-13 is out of range', and a
    stroke of 0.5 m with f <= 1 GHz with 'slip_slip_kappa: 8065314483664095 is out of
    range', values the user never wrote."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    motor = tmp_path / "slow.yaml"
    motor.write_text(text + "actuator:\n  max_frequency: 1 mHz\n", encoding="utf-8")
    # the least stick-slip frequency taken, at kappa = 1e-12: eqs. (19) and (28)
    x, a_r, ad_minus = 25e-6, 1e-12 * A0, -0.16 * 0.986266 / 1.4e-3
    assert 1 / (math.sqrt(2 * x) * (1 / math.sqrt(a_r) - math.sqrt(a_r) / ad_minus)) > 1e-3
    assert math.sqrt(a_r / (2 * x)) > 1e-3
    data = _json(str(motor), "--target-velocity", "50 mm/s")
    for entry in data["modes"]:
        assert entry["limits"]["fastest"] is None, entry["mode"]
    table = " ".join(invoke(str(motor), "--target-velocity", "50 mm/s").stdout.split())
    assert table.count("no kappa keeps within the actuator limits") == 4
    # the far end: v̄∞ of continuous slip-slip grows with kappa on a level rod (eq. 57),
    # and f = 1/T (eq. 46) stays below 1 GHz up to kappa = 1e12, the largest taken
    motor = tmp_path / "long.yaml"
    text = text.replace("stroke: 25 um ", "stroke: 0.5 m ") + "actuator:\n  max_frequency: 1 GHz\n"
    motor.write_text(text, encoding="utf-8")
    x, a_r, ad_plus = 0.5, 1e12 * A0, -ad_minus
    assert math.sqrt(a_r / (2 * x)) < 1e9
    velocity = ad_plus * (ad_minus - 2 * a_r) / (ad_minus - ad_plus) * math.sqrt(x / (2 * a_r))
    fastest = _json(str(motor), "--target-velocity", "1 m/s")["modes"][3]["limits"]["fastest"]
    assert (fastest["kappa"], fastest["attained"]) == (1e12, True)
    assert fastest["velocity"] == pytest.approx(velocity, rel=1e-12)  # rounding: ~1e-15


def test_fastest_within_limits_keeps_within_them_where_a_d_plus_nearly_cancels(
    tmp_path: Path,
) -> None:
    """A slider that barely climbs a 30 deg rod: a_d+ = 4.9e-9 m/s^2, the difference of
    mu_d F_c / m_S and g sin(gamma), both 4.9 m/s^2. The sizing computed the accelerations
    through w = F_M / m_S - g cos(gamma), the core from F_c, 1e-7 apart there; the fastest
    point within f <= 1.34645 mHz was put at 1.3464500609 mHz by the core's evaluation,
    outside the limit, where `inertia modes` says 'frequency: false'."""
    motor = tmp_path / "climb.yaml"
    motor.write_text(
        "name: barely climbing\nrod_mass: 0.193 g\nslider_mass: 20.2501 g\nstroke: 338.419 um\n"
        "contact_force: 0.49812806352341465 N\nfriction:\n  dynamic: 0.3046\n"
        "  static: 0.304600000305\norientation: 30 deg\n"
        "actuator:\n  max_frequency: 0.00134645 Hz\n  max_acceleration: 4.90822e-09 m/s^2\n",
        encoding="utf-8",
    )
    accelerations = load_motor(motor).accelerations()
    assert 0 < accelerations.ad_plus < 5e-9
    data = _json(str(motor), "--target-velocity", "1e-6 m/s")
    for entry in data["modes"][:2]:  # stick-slip; slip-slip keeps within no limit here
        fastest = entry["limits"]["fastest"]
        check = _json_of("modes", str(motor), "--stick-kappa", repr(fastest["kappa"]))
        (evaluated,) = (m for m in check["modes"] if m["mode"] == entry["mode"])
        assert evaluated["within_limits"] == {"frequency": True, "acceleration": True}
        assert evaluated["frequency"] == fastest["frequency"] <= 0.00134645


def _json_of(command: str, *args: str):  # type: ignore[no-untyped-def]
    result = runner.invoke(app, [command, *args, "--format", "json"])
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)


def test_a_stroke_that_reads_badly_in_the_file_unit_is_said_in_another_prefix(
    tmp_path: Path,
) -> None:
    """A 1.5 µm stroke written in mm: the stroke the targets need is 0.4033 µm, not
    0.0004033 mm, in the table's row and in the sentences alike; the JSON is unchanged
    (SI values, and the sentences in the file's unit). The reference is eq. (20) solved
    for the stroke, x_R,max = 2·v̄∞²/a0+ at kappa = 1, 4.0327e-7 m, rounded up."""
    spec = tmp_path / "tiny.yaml"
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("stroke: 25 um ", "stroke: 0.0015 mm")
    spec.write_text(text, encoding="utf-8")
    args = ["size", str(spec), "--target-velocity", "5 mm/s", "--vary", "stroke"]
    least = 2 * 5e-3**2 / A0
    assert least == pytest.approx(4.0327e-7, rel=1e-4)
    table = runner.invoke(app, [*args, "--mode", "discrete-stick-slip"])
    assert table.exit_code == 0, table.output
    (row,) = [line.split() for line in table.stdout.splitlines() if "x_R,max" in line]
    assert row == ["x_R,max", "[µm]", significant(math.ceil(least * 1e12) / 1e6)]  # 0.403266
    assert "least stroke: 0.4033 um; the targets hold for" in table.stdout
    assert " mm" not in table.stdout.replace("mm/s", "")
    done = runner.invoke(app, [*args, "--mode", "discrete-stick-slip", "--format", "json"])
    (mode,) = json.loads(done.stdout)["modes"]
    assert mode["unit"] == "m"
    # eq. (20) inverted in closed form, then moved inward a few units in the last place
    assert mode["value"] == pytest.approx(least, rel=1e-12)
    assert mode["statement"].startswith("least stroke: 0.0004033 mm;")
