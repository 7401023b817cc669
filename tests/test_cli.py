"""The `inertia` command: through typer's CliRunner and as a real installed subprocess."""

from __future__ import annotations

import csv
import io
import json
import os
import re
import signal
import subprocess
import sys
import unicodedata
import weakref
from pathlib import Path

import pytest
from conftest import PAPER_MOTOR, ROOT
from typer.testing import CliRunner

from calc import __version__
from calc.cli import app

MOTOR = str(PAPER_MOTOR)
runner = CliRunner()


def invoke(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def test_modes_json_is_the_evaluation() -> None:
    from calc.evaluation import evaluate
    from calc.motorfile import load_motor

    result = invoke("modes", MOTOR, "--format", "json")
    assert result.exit_code == 0
    assert json.loads(result.stdout) == json.loads(
        json.dumps(evaluate(load_motor(MOTOR)).to_dict())
    )


@pytest.mark.parametrize(
    ("args", "same_as"),
    [
        (["modes", MOTOR, "--format", "JSON"], ["modes", MOTOR, "--format", "json"]),
        (["modes", MOTOR, "--rank-by", "Startup", "--direction", "NEGATIVE",
          "--startup-criterion", "Exact"],
         ["modes", MOTOR, "--rank-by", "startup", "--direction", "negative",
          "--startup-criterion", "exact"]),
        (["sweep", MOTOR, "--kappa", "0.5:2:3", "--format", "Json"],
         ["sweep", MOTOR, "--kappa", "0.5:2:3", "--format", "json"]),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--vary", "Kappa", "--mode", "ALL",
          "--format", "JSON"],
         ["size", MOTOR, "--target-velocity", "5mm/s", "--vary", "kappa", "--mode", "all",
          "--format", "json"]),
        (["simulate", MOTOR, "--mode", "Discrete-Stick-Slip", "--signal", "Ideal", "--format",
          "JSON"],
         ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "ideal", "--format",
          "json"]),
        (["check", MOTOR, "--format", "JSON"], ["check", MOTOR, "--format", "json"]),
    ],
)  # fmt: skip
def test_choices_take_any_case(args: list[str], same_as: list[str]) -> None:
    """A choice is taken in any case, as datasheet --format takes HTML: JSON is json."""
    result, expected = invoke(*args), invoke(*same_as)
    assert (result.exit_code, result.stdout) == (expected.exit_code, expected.stdout)
    assert expected.exit_code in (0, 1), expected.output  # a result, not a refusal


@pytest.mark.parametrize(
    "args",
    [
        ["modes"],
        ["size", "--target-velocity", "5mm/s"],
        ["study", "--max-frequency", "2kHz", "--max-harmonics", "1"],
        ["simulate", "--mode", "discrete-stick-slip"],
    ],
)
def test_a_table_of_an_inclined_motor_says_the_other_direction_differs(args: list[str]) -> None:
    """Every table is of one direction: on an inclined rod the other one differs, which the
    table says, with the option that shows it; on a level rod the two are the same."""
    command, *options = args
    inclined = invoke(command, str(ROOT / "motors" / "vertical-lift.yaml"), *options)
    assert inclined.exit_code == 0, inclined.output
    other = "inclined at 90 deg: the negative direction differs (--direction negative)"
    assert other in inclined.stdout
    down = invoke(command, str(ROOT / "motors" / "vertical-lift.yaml"), *options,
                  "--direction", "negative")  # fmt: skip
    assert "inclined at 90 deg: the positive direction differs (--direction positive)" in (
        down.stdout
    )
    level = invoke(command, MOTOR, *options)
    assert level.exit_code == 0, level.output
    assert "inclined" not in level.stdout
    assert "direction differs" not in level.stdout


def _rows(table: str) -> dict[str, list[str]]:
    """The table's rows by their title; the two header lines as 'motion' and 'propulsion'."""
    rows: dict[str, list[str]] = {}
    for line in table.splitlines():
        title, cells = line[:18].strip(), line[18:].split()
        if not title and cells:
            title = "propulsion" if "motion" in rows else "motion"
        rows.setdefault(title, cells)
    return rows


def test_modes_table_in_engineering_units() -> None:
    result = invoke("modes", MOTOR)
    assert result.exit_code == 0
    rows = _rows(result.stdout)
    assert rows["motion"] == ["continuous", "continuous", "discrete", "discrete"]
    assert rows["v̄∞ [mm/s]"] == ["68.3283", "59.9895", "39.3681", "25.3068"]
    assert rows["T [µs]"] == ["449.035", "635.032", "1333.57", "898.071"]
    assert rows["x̄∞ [µm]"] == ["30.6818", "38.0952", "52.5000", "22.7273"]
    assert rows["p_0.99"] == ["6", "2", "1", "1"]
    assert rows["rank: smoothness"] == ["1", "2", "3", "3"]  # the discrete modes tie
    assert "quickest start-up: discrete slip-slip" in result.stdout
    # 80 columns, but for the first line, which names the file by its path
    assert max(len(line) for line in result.stdout.splitlines()[1:]) <= 80


def test_modes_table_shows_kappa_on_its_side_of_one() -> None:
    # 6 digits would show both as 1: the border of the two families, which neither is
    out = invoke("modes", MOTOR, "--stick-kappa", "0.9999999", "--slip-kappa", "1.000001").stdout
    assert _rows(out)["κ"] == ["0.9999999", "1.000001", "0.9999999", "1.000001"]
    markdown = invoke("modes", MOTOR, "--slip-kappa", "1.0000000001", "--format", "markdown")
    assert "| continuous-slip-slip | 1.0000000001 |" in markdown.stdout


def test_modes_table_writes_a_large_smoothness_in_full_as_the_datasheet_does() -> None:
    """At kappa = 1e7, continuous slip-slip has ς∞ = 0.5 + 1e7·a0+/|ad-| = 11000000.5: the
    table and the Markdown wrote 1.1e+07 beside a_R in full, where the datasheet, whose
    table-2 values are those of `inertia modes` in the same digits, writes 11000000."""
    out = invoke("modes", MOTOR, "--slip-kappa", "1e7").stdout
    assert _rows(out)["ς∞"][0] == "11000000"  # continuous slip-slip, the fastest
    assert "e+" not in out
    markdown = invoke("modes", MOTOR, "--slip-kappa", "1e7", "--format", "markdown").stdout
    assert "| 11000000 |" in markdown
    assert "e+" not in markdown


def test_modes_header_writes_large_accelerations_in_full_as_the_rows_do(tmp_path: Path) -> None:
    """A 1 mg slider pressed with 1 kN has a0+ = 6.00000006e8 m/s²: the header of the table
    and the Markdown wrote '6e+08', where the row a_R below it, at kappa = 1 the same
    number, reads 600000006."""
    motor = tmp_path / "stiff.yaml"
    motor.write_text(
        "name: stiff\nrod_mass: 1 g\nslider_mass: 1 mg\nstroke: 1 um\ncontact_force: 1 kN\n"
        "friction: {dynamic: 0.5, static: 0.6}\norientation: 180 deg\n",
        encoding="utf-8",
    )
    header = "a0± = 600000006 / -600000006 m/s²   ad± = 500000005 / -500000005 m/s²"
    for output_format in ("table", "markdown"):
        out = invoke("modes", str(motor), "--format", output_format).stdout
        assert f"F_c = 1000.00 N   {header}" in out, out
        assert "e+" not in out
    assert _rows(invoke("modes", str(motor)).stdout)["a_R [m/s²]"][1] == "600000006"


def test_modes_header_keeps_trailing_zeros_as_the_rows_and_the_datasheet_do() -> None:
    """The vertical lift at kappa = 1: a0+ = 50.19 m/s² is the a_R of the stick-slip
    columns, 50.1900 there and in the datasheet's derived quantities; the header above
    the table dropped the zeros (F_c = 2 N, a0± = 50.19 / -69.81 m/s²)."""
    from calc import load_motor
    from calc.report.context import build_datasheet
    from calc.report.render import render_html

    lift = str(ROOT / "motors" / "vertical-lift.yaml")
    header = "F_c = 2.00000 N   a0± = 50.1900 / -69.8100 m/s²   ad± = 40.1900 / -59.8100 m/s²"
    for output_format in ("table", "markdown"):
        out = invoke("modes", lift, "--format", output_format).stdout
        assert header in out, out
    assert "50.1900" in _rows(invoke("modes", lift).stdout)["a_R [m/s²]"]
    assert '<td class="num">50.1900</td>' in render_html(build_datasheet(load_motor(lift)))


SWEEP_HUGE = ["sweep", MOTOR, "--kappa", "0.1:" + "1" * 5000 + ":10"]
MODES_HUGE = ["modes", MOTOR, "--format", "t" * 5000]
# an apostrophe inside: a value the message pattern of abridged() would leave whole
SWEEP_APOSTROPHE = ["sweep", MOTOR, "--kappa", "the rod's " + "1" * 5000]


@pytest.mark.parametrize(
    ("args", "start", "end"),
    [
        (SWEEP_HUGE, "inertia sweep: --kappa: '0.1:111",
         "' (5000 characters) is too large to compute with (it is inf)"),
        (["sweep", MOTOR, "--kappa", "0.1:2:" + "1" * 5000], "inertia sweep: --kappa: '0.1:2:111",
         "' (5006 characters): N is at most 100000 (about 250 MB and 5 s as CSV); sweep a "
         "narrower range, or call calc.sweep from Python"),
        (MODES_HUGE, "inertia modes: --format: 'ttt",
         "' (5000 characters) is not one of 'table', 'json', 'csv', 'markdown' "
         "(see 'inertia modes --help')"),
        (["z" * 500], "inertia: zzz",  # names that the tool's form takes out of quotes
         "zzz (500 characters): no such command (see 'inertia --help')"),
        (["modes", MOTOR, "--" + "z" * 500], "inertia modes: --zzz",
         "zzz (502 characters): no such option (see 'inertia modes --help')"),
        (["simulate", MOTOR, "--mode", "discrete-slip-slip", "--periods", "1" + "0" * 400],
         "inertia simulate: --periods: 10000000000000000000000000000000000000000…",
         "0000000000 (401 digits) is out of range; at most 100000 periods are simulated"),
        (["simulate", MOTOR, "--mode", "discrete-slip-slip", "--periods", "1" + "0" * 5000],
         "inertia simulate: --periods: a whole number of thousands of digits is out of range",
         "(see 'inertia simulate --help')"),
        (SWEEP_APOSTROPHE, "inertia sweep: --kappa: 'the rod's 111",
         "' (5010 characters) is not START:STOP:N; write e.g. 0.1:4:200"),
    ],
)  # fmt: skip
def test_a_huge_value_is_abridged_in_its_message(args: list[str], start: str, end: str) -> None:
    result = invoke(*args)
    assert result.exit_code == 2
    (line,) = result.stderr.splitlines()
    assert line.startswith(start)
    assert line.endswith(end)
    assert len(line) < 250


def test_the_fix_of_a_huge_value_is_abridged_too() -> None:
    """--q 1_000… (500 zeros) was told to write all 501 digits back."""
    result = invoke("modes", MOTOR, "--q", "1_" + "0" * 500)
    assert result.exit_code == 2
    (line,) = result.stderr.splitlines()
    assert "; write 10000000000000000000000000000000000000000…0000000000 (501 digits) (a " in line
    assert "0" * 100 not in line


def test_rank_by_orders_the_table() -> None:
    out = invoke("modes", MOTOR, "--rank-by", "startup").stdout
    rows = _rows(out)
    assert rows["rank: start-up"] == ["1", "2", "3", "4"]
    assert rows["motion"] == ["discrete", "continuous", "discrete", "continuous"]


def test_modes_options() -> None:
    data = json.loads(
        invoke(
            "modes",
            MOTOR,
            "--format",
            "json",
            "--slip-kappa",
            "4",
            "--stick-kappa",
            "0.5",
            "--q",
            "0.9",
            "--startup-criterion",
            "exact",
            "--direction",
            "negative",
        ).stdout
    )
    assert data["q"] == 0.9
    assert data["startup_criterion"] == "exact"
    assert data["direction"] == "negative"
    assert {m["kappa"] for m in data["modes"]} == {0.5, 4.0}


def test_modes_table_holds_the_modes_to_the_actuator_limits(tmp_path: Path) -> None:
    """A file's actuator limits were only in the JSON: the table named a mode the
    actuator cannot drive as the fastest, and said nothing."""
    text = (ROOT / "motors" / "vertical-lift.yaml").read_text(encoding="utf-8")
    motor = tmp_path / "lift.yaml"
    # continuous slip-slip runs at 1446 Hz, the other modes at 915 Hz and below
    motor.write_text(text.replace("max_frequency: 2 kHz", "max_frequency: 1200 Hz"))
    table = invoke("modes", str(motor)).stdout
    assert (
        "actuator limits: f ≤ 1200 Hz, a_R ≤ 250 m/s^2 (a_R: of the acceleration phase)\n" in table
    )
    assert re.search(r"\n within limits +no: f +yes +yes +yes\n", table), table
    assert "\nfastest:           continuous slip-slip\n" in table
    assert table.endswith("\nfastest within the actuator limits: continuous stick-slip\n")
    assert max(len(line) for line in table.splitlines()[1:]) <= 80
    md = invoke("modes", str(motor), "--format", "markdown").stdout
    assert "| within limits | rank v/t/ς |" in md
    assert "| 1446.12 |" in md
    assert "| no: f | 1/4/1 |" in md
    rows = csv.DictReader(io.StringIO(invoke("modes", str(motor), "--format", "csv").stdout))
    assert [(r["mode"], r["within_max_frequency"], r["within_max_acceleration"]) for r in rows] == [
        ("continuous-slip-slip", "false", "true"), ("continuous-stick-slip", "true", "true"),
        ("discrete-stick-slip", "true", "true"), ("discrete-slip-slip", "true", "true"),
    ]  # fmt: skip
    motor.write_text(text.replace("max_frequency: 2 kHz", "max_frequency: 100 Hz"))
    assert invoke("modes", str(motor)).stdout.endswith("\nno mode is within the actuator limits\n")
    # within them all, the fastest is said once; without limits, nothing is said of them
    assert "within" not in invoke("modes", MOTOR).stdout
    full = invoke("modes", str(ROOT / "motors" / "vertical-lift.yaml")).stdout
    assert "fastest within" not in full
    assert re.search(r"within limits( +yes){4}\n", full)


def _limited_to_its_own_frequency(tmp_path: Path) -> tuple[Path, float, float]:
    """The paper's motor limited to its continuous stick-slip frequency and rod
    acceleration at kappa = 1 written to 6 and 8 digits, each a little below the value:
    1574.7236... Hz against 1574.72 Hz, 123.987725... m/s^2 against 123.98772 m/s^2."""
    from calc.evaluation import evaluate
    from calc.motorfile import load_motor

    result = evaluate(load_motor(MOTOR)).mode("continuous-stick-slip")
    motor = tmp_path / "lim.yaml"
    motor.write_text(
        PAPER_MOTOR.read_text(encoding="utf-8")
        + "actuator:\n  max_frequency: 1574.72 Hz\n  max_acceleration: 123.98772 m/s^2\n",
        encoding="utf-8",
    )
    return motor, result.frequency, result.rod_acceleration


def test_modes_table_writes_a_value_beyond_its_actuator_limit_beyond_it(tmp_path: Path) -> None:
    """A drive frequency of 1574.7236 Hz beyond a max_frequency of 1574.72 Hz was shown
    as 1574.72, the limit, beside 'no: f': it reads beyond it now, in the table and the
    Markdown; values within a limit, or without one, keep their 6 digits."""
    motor, frequency, acceleration = _limited_to_its_own_frequency(tmp_path)
    assert frequency > 1574.72  # the case at hand: beyond the limit, and 6 digits of it
    assert f"{frequency:.6g}" == "1574.72"
    assert acceleration > 123.98772  # beyond too, and its 6 digits read so already
    assert f"{acceleration:.6g}" == "123.988"
    table = invoke("modes", str(motor)).stdout
    assert re.search(r"\n f \[Hz\] +2227\.00 +1574\.724 +749\.868 +1113\.50\n", table), table
    assert re.search(r"\n a_R \[m/s²\] +247\.975 +123\.988 +123\.988 +247\.975\n", table)
    assert re.search(r"\n within limits +no: f, a_R +no: f, a_R +no: a_R +no: a_R\n", table)
    md = invoke("modes", str(motor), "--format", "markdown").stdout
    assert "| 635.032 | 1574.724 | 38.0952 |" in md, md
    assert "| 1574.72 |" not in md
    # without the limits, the same motor's table is as before
    assert re.search(r"\n f \[Hz\] +2227\.00 +1574\.72 +749\.868", invoke("modes", MOTOR).stdout)


def test_modes_table_of_an_actuator_section_that_sets_no_limit(tmp_path: Path) -> None:
    """An actuator section that sets no limit (``actuator: {}``), of which `inertia check`
    says the file states none, was said to hold the modes to limits: 'actuator limits:  (a_R:
    of the acceleration phase)', with nothing before the note, and a row of 'yes'. A limit
    of the frequency alone has no note on a_R."""
    text = (ROOT / "motors" / "vertical-lift.yaml").read_text(encoding="utf-8")
    start, end = text.index("actuator:"), text.index("requirements:")
    motor = tmp_path / "lift.yaml"
    motor.write_text(text[:start] + "actuator: {}\n" + text[end:])
    for output_format in ("table", "markdown"):
        out = invoke("modes", str(motor), "--format", output_format).stdout
        assert "limits" not in out, out
    motor.write_text(text[:start] + "actuator:\n  max_frequency: 2 kHz\n" + text[end:])
    table = invoke("modes", str(motor)).stdout
    assert "\nactuator limits: f ≤ 2 kHz\n" in table
    assert re.search(r"within limits( +yes){4}\n", table)


def test_modes_json_of_an_actuator_section_that_sets_no_limit(tmp_path: Path) -> None:
    """``actuator: {}`` and ``actuator:`` with nothing under it both set no limit, as a file
    without the section does, and give the same JSON: each mode of ``actuator: {}`` had
    "within_limits" with two nulls, where the other two had no such key."""
    text = (ROOT / "motors" / "vertical-lift.yaml").read_text(encoding="utf-8")
    start, end = text.index("actuator:"), text.index("requirements:")
    motor = tmp_path / "lift.yaml"
    outputs = []
    for section in ("", "actuator:\n", "actuator: {}\n"):
        motor.write_text(text[:start] + section + text[end:])
        outputs.append(json.loads(invoke("modes", str(motor), "--format", "json").stdout))
    assert all("within_limits" not in mode for mode in outputs[2]["modes"]), outputs[2]
    assert outputs[0] == outputs[1] == outputs[2]


def test_modes_markdown_names_the_fastest_mode_within_the_actuator_limits(tmp_path: Path) -> None:
    """The Markdown marked the modes beyond the actuator limits, but, unlike the table,
    never named the fastest mode within them, nor said that none is."""
    text = (ROOT / "motors" / "vertical-lift.yaml").read_text(encoding="utf-8")
    motor = tmp_path / "lift.yaml"
    # continuous slip-slip runs at 1446 Hz, the other modes at 915 Hz and below
    motor.write_text(text.replace("max_frequency: 2 kHz", "max_frequency: 1200 Hz"))
    md = invoke("modes", str(motor), "--format", "markdown").stdout
    # by its id, as the rows and the ranking of the Markdown name it, not by its label
    assert md.endswith("\n\nfastest within the actuator limits: continuous-stick-slip\n"), md
    motor.write_text(text.replace("max_frequency: 2 kHz", "max_frequency: 100 Hz"))
    md = invoke("modes", str(motor), "--format", "markdown").stdout
    assert md.endswith("\n\nno mode is within the actuator limits\n"), md
    # within them all, or without limits, the ranking ends it, as in the table
    for within in (ROOT / "motors" / "vertical-lift.yaml", PAPER_MOTOR):
        md = invoke("modes", str(within), "--format", "markdown").stdout
        assert md.splitlines()[-1].startswith("- smoothness "), md


def test_csv_and_markdown() -> None:
    rows = list(csv.DictReader(io.StringIO(invoke("modes", MOTOR, "--format", "csv").stdout)))
    assert rows[0]["mode"] == "continuous-slip-slip"
    assert float(rows[0]["velocity"]) == pytest.approx(0.0683283, rel=1e-6)
    # the paper's motor sets no actuator limits
    assert {(r["within_max_frequency"], r["within_max_acceleration"]) for r in rows} == {("", "")}
    md = invoke("modes", MOTOR, "--format", "markdown").stdout
    assert md.startswith("**Hunstig 2013 test motor**")
    assert "| continuous-slip-slip | 2 | 247.975 |" in md


def test_markdown_shows_the_name_as_written(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A name with Markdown and HTML in it stays text: rendered by a CommonMark parser
    (markdown-it, which rich brings), only the tool's own bold is markup."""
    from markdown_it import MarkdownIt

    name = "**Bold** <b>html</b> | pipe [link](x) a_b_c \\ `code` $x$"
    motor = tmp_path / "m.yaml"
    text = Path(MOTOR).read_text(encoding="utf-8")
    motor.write_text(text.replace("name: Hunstig 2013 test motor", f"name: {json.dumps(name)}"))
    markdown = invoke("modes", str(motor), "--format", "markdown").stdout
    html = MarkdownIt("commonmark").enable("table").render(markdown)
    first = html.split("\n", 1)[0]
    escaped = name.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    assert first == f"<p><strong>{escaped}</strong></p>"
    assert "<table>" in html  # the table is still a table


def test_markdown_shows_the_limits_as_written(tmp_path: Path) -> None:
    """The actuator limits of the header are the file's text, in which a unit may hold '*':
    'a_R ≤ 3000 m*s^-1*s^-1' was rendered as 'm<em>s^-1</em>s^-1'. The table keeps them."""
    from markdown_it import MarkdownIt

    text = (ROOT / "motors" / "focus-drive.yaml").read_text(encoding="utf-8")
    motor = tmp_path / "m.yaml"
    motor.write_text(text.replace("1000 m/s^2", "3000 m*s^-1*s^-1"), encoding="utf-8")
    markdown = invoke("modes", str(motor), "--format", "markdown").stdout
    html = MarkdownIt("commonmark").enable("table").render(markdown)
    assert "<em>" not in html
    assert "a_R ≤ 3000 m*s^-1*s^-1 (a_R: of the acceleration phase)" in html
    assert "inclined at 30 deg: the negative direction differs" in html
    table = invoke("modes", str(motor)).stdout
    assert "actuator limits: f ≤ 4 kHz, a_R ≤ 3000 m*s^-1*s^-1 (a_R" in table


@pytest.mark.parametrize("name", [" Stage A", "Stage A ", "\u3000Stage A\u2003"])
def test_markdown_bolds_a_name_with_space_at_an_end(tmp_path: Path, name: str) -> None:
    """A name that starts or ends with a space (quoted in the file) was written as
    '**Stage A **', which CommonMark does not read as bold: the asterisks were shown."""
    from markdown_it import MarkdownIt

    motor = tmp_path / "m.yaml"
    text = Path(MOTOR).read_text(encoding="utf-8")
    motor.write_text(text.replace("name: Hunstig 2013 test motor", f"name: {json.dumps(name)}"))
    markdown = invoke("modes", str(motor), "--format", "markdown").stdout
    html = MarkdownIt("commonmark").enable("table").render(markdown)
    assert html.split("\n", 1)[0] == "<p><strong>Stage A</strong></p>", html


def test_sweep_csv_and_json() -> None:
    rows = list(csv.DictReader(io.StringIO(invoke("sweep", MOTOR, "--kappa", "0.5:2:4").stdout)))
    assert [(r["kappa"], r["mode"]) for r in rows][:2] == [
        ("0.5", "discrete-stick-slip"),
        ("0.5", "continuous-stick-slip"),
    ]
    data = json.loads(invoke("sweep", MOTOR, "--kappa", "1:3:3", "--format", "json").stdout)
    # kappa = 1 belongs to the stick-slip modes only
    assert [(p["kappa"], p["mode"]) for p in data["points"]][:2] == [
        (1.0, "discrete-stick-slip"),
        (1.0, "continuous-stick-slip"),
    ]
    assert len(data["points"]) == 6
    # START above STOP: the same kappas, the rows in ascending kappa all the same
    down = csv.DictReader(io.StringIO(invoke("sweep", MOTOR, "--kappa", "2:0.5:4").stdout))
    assert [(r["kappa"], r["mode"]) for r in down] == [(r["kappa"], r["mode"]) for r in rows]


@pytest.mark.parametrize("kappa", ["0.2:1.1:10", "1.1:0.2:10"])
def test_sweep_kappas_are_the_doubles_nearest_to_the_even_steps(kappa: str) -> None:
    """numpy's linspace, in floating point, swept 0.2:1.1:10 through 0.30000000000000004
    and 1.0000000000000002, where 0.3 and 1 are meant: the stick-slip modes lacked their
    kappa = 1, which fell to the slip-slip modes."""
    data = json.loads(invoke("sweep", MOTOR, "--kappa", kappa, "--format", "json").stdout)
    points = [(p["kappa"], p["mode"]) for p in data["points"]]
    tenths = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1]
    assert sorted({k for k, _ in points}) == tenths
    at_one = [mode for k, mode in points if k == 1.0]
    assert at_one == ["discrete-stick-slip", "continuous-stick-slip"]


@pytest.mark.parametrize("kappa", ["1e-3:1e3:7", "1e3:1e-3:7"])
def test_a_log_sweep_steps_through_the_powers_of_ten(kappa: str) -> None:
    """Over decades, --spacing log gives each decade its point, and kappa = 1 goes to the
    stick-slip modes alone; evenly spaced, 1e-3:1e3:7 had a single stick-slip kappa."""
    args = ("sweep", MOTOR, "--kappa", kappa, "--format", "json", "--spacing", "log")
    points = [(p["kappa"], p["mode"]) for p in json.loads(invoke(*args).stdout)["points"]]
    assert sorted({k for k, _ in points}) == [1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3]
    assert [mode for k, mode in points if k == 1.0] == [
        "discrete-stick-slip",
        "continuous-stick-slip",
    ]


@pytest.mark.parametrize(
    ("start", "stop", "count"),
    [
        ("1e-3", "1e3", 7),
        ("0.05", "4", 80),
        ("4", "0.05", 9),
        ("1e-12", "1e12", 101),
        ("2", "3", 2),
    ],
)
def test_log_swept_kappas_are_the_doubles_nearest_to_the_geometric_steps(
    start: str, stop: str, count: int
) -> None:
    """Against the same steps by another formula, exp((1 - t) ln START + t ln STOP), in 120
    digits: equal to the last bit (doubles lie 1e-16 apart, and the 60 digits of
    log_spaced miss the exact step by 1e-59 relative, so only a step within 1e-59 of a
    midpoint between two doubles could round apart: none of these). And numpy's
    geomspace, in floating point: it takes powers of logs of kappa rounded over the range,
    so its error grows as the range's largest |ln kappa| ulp (27 at 1e12 and at 1e-12,
    13 at kappa = 1 between them); within twice that and 1 more."""
    import decimal

    import numpy as np

    from calc.cli.query import log_spaced

    with decimal.localcontext(prec=120):
        low, high = decimal.Decimal(start).ln(), decimal.Decimal(stop).ln()
        exact = [((low * (count - 1 - i) + high * i) / (count - 1)).exp() for i in range(count)]
    kappas = np.array(log_spaced(start, stop, count))
    assert list(kappas) == [float(x) for x in exact]
    geometric = np.geomspace(float(start), float(stop), count)
    ulps = np.abs(geometric - kappas) / kappas / 2**-52
    assert ulps.max() <= 2 * np.abs(np.log(kappas)).max() + 1


# 1 + 2**-53, written out: the midpoint between the doubles 1 and 1.0000000000000002
MIDPOINT = "1.00000000000000011102230246251565404236316680908203125"


@pytest.mark.parametrize(
    ("start", "stop", "count"),
    [
        ("0.2", "1.1", 10),
        ("+.5", "1.", 7),
        ("4E0", "1e-1", 13),
        ("1e-12", "1e12", 7),
        # the middle step is 1.5e-70 past the midpoint, so the nearest double is the upper
        # one; rounded to 60 digits first, it fell on the midpoint, and then to the even 1
        (MIDPOINT, MIDPOINT + "0" * 15 + "3", 3),
    ],
)
def test_swept_kappas_are_the_nearest_doubles_exactly(start: str, stop: str, count: int) -> None:
    from fractions import Fraction

    from calc.cli.query import evenly_spaced

    first, last = Fraction(start), Fraction(stop)
    exact = [first + (last - first) * Fraction(i, count - 1) for i in range(count)]
    assert evenly_spaced(start, stop, count) == [float(x) for x in exact]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["modes", MOTOR, "--q", "1.5"], "inertia modes: --q: 1.5 is out of range"),
        (
            ["modes", MOTOR, "--slip-kappa", "0.5"],
            "inertia modes: --slip-kappa: 0.5 is out of range; slip-slip",
        ),
        (
            ["modes", MOTOR, "--stick-kappa", "2"],
            "inertia modes: --stick-kappa: 2 is out of range; stick-slip",
        ),
        (  # not '1 is out of range': the digits that make it more than 1
            ["modes", MOTOR, "--stick-kappa", "1.0000000001"],
            "inertia modes: --stick-kappa: 1.0000000001 is out of range; stick-slip",
        ),
        (  # read as a motor file reads a number: not as the 0 it rounds to, nor as 25
            ["modes", MOTOR, "--stick-kappa", "1e-1000"],
            "inertia modes: --stick-kappa: '1e-1000' is too small to compute with (it is 0)",
        ),
        (  # a quantity likewise: positive as written, 0 only in SI units (not 'must be
            # positive', as it said)
            ["study", MOTOR, "--max-frequency", "1e-400Hz"],
            "inertia study: --max-frequency: '1e-400Hz' is too small to compute with (it is 0 "
            "in SI units)",
        ),
        (  # and without its unit: not 'must be positive' either, as 0 rounds, but what
            # any positive number without a unit is told
            ["study", MOTOR, "--max-frequency", "1e-400"],
            "inertia study: --max-frequency: '1e-400' has no unit; write it with one",
        ),
        (
            ["size", MOTOR, "--target-velocity", "1e-390 mm/s"],
            "inertia size: --target-velocity: '1e-390 mm/s' is too small to compute with (it "
            "is 0 in SI units)",
        ),
        (
            ["modes", MOTOR, "--slip-kappa", "2_5"],
            "inertia modes: --slip-kappa: '2_5' is not a number; write 25 (a number has no "
            "underscores)",
        ),
        (
            ["size", MOTOR, "--target-velocity", "50 mm/s", "--min-smoothness", "0x10"],
            "inertia size: --min-smoothness: expected a number in decimal, such as 1.5, not "
            "'0x10'",
        ),
        (
            ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "two-sine",
             "--ratio", "1e400"],
            "inertia simulate: --ratio: '1e400' is too large to compute with (it is inf)",
        ),
        (["modes", MOTOR, "--direction", "up"], "inertia modes: --direction: 'up' is not one of"),
        (["modes", MOTOR, "--format", "xml"], "inertia modes: --format: 'xml' is not one of"),
        (["modes", "missing.yaml"], "missing.yaml: no such file; check the path"),
        (["modes", "-"], "-: standard input is not read; give the motor file's path"),
        (["datasheet", "-"], "-: standard input is not read; give the motor file's path"),
        (["modes"], "inertia modes: MOTOR.yaml: is required"),
        (["sweep", MOTOR, "--kappa", "1:2"], "inertia sweep: --kappa: '1:2' is not START:STOP:N"),
        (["sweep", MOTOR, "--kappa", "1::2"], "inertia sweep: --kappa: '1::2' is not START:STOP:N"),
        # which part is wrong, where it said 'START and STOP must be finite and N >= 1'
        (["sweep", MOTOR, "--kappa", "1:nan:5"], "inertia sweep: --kappa: '1:nan:5': STOP "
         "'nan' is not a finite number; kappas are finite, e.g. 0.1:4:200"),
        (["sweep", MOTOR, "--kappa", "-inf:2:5"], "inertia sweep: --kappa: '-inf:2:5': START "
         "'-inf' is not a finite number"),
        (["sweep", MOTOR, "--kappa", "1:2:0"], "inertia sweep: --kappa: '1:2:0': N is at "
         "least 1 (kappas swept from START to STOP), not 0"),
        (
            ["sweep", MOTOR, "--kappa", "0:2:5"],
            "inertia sweep: --kappa: '0:2:5': START '0' is out of range; kappa must be positive "
            "(stick-slip 1e-12 < kappa <= 1, slip-slip 1 < kappa <= 1e12)",
        ),
        # which of START and STOP is out of range, as a kappa that is not finite is named
        (["sweep", MOTOR, "--kappa", "0.5:1e-13:5"], "inertia sweep: --kappa: '0.5:1e-13:5': "
         "STOP '1e-13' is out of range; kappa must be more than 1e-12"),
        (["sweep", MOTOR, "--kappa", "0.5:-2:5"], "'0.5:-2:5': STOP '-2' is out of range; "
         "kappa must be positive"),
        # why, in the words of calc.sweep, which said more of it
        (["sweep", MOTOR, "--kappa", "1:2e12:5"], "inertia sweep: --kappa: '1:2e12:5': STOP "
         "'2e12' is out of range; kappa must be at most 1e12 (far beyond, p_q is no longer "
         "exact in double precision, and from about 3e18 on it no longer fits a 64-bit "
         "integer)"),
        (
            ["sweep", MOTOR, "--kappa", "0.1:2:100000000000"],
            "inertia sweep: --kappa: '0.1:2:100000000000': N is at most 100000",
        ),
        (  # read as --stick-kappa reads a number: not as the sweep from 10, nor over 40
            ["sweep", MOTOR, "--kappa", "1_0:2:3"],
            "inertia sweep: --kappa: '1_0:2:3': '1_0' is not a number; write 10 (a number has "
            "no underscores)",
        ),
        (
            ["sweep", MOTOR, "--kappa", "0.5:2:4_0"],
            "inertia sweep: --kappa: '0.5:2:4_0': N is a whole number in decimal, such as 200, "
            "not '4_0'; write 40",
        ),
        # the N meant that the sweep refuses is said to be out of range, as an option's
        # number meant is, not written as the fix only to be refused next
        (["sweep", MOTOR, "--kappa", "0.1:4:1e6"], "inertia sweep: --kappa: '0.1:4:1e6': N is "
         "a whole number in decimal, such as 200, not '1e6'; write 1000000, though 1000000 is "
         "out of range: N is at most 100000"),
        (["sweep", MOTOR, "--kappa", "0.1:4:0.0"], "not '0.0'; write 0, though 0 is out of "
         "range: N is at least 1"),
        (["sweep", MOTOR, "--kappa", "0.5:2:\uff11"], "not '\uff11'; write 1 (a number is "
         "written in the digits 0-9), though 1 is out of range: one kappa cannot span START "
         "to STOP, so N is at least 2"),
        (  # it would sweep START alone
            ["sweep", MOTOR, "--kappa", "0.5:2:1"],
            "inertia sweep: --kappa: '0.5:2:1': one kappa cannot span START to STOP; give N >= "
            "2, or 0.5:0.5:1 for START alone",
        ),
        (  # it swept 5 three times over: each mode's row of kappa = 5 given thrice
            ["sweep", MOTOR, "--kappa", "5:5:3"],
            "inertia sweep: --kappa: '5:5:3': START and STOP are both 5, so all 3 kappas would "
            "be 5, each row given 3 times; give 5:5:1 for START alone, or a STOP other than START",
        ),
        (["sweep", MOTOR, "--kappa", "1:1.00000000000000001:2"], "START and STOP are both 1 "
         "in double precision, so all 2 kappas would be 1"),
        (["sweep", MOTOR, "--kappa", "0.5:0.5:2.0"], "not '2.0'; write 2, though 2 is out of "
         "range: START and STOP are one kappa, so N is 1"),
        # the middle step, 1 + 2**-53, is the double 1, as START is: its rows came twice
        (["sweep", MOTOR, "--kappa", "1:1.0000000000000002:3"], "inertia sweep: --kappa: "
         "'1:1.0000000000000002:3': the 3 kappas from START to STOP are closer together than "
         "double precision tells apart, so kappa = 1 would come twice, and its rows with it; "
         "give a smaller N"),
        (  # Arabic-Indic digits, which float() and int() take
            ["sweep", MOTOR, "--kappa", "\u0661:2:\u0664"],
            "inertia sweep: --kappa: '\u0661:2:\u0664': expected a number in decimal",
        ),
        (
            ["sweep", MOTOR, "--kappa", "1e-1000:1:2"],
            "inertia sweep: --kappa: '1e-1000:1:2': '1e-1000' is too small to compute with (it "
            "is 0)",
        ),
        (  # read as 1e-12, which is refused: said so, not "kappa must be more than 1e-12"
            ["sweep", MOTOR, "--kappa", "1.00000000000000000001e-12:1:2"],
            "inertia sweep: --kappa: '1.00000000000000000001e-12:1:2': "
            "1.00000000000000000001e-12 is 1e-12 in double precision, which is out of range: "
            "a swept kappa needs 1e-12 < kappa <= 1e12; the nearest number taken is "
            "1.0000000000000002e-12",
        ),
        (["mdoes", MOTOR], "inertia: mdoes: no such command; did you mean 'modes'?"),
        (["bogus"], "inertia: bogus: no such command (see 'inertia --help')"),
        # near as an option is near: in any case, and what it abbreviates (typer's were
        # near by their case alone, and offered none for 'MODES', 'sim' or 'st')
        (["MODES", MOTOR], "inertia: MODES: no such command; did you mean 'modes'? (see"),
        (["sim", MOTOR], "inertia: sim: no such command; did you mean 'simulate'? (see"),
        (["st", MOTOR], "inertia: st: no such command; did you mean 'study'? (see"),
        # the value as written, not as click's repr() quotes it ('a\\b', "it's", '\udcff')
        (["mo\\des"], "inertia: mo\\des: no such command; did you mean 'modes'? (see"),
        (["it's"], "inertia: it's: no such command (see 'inertia --help')"),
        (["mo\udcffdes"], "inertia: mo\ufffddes: no such command; did you mean 'modes'?"),
        (["modes", MOTOR, "--format", "a\\b"], "inertia modes: --format: 'a\\b' is not one of "
         "'table', 'json', 'csv', 'markdown' (see 'inertia modes --help')"),
        (["modes", MOTOR, "--direction", "it's"], "inertia modes: --direction: 'it's' is not "
         "one of 'positive', 'negative' (see"),
        (["modes", MOTOR, "--format", "js\udcffon"], "inertia modes: --format: 'js\ufffdon' is "
         "not one of"),
        (["modes", MOTOR, "--format", "\x1b[2J"], "inertia modes: --format: '\\x1b[2J' is not "
         "one of"),
        ([""], "inertia: COMMAND: is empty; give a value"),  # an unset "$CMD"
        (["modes", MOTOR, "a", "b"], "inertia modes: a b: more arguments than the command takes"),
        (["datasheet", MOTOR, "--force=yes"], "inertia datasheet: --force: takes no value"),
        (["modes", MOTOR, "--q", "abc"], "inertia modes: --q: expected a number"),
        (["modes", MOTOR, "--q"], "inertia modes: --q: needs a value (see 'inertia modes --help')"),
        (["simulate", MOTOR], "inertia simulate: --mode: is required; one of "
         "discrete-stick-slip, continuous-stick-slip, discrete-slip-slip, continuous-slip-slip"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "x"],
         "inertia simulate: --periods: expected a whole number in decimal, such as 20, not 'x'"),
        # whole numbers read as a file reads them, not as Python's int (10, 40) and typer (2)
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "1_0"],
         "--periods: expected a whole number in decimal, such as 20, not '1_0'; write 10 (a "
         "number has no underscores)"),
        (["datasheet", MOTOR, "--jobs", "0_2"], "--jobs: expected a whole number in decimal, "
         "such as 2, not '0_2'; write 2 (a number has no underscores)"),
        # a comma, as a file is told of it
        (["modes", MOTOR, "--q", "0,99"], "inertia modes: --q: expected a number in decimal, "
         "such as 0.99, not '0,99'; write 0.99 (a decimal point, not a comma) (see"),
        (["modes", MOTOR, "--slip-kappa", "1,500"], "--slip-kappa: expected a number in "
         "decimal, such as 2.0, not '1,500'; write 1.500 or 1500 (a decimal point, not a "
         "comma, and none between thousands) (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "1,000"],
         "--periods: expected a whole number in decimal, such as 20, not '1,000'; write 1000 "
         "(no commas between thousands) (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "1,5"],
         "--periods: expected a whole number in decimal, such as 20, not '1,5' (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--samples", "2.0"],
         "--samples: expected a whole number in decimal, such as 200, not '2.0'; write 2 (see"),
        (["study", MOTOR, "--max-frequency", "2kHz", "--max-harmonics", "1e1"],
         "--max-harmonics: expected a whole number in decimal, such as 10, not '1e1'; write 10 "),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "fourier",
          "--harmonics", "\u0665"],
         "--harmonics: expected a whole number in decimal, such as 5, not '\u0665'; write 5 "
         "(a number is written in the digits 0-9) (see"),
        (["modes", MOTOR, "--slip-kappa", "\uff12.\uff15"], "--slip-kappa: expected a number "
         "in decimal, such as 2.0, not '\uff12.\uff15'; write 2.5 (a number is written in the "
         "digits 0-9) (see"),  # full-width digits
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "\u20135"],
         "--periods: expected a whole number in decimal, such as 20, not '\u20135'; write -5 "
         "(a minus is the ASCII '-', not U+2013 EN DASH), though -5 is out of range: at least "
         "1 period (see"),
        (["modes", MOTOR, "--q", "\u22120.99"], "--q: expected a number in decimal, such as "
         "0.99, not '\u22120.99'; write -0.99 (a minus is the ASCII '-', not U+2212 MINUS "
         "SIGN), though -0.99 is out of range"),
        # a percentage, as a file is told of it
        (["modes", MOTOR, "--q", "99%"], "inertia modes: --q: expected a number in decimal, "
         "such as 0.99, not '99%'; write 0.99 for 99% (see"),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--min-smoothness", "150 percent"],
         "--min-smoothness: expected a number in decimal, such as 1.5, not '150 percent'; "
         "write 1.5 for 150 percent (see"),
        # a number meant that the option's range refuses is said to be out of range, as a
        # file's is, not written as the fix only to be refused next
        (["modes", MOTOR, "--stick-kappa", "1,5"], "--stick-kappa: expected a number in "
         "decimal, such as 1.0, not '1,5'; write 1.5 (a decimal point, not a comma), though "
         "1.5 is out of range: stick-slip modes need 1e-12 < kappa <= 1 (see"),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--slip-kappa", "0,5"], "--slip-kappa: "
         "expected a number in decimal, such as 2.0, not '0,5'; write 0.5 (a decimal point, "
         "not a comma), though 0.5 is out of range: slip-slip modes need 1 < kappa <= 1e12 "
         "(see"),
        # of two readings, the one the range refuses is said to be out of range
        (["modes", MOTOR, "--slip-kappa", "1,000"], "--slip-kappa: expected a number in "
         "decimal, such as 2.0, not '1,000'; write 1.000 or 1000 (a decimal point, not a "
         "comma, and none between thousands), though 1.000 is out of range: slip-slip modes "
         "need 1 < kappa <= 1e12 (see"),
        (["modes", MOTOR, "--stick-kappa", "1,000"], "--stick-kappa: expected a number in "
         "decimal, such as 1.0, not '1,000'; write 1.000 or 1000 (a decimal point, not a "
         "comma, and none between thousands), though 1000 is out of range: stick-slip modes "
         "need 1e-12 < kappa <= 1 (see"),
        (["modes", MOTOR, "--stick-kappa", "150%"], "--stick-kappa: expected a number in "
         "decimal, such as 1.0, not '150%'; write 1.5 for 150%, though 1.5 is out of range: "
         "stick-slip modes need 1e-12 < kappa <= 1 (see"),
        (["modes", MOTOR, "--q", "\uff15"], "--q: expected a number in decimal, such as 0.99, "
         "not '\uff15'; write 5 (a number is written in the digits 0-9), though 5 is out of "
         "range: the start-up threshold needs 0 < q < 1 (e.g. 0.99), since continuous "
         "slip-slip only approaches its steady velocity (see"),
        (["modes", MOTOR, "--q", "9_9"], "--q: '9_9' is not a number; write 99 (a number has "
         "no underscores), though 99 is out of range: the start-up threshold needs 0 < q < 1"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "1e6"],
         "--periods: expected a whole number in decimal, such as 20, not '1e6'; write "
         "1000000, though 1000000 is out of range: at most 100000 periods are simulated (see"),
        # of 20 digits or more, no number to write, but the range is said
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "1e20"],
         "--periods: expected a whole number in decimal, such as 20, not '1e20', and 1e20 is "
         "out of range: at most 100000 periods are simulated (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--samples", "1,000,000"],
         "--samples: expected a whole number in decimal, such as 200, not '1,000,000'; write "
         "1000000 (no commas between thousands), though 1000000 is out of range: at most "
         "10000 samples per period (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "fourier",
          "--harmonics", "\uff10"], "--harmonics: expected a whole number in decimal, such as "
         "5, not '\uff10'; write 0 (a number is written in the digits 0-9), though 0 is out "
         "of range: the Fourier series needs at least 1 harmonic, and at most 100 (see"),
        (["study", MOTOR, "--max-frequency", "2kHz", "--max-harmonics", "1_000"],
         "--max-harmonics: expected a whole number in decimal, such as 10, not '1_000'; "
         "write 1000 (a number has no underscores), though 1000 is out of range: at most 100 "
         "harmonics (see"),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--min-smoothness", "\uff10"],
         "--min-smoothness: expected a number in decimal, such as 1.5, not '\uff10'; write 0 "
         "(a number is written in the digits 0-9), though 0 is out of range: a target must be "
         "positive and finite (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "two-sine",
          "--ratio", "2_000_000"], "--ratio: '2_000_000' is not a number; write 2000000 (a "
         "number has no underscores), though 2000000 is out of range: must be positive, at "
         "most 1e6 (see"),
        # beyond a border that double precision rounds onto: not '1 is out of range'
        (["modes", MOTOR, "--slip-kappa", "1.00000000000000001"], "--slip-kappa: "
         "1.00000000000000001 is 1 in double precision, which is out of range: slip-slip modes "
         "need 1 < kappa <= 1e12; the nearest number taken is 1.0000000000000002 (see"),
        (["modes", MOTOR, "--q", "0.99999999999999999"], "--q: 0.99999999999999999 is 1 in "
         "double precision, which is out of range: the start-up threshold needs 0 < q < 1 "
         "(e.g. 0.99), since continuous slip-slip only approaches its steady velocity; the "
         "nearest number taken is 0.9999999999999999 (see"),
        # beside the border on the side refused, as written too: not 'is 1 in double precision'
        (["modes", MOTOR, "--q", "1.00000000000000001"], "inertia modes: --q: 1 is out of "
         "range; the start-up threshold needs 0 < q < 1"),
        (["modes", MOTOR, "--stick-kappa", "0.99999999999999999e-12"], "inertia modes: "
         "--stick-kappa: 1e-12 is out of range; stick-slip modes need 1e-12 < kappa <= 1"),
        (["modes", MOTOR, "--slip-kappa", "1.0"],  # as written: said as before
         "inertia modes: --slip-kappa: 1 is out of range; slip-slip modes need 1 < kappa"),
        (["--versio", "modes", MOTOR],  # the root's
         "inertia: --versio: no such option; did you mean --version?"),
        # an option of other commands: they are named, where click offered the nearest of
        # this one's by spelling ('did you mean --force?')
        (["study", MOTOR, "--mode", "x"], "inertia study: --mode: no such option of inertia "
         "study; it is an option of inertia simulate and inertia size (see 'inertia study "
         "--help')"),
        (["check", MOTOR, "--jobs", "2"], "inertia check: --jobs: no such option of inertia "
         "check; it is an option of inertia datasheet (see"),
        # named as --help lists them (datasheet before new); one of the root's, where to go
        (["modes", MOTOR, "-o", "x"], "inertia modes: -o: no such option of inertia modes; "
         "it is an option of inertia datasheet and inertia new (see"),
        (["study", MOTOR, "--version"], "inertia study: --version: no such option of "
         "inertia study; it is an option of inertia itself, written before the command "
         "('inertia --version') (see"),
        # misspelt, where the command has none near it: the nearest of the others' (click
        # said only 'no such option'), or of the root's
        (["study", MOTOR, "--mod", "x"], "inertia study: --mod: no such option of inertia "
         "study; did you mean --mode, an option of inertia simulate and inertia size? (see "
         "'inertia study --help')"),
        (["modes", MOTOR, "--versio"], "inertia modes: --versio: no such option of inertia "
         "modes; did you mean --version, an option of inertia itself, written before the "
         "command ('inertia --version')? (see"),
        # near one of its own: click's own suggestion, not another command's
        (["simulate", MOTOR, "--mod", "x"], "inertia simulate: --mod: no such option; did "
         "you mean --mode? (see"),
        (["modes", MOTOR, "--q x"],  # a space within the option's name
         "inertia modes: --q x: no such option; did you mean --q?"),
        (["modes", MOTOR, "--- x"], "inertia modes: --- x: no such option (see 'inertia"),
        # near by spelling without the dashes, which every long option shares: '--bogus'
        # was offered datasheet's --jobs, '--x' and '--f' --q; and in any case
        (["modes", MOTOR, "--bogus"], "inertia modes: --bogus: no such option (see 'inertia "
         "modes --help')"),
        (["modes", MOTOR, "--x", "1"], "inertia modes: --x: no such option (see"),
        (["modes", MOTOR, "--sk", "1"], "inertia modes: --sk: no such option (see"),
        (["modes", MOTOR, "--FORMAT", "json"], "inertia modes: --FORMAT: no such option; did "
         "you mean --format? (see"),
        # a short name that is a long one of the command's: not 'did you mean --q, an option
        # of inertia sweep, ...', which modes has too
        (["modes", MOTOR, "-q", "0.9"], "inertia modes: -q: no such option; did you mean "
         "--q? (see"),
        # nearest first (click sorted them by name), one name of an option ('--help', not
        # '-h' too), and an abbreviation of one or of several
        (["modes", MOTOR, "--stick_kappa", "1"], "inertia modes: --stick_kappa: no such "
         "option; did you mean --stick-kappa, --slip-kappa? (see"),
        (["modes", MOTOR, "--he"], "inertia modes: --he: no such option; did you mean --help? "
         "(see"),
        (["modes", MOTOR, "--dir", "negative"], "inertia modes: --dir: no such option; did "
         "you mean --direction? (see"),
        (["study", MOTOR, "--max", "1"], "inertia study: --max: no such option; did you mean "
         "--max-frequency, --max-harmonics? (see"),
        (["modes", MOTOR, "--out", "x"], "inertia modes: --out: no such option of inertia "
         "modes; did you mean --output, an option of inertia datasheet and inertia new? (see"),
        # what the user wrote is shown escaped, as in every message: an escape sequence
        # would colour the terminal, U+202E reverse the line, a line break split it
        (["modes", MOTOR, "--q", "\x1b[31m1"], "inertia modes: --q: expected a number in "
         "decimal, such as 0.99, not '\\x1b[31m1' (see 'inertia modes --help')"),
        (["modes", MOTOR, "--stick-kappa", "1\n2"], "--stick-kappa: expected a number in "
         "decimal, such as 1.0, not '1\\n2' (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "3\u202e"],
         "--periods: expected a whole number in decimal, such as 20, not '3\\u202e' (see"),
        (["datasheet", MOTOR, "--format", ","],
         "inertia datasheet: --format: ',' names no format; give html, pdf or html,pdf"),
        # an option given twice: click kept the last alone, in silence (only the PDF, 60 mm/s)
        (["datasheet", MOTOR, "--format", "html", "--format", "pdf"],
         "inertia datasheet: --format: is given twice; give it once (the second would "
         "silently replace the first)"),
        (["size", MOTOR, "--target-velocity", "50mm/s", "--target-velocity=60mm/s"],
         "inertia size: --target-velocity: is given twice; give it once"),
        (["datasheet", MOTOR, "-o", "a", "--output", "b"], "inertia datasheet: --output: is "
         "given twice"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--mode", "discrete-slip-slip"],
         "inertia simulate: --mode: is given twice"),
        # a short option joined to its value, once or both times
        (["datasheet", MOTOR, "-j2", "-j1"], "inertia datasheet: --jobs: is given twice"),
        # a long option written with one '-': click refused '-f', which was not written,
        # and took '-output out' for -o with the value 'utput', and wrote a folder 'utput'
        (["modes", MOTOR, "-format", "json"], "inertia modes: -format: is read as short "
         "options (-f first), as a word with one '-' is; a long option has two: write "
         "--format"),
        (["simulate", MOTOR, "-mode=discrete-stick-slip"], "inertia simulate: -mode: is read "
         "as short options (-m first), as a word with one '-' is; a long option has two: "
         "write --mode=discrete-stick-slip"),
        (["datasheet", MOTOR, "-output", "out"], "inertia datasheet: -output: is read as -o "
         "with the value 'utput', as a word with one '-' is; a long option has two: write "
         "--output (or -o utput, should that be the value)"),
        # '-help' too, which starts with a short switch, -h: click said '-e: no such option'
        (["modes", MOTOR, "-help"], "inertia modes: -help: is read as short options (-h "
         "first), as a word with one '-' is; a long option has two: write --help"),
        # and inertia's own, before the command: click said '-v: no such option'
        (["-version"], "inertia: -version: is read as short options (-v first), as a word "
         "with one '-' is; a long option has two: write --version"),
        (["-help", "modes"], "inertia: -help: is read as short options (-h first), as a word "
         "with one '-' is; a long option has two: write --help"),
        # one of another command, or of inertia itself: click said '-m: no such option'
        (["study", MOTOR, "-mode", "x"], "inertia study: -mode: no such option of inertia "
         "study, and a long option has two '-': --mode is an option of inertia simulate and "
         "inertia size"),
        (["modes", MOTOR, "-jobs=2"], "inertia modes: -jobs: no such option of inertia modes, "
         "and a long option has two '-': --jobs is an option of inertia datasheet"),
        (["study", MOTOR, "-version"], "inertia study: -version: no such option of inertia "
         "study, and a long option has two '-': --version is an option of inertia itself, "
         "written before the command ('inertia --version')"),
        (["study", MOTOR, "-bogus"], "inertia study: -b: no such option (see"),
        # one that begins with the letter of a switch of the command, -h: click read -h,
        # then said '-a: no such option'
        (["study", MOTOR, "-harmonics", "5"], "inertia study: -harmonics: no such option of "
         "inertia study, and a long option has two '-': --harmonics is an option of inertia "
         "simulate"),
        # and before the command, where click said '-m: no such option of inertia'
        (["-mode", "modes", MOTOR], "inertia: -mode: no such option of inertia, and a long "
         "option has two '-': --mode is an option of inertia simulate and inertia size"),
        (["-harmonics"], "inertia: -harmonics: no such option of inertia, and a long option "
         "has two '-': --harmonics is an option of inertia simulate"),
        # after a value that looks like an option or like '--' ('-o -o' names a folder
        # '-o', '-o --' one named '--'), what follows is read as options again
        (["datasheet", MOTOR, "-o", "-o", "-j2", "-j1"], "inertia datasheet: --jobs: is "
         "given twice"),
        (["datasheet", MOTOR, "-o", "-o", "-o", "x"], "inertia datasheet: --output: is given "
         "twice"),
        (["datasheet", MOTOR, "-o", "--", "-j2", "-j1"], "inertia datasheet: --jobs: is given "
         "twice"),
        (["datasheet", MOTOR, "-oa", "--output=b"], "inertia datasheet: --output: is given "
         "twice"),
        # a value left out before another long option of the command: click took that
        # option for the value, then refused '3' as "more arguments than the command takes"
        (["simulate", MOTOR, "--mode", "continuous-slip-slip", "--kappa", "--periods", "3"],
         "inertia simulate: --kappa: needs a value, and --periods after it is an option of "
         "its own; give the value before --periods (or write --kappa=--periods, should that "
         "be the value)"),
        (["datasheet", MOTOR, "-o", "--force"], "inertia datasheet: -o: needs a value, and "
         "--force after it is an option of its own; give the value before --force (or write "
         "--output=--force, should that be the value)"),
        # --help after it is read as the value, as before, to be told the choices
        (["simulate", MOTOR, "--mode", "--help"], "inertia simulate: --mode: '--help' is not "
         "one of"),
        # a misspelt choice is offered those near it as a misspelt option is: in any case,
        # what it abbreviates, nearest first; none where none is near ('speed')
        (["modes", MOTOR, "--format", "jsn"], "inertia modes: --format: 'jsn' is not one of "
         "'table', 'json', 'csv', 'markdown'; did you mean 'json'? (see 'inertia modes --help')"),
        (["modes", MOTOR, "--direction", "neg"], "inertia modes: --direction: 'neg' is not one "
         "of 'positive', 'negative'; did you mean 'negative'? (see"),
        (["modes", MOTOR, "--rank-by", "smooth"], "'velocity', 'startup', 'smoothness'; did you "
         "mean 'smoothness'? (see"),
        (["modes", MOTOR, "--rank-by", "speed"], "'velocity', 'startup', 'smoothness' (see"),
        (["modes", MOTOR, "--startup-criterion", "EXAC"], "inertia modes: --startup-criterion: "
         "'EXAC' is not one of 'paper', 'exact'; did you mean 'exact'? (see"),
        (["simulate", MOTOR, "--mode", "cont"], "inertia simulate: --mode: 'cont' is not one of "
         "'discrete-stick-slip', 'continuous-stick-slip', 'discrete-slip-slip', "
         "'continuous-slip-slip'; did you mean 'continuous-stick-slip', 'continuous-slip-slip'? "
         "(see 'inertia simulate --help')"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "two_sine"],
         "'fourier', 'two-sine'; did you mean 'two-sine'? (see"),
        (["simulate", MOTOR, "--mode", "discrete-stick-slip", "--format", "JSN"],
         "inertia simulate: --format: 'JSN' is not one of 'table', 'json', 'csv'; did you mean "
         "'json'? (see"),
        (["study", MOTOR, "--format", "cvs"], "inertia study: --format: 'cvs' is not one of "
         "'table', 'json', 'csv'; did you mean 'csv'? (see"),
        (["sweep", MOTOR, "--spacing", "lin"], "inertia sweep: --spacing: 'lin' is not one of "
         "'linear', 'log'; did you mean 'linear'? (see"),
        # a choice it spells out: difflib finds 'log' too far from 'logarithmic'
        (["sweep", MOTOR, "--spacing", "logarithmic"], "inertia sweep: --spacing: "
         "'logarithmic' is not one of 'linear', 'log'; did you mean 'log'? (see"),
        (["modes", MOTOR, "--format", "jsonl"], "'markdown'; did you mean 'json'? (see"),
        (["sweep", MOTOR, "--format", "jsno"], "inertia sweep: --format: 'jsno' is not one of "
         "'json', 'csv'; did you mean 'json'? (see"),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--vary", "contact-force"], "inertia "
         "size: --vary: 'contact-force' is not one of 'kappa', 'stroke', 'contact_force', "
         "'slider_mass'; did you mean 'contact_force'? (see"),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--mode", "al"], "'continuous-slip-slip'"
         "; did you mean 'all'? (see"),
        (["size", MOTOR, "--target-velocity", "5mm/s", "--format", "jso"], "'table', 'json'; "
         "did you mean 'json'? (see"),
        (["check", MOTOR, "--format", "junt"], "inertia check: --format: 'junt' is not one of "
         "'text', 'json', 'junit', 'github'; did you mean 'junit'? (see 'inertia check --help')"),
        # datasheet's list of formats likewise, offered whole: the list it means
        (["datasheet", MOTOR, "--format", "htm"], "inertia datasheet: --format: 'htm' is not "
         "a datasheet format; give html, pdf or html,pdf; did you mean 'html'?"),
        (["datasheet", MOTOR, "--format", "htm,pdf"], "inertia datasheet: --format: 'htm' is "
         "not a datasheet format; give html, pdf or html,pdf; did you mean 'html,pdf'?"),
    ],
)  # fmt: skip
def test_bad_input_is_one_line_exit_2(
    args: list[str], message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)  # where a datasheet without -o would go
    result = invoke(*args)
    assert result.exit_code == 2
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert message in lines[0]
    assert "Traceback" not in result.stderr
    assert list(tmp_path.iterdir()) == []  # nothing written


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["datasheet", MOTOR, "-o=out"], "inertia datasheet: -o: a short option takes what "
         "follows it, '=' included, as its value ('=out'); write -o out or --output=out"),
        (["datasheet", MOTOR, "-j=2", "-o", "out"], "inertia datasheet: -j: a short option "
         "takes what follows it, '=' included, as its value ('=2'); write -j 2 or --jobs=2"),
        (["new", "Lab", "-o=my lab.yaml"], "inertia new: -o: a short option takes what follows "
         "it, '=' included, as its value ('=my lab.yaml'); write -o 'my lab.yaml' or "
         "--output='my lab.yaml'"),
    ],
)  # fmt: skip
def test_a_short_option_joined_by_equals_is_refused(
    args: list[str], message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """click takes '=out' of '-o=out' as the value: a folder '=out', a file '=my lab.yaml'."""
    monkeypatch.chdir(tmp_path)
    result = invoke(*args)
    assert (result.exit_code, result.stdout, result.stderr) == (2, "", message + "\n")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "args",
    [
        ["modes", MOTOR, "--format", "JSN"],
        ["modes", MOTOR, "--direction", "neg"],
        ["modes", MOTOR, "--format", "json x"],  # offered 'json', which it names first
        ["modes", MOTOR, "--format", "-json"],
        ["sweep", MOTOR, "--kappa", "1:2:2", "--spacing", "lin"],
        ["simulate", MOTOR, "--periods", "2", "--mode", "cont"],
        ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "2", "--signal",
         "two_sine"],
        ["size", MOTOR, "--target-velocity", "5mm/s", "--vary", "contact-force"],
        ["size", MOTOR, "--target-velocity", "5mm/s", "--mode", "al"],
        ["check", MOTOR, "--format", "JUNT"],
    ],
)  # fmt: skip
def test_a_choice_offered_for_a_misspelt_one_is_taken(
    args: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Each choice offered runs: the command with it in place of the misspelt one (the
    last of ``args``)."""
    monkeypatch.chdir(tmp_path)
    result = invoke(*args)
    assert result.exit_code == 2
    offered = re.search(r"; did you mean (.*)\? \(see", result.stderr)
    assert offered is not None, result.stderr
    for choice in re.findall(r"'([^']+)'", offered.group(1)):
        run = invoke(*args[:-1], choice)
        assert run.exit_code in (0, 1), (choice, run.stderr)  # check: 1 for a requirement
        assert run.stderr == "" or "Traceback" not in run.stderr


def test_bad_file_prints_every_problem() -> None:
    bad = ROOT / "tests" / "data" / "invalid" / "many-problems.yaml"
    result = invoke("modes", str(bad))
    assert result.exit_code == 2
    assert result.stdout == ""
    assert len(result.stderr.splitlines()) == 4
    assert all(line.startswith(f"{bad}:") for line in result.stderr.splitlines())


def test_a_completion_that_cannot_be_installed_is_one_line(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """`inertia --install-completion` where the home cannot be written (read-only, or
    below a file) failed with typer's traceback, exit code 1."""
    import typer._completion_shared

    monkeypatch.setattr(typer._completion_shared, "_get_shell_name", lambda: "bash")
    (tmp_path / "file").write_text("")
    home = tmp_path / "file" / "home"
    result = runner.invoke(app, ["--install-completion"], env={"HOME": str(home)})
    assert (result.exit_code, result.stdout) == (2, "")
    assert result.stderr == (
        f"inertia: --install-completion: cannot write '{home}': Not a directory; the "
        "completion is not installed (--show-completion prints it, to install by hand)\n"
    )


def test_version_and_help() -> None:
    assert invoke("--version").stdout == f"inertia-calc {__version__}\n"
    for command in ("modes", "sweep"):
        result = invoke(command, "--help")
        assert result.exit_code == 0
        assert "Examples" in result.stdout


def test_the_help_says_what_the_options_of_modes_and_sweep_take() -> None:
    """`sweep --help` showed --kappa as taking '<str>', --q no range, and --rank-by said it
    orders the table, where it orders the Markdown and the CSV too, and not the JSON."""
    modes = " ".join(invoke("modes", "--help").stdout.replace("│", " ").split())
    sweep = " ".join(invoke("sweep", "--help").stdout.replace("│", " ").split())
    assert "--kappa START:STOP:N" in sweep
    assert "<str>" not in sweep
    assert "Start-up threshold, 0 < Q < 1:" in modes
    assert "Start-up threshold, 0 < Q < 1:" in sweep
    assert "the table, the Markdown and the CSV (JSON keeps the paper's order" in modes


@pytest.mark.parametrize("columns", ["80", "120"])
def test_the_examples_of_the_help_are_not_broken_by_the_width(columns: str) -> None:
    """An example longer than the help was wrapped at its width with nothing to mark it,
    so that `--plot` and `steps.png` came on two lines: copied, the first ran without the
    file's name. Long ones are continued with a backslash, within 80 columns."""
    import typer

    for command in typer.main.get_command(app).commands:  # type: ignore[attr-defined]
        result = runner.invoke(app, [command, "--help"], env={"COLUMNS": columns})
        assert result.exit_code == 0
        examples = 0
        previous = ""  # the line above: an example's, or blank
        for line in result.stdout.partition("Examples:")[2].splitlines():
            line = line.rstrip()
            if re.match(r"   \S", line) and not previous:
                examples += 1  # an example, below a blank line
            elif previous and line:  # the line after one of an example's
                assert previous.endswith(" \\"), (command, previous, line)
                assert line.startswith("     "), (command, line)
            previous = line if line.startswith("   ") else ""
        assert examples, command


def _choice_cells(help_text: str) -> dict[str, str]:
    """The cell of choices ('<a | b>') of each option in a help's panel, its lines joined
    by a space: the text between the choices' column and the help's, line by line."""
    lines = help_text.splitlines()
    cells = {}
    for number, line in enumerate(lines):
        option = re.match(r"│\s*\*?\s*(--[\w-]+)[^<│]*<", line)
        if option is None:
            continue
        start = option.end() - 1
        after = re.search(r"[>|]\s{2,}\S", line[start:])  # the help's column, past it
        end = start + (after.end() - 1 if after else len(line) - start - 1)
        parts = [line[start:end].strip()]
        for below in lines[number + 1 :]:
            if below[:start].strip("│ ") or not below[start:end].strip():
                break
            parts.append(below[start:end].strip())
        cells[option[1]] = " ".join(parts)
    return cells


@pytest.mark.parametrize("columns", ["80", "100", "120"])
def test_the_choices_of_an_option_wrap_between_choices(columns: str) -> None:
    """The choices of an option were one word to the help's layout, and wrapped within a
    choice: '<table|json|csv|markdo' 'wn>' at 80 columns, '--mode's at 120. Spaced, they
    wrap between choices and each stands whole (those of --mode, longer than the column
    at 80, are in its help: see the test below)."""
    import typer

    for name, command in typer.main.get_command(app).commands.items():  # type: ignore[attr-defined]
        result = runner.invoke(app, [name, "--help"], env={"COLUMNS": columns})
        assert result.exit_code == 0
        cells = _choice_cells(result.stdout)
        for param in command.params:
            descriptor = getattr(param, "type_descriptor", None)
            if param.metavar is None and getattr(descriptor, "is_choice", False):
                choices = " | ".join(str(choice.value) for choice in descriptor.choices)
                assert cells[max(param.opts, key=len)] == f"<{choices}>", name


@pytest.mark.parametrize("columns", ["80", "100"])
def test_the_modes_of_mode_are_whole_in_its_help(columns: str) -> None:
    """simulate's and size's --mode showed their choices in the column of choices, which
    rich squeezed below the width of 'continuous-stick-slip' at 80 columns: it broke them
    within a word ('continuous-stick-sli', 'p |'). They are in the help, which wraps at
    spaces, each whole, and nothing in any help is cut short with '…'."""
    import typer

    for name, command in typer.main.get_command(app).commands.items():  # type: ignore[attr-defined]
        result = runner.invoke(app, [name, "--help"], env={"COLUMNS": columns})
        assert result.exit_code == 0
        assert "…" not in result.stdout, name
        words = " ".join(result.stdout.replace("│", " ").split())
        for param in command.params:
            descriptor = getattr(param, "type_descriptor", None)
            if param.metavar is not None and getattr(descriptor, "is_choice", False):
                choices = " | ".join(str(choice.value) for choice in descriptor.choices)
                assert f"{param.metavar} " in words, name
                assert choices in words, (name, param.opts)


def test_the_help_shows_no_type_for_a_switch() -> None:
    """`--force` takes no value; typer would show it as `--force <bool>`."""
    import typer

    commands = typer.main.get_command(app).commands  # type: ignore[attr-defined]
    assert len(commands) >= 9
    for command in (None, *commands):
        result = invoke(*([command] if command else []), "--help")
        assert result.exit_code == 0
        assert "<bool>" not in result.stdout, command
        assert re.search(r"--help +-h +Show this message", result.stdout), command
    assert re.search(r"--force +Replace files", invoke("datasheet", "--help").stdout)


def test_the_help_of_schema_says_what_its_example_is_for() -> None:
    """It said 'The stored copy in schema/ is regenerated so after a change', which does
    not read as a sentence."""
    shown = " ".join(invoke("schema", "--help").stdout.split())
    assert "regenerated so" not in shown
    assert (
        "This regenerates the stored copy in schema/, as is done after any change of the "
        "file format." in shown
    )


def test_the_help_shows_no_python_type_for_an_argument() -> None:
    """An argument's name says what it takes; typer added Python's type beside it:
    `MOTOR.yaml|DIR ... <list[Path]>`, `MOTOR.yaml <path>`, `NAME <str>`."""
    import typer

    for command in typer.main.get_command(app).commands:  # type: ignore[attr-defined]
        shown = invoke(command, "--help").stdout
        assert not re.search(r"<(path|str|list\[\w+\])>", shown), command
    assert re.search(r"\* +MOTOR\.yaml\|DIR \.\.\. +Motor files", invoke("datasheet", "-h").stdout)
    assert re.search(r"\* +NAME +The motor's name", invoke("new", "-h").stdout)


@pytest.mark.parametrize(
    ("command", "description"),
    [
        ([], "new        Write a commented starter motor file"),
        (["modes"], "The four ideal modes of a motor (table 2 of the paper), ranked."),
        (["new"], "Write a commented starter motor file that passes `inertia check`."),
    ],
)
def test_the_help_is_whole_under_python_optimize(
    inertia_command: str, command: list[str], description: str
) -> None:
    """PYTHONOPTIMIZE=2 (`python -OO`) drops docstrings: the commands' one-line
    descriptions, written as their docstrings, were gone from `inertia --help` and from the
    top of each command's own help."""
    shown = [
        subprocess.run(
            [inertia_command, *command, "--help"], capture_output=True, text=True, check=True,
            env={**os.environ, "PYTHONOPTIMIZE": level},
        ).stdout
        for level in ("", "2")
    ]  # fmt: skip
    assert shown[1] == shown[0]
    assert description in shown[0]


def test_installed_command_runs(inertia_command: str) -> None:
    done = subprocess.run(
        [inertia_command, "modes", MOTOR, "--format", "json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["modes"][3]["startup_periods"] == 6
    module = subprocess.run(
        [sys.executable, "-m", "calc", "modes", MOTOR, "--format", "json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert module.stdout == done.stdout


def test_installed_command_errors(inertia_command: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nstroke: 25 g\n")
    done = subprocess.run(
        [inertia_command, "modes", str(bad)], capture_output=True, text=True, check=False
    )
    assert done.returncode == 2
    assert done.stdout == ""
    assert f"{bad}:2:9: stroke: '25 g' is a mass; expected a length such as '25 um'" in done.stderr
    assert "Traceback" not in done.stderr
    bare = subprocess.run([inertia_command], capture_output=True, text=True, check=False)
    assert "modes" in bare.stdout
    assert bare.returncode == 2
    assert bare.stderr == ""


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs Linux's /dev/full")
@pytest.mark.parametrize(
    "args",
    [
        ["check", str(ROOT / "motors")],  # 1 would say that a requirement failed
        ["modes", MOTOR, "--format", "json"],
        ["new", "X", "-o", "-"],
        ["--version"],
        ["size", MOTOR, "--target-velocity", "10mm/s", "--format", "json"],
    ],
)
def test_output_that_cannot_be_written_is_one_line(inertia_command: str, args: list[str]) -> None:
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    with open("/dev/full", "w") as full:  # every write fails: no space left on device
        for env in (buffered, {**buffered, "PYTHONUNBUFFERED": "1"}):  # fails at exit, at once
            done = subprocess.run(
                [inertia_command, *args], stdout=full, stderr=subprocess.PIPE, text=True,
                check=False, env=env,
            )  # fmt: skip
            assert done.returncode == 74, done.stderr
            assert done.stderr == "inertia: cannot write the output: No space left on device\n"


@pytest.mark.parametrize(
    "args",
    [
        ["check", str(ROOT / "motors")],  # 1 would say that a requirement failed
        ["modes", MOTOR],
        ["sweep", MOTOR, "--kappa", "0.1:10:1000"],
        ["--version"],
        ["--help"],  # rich writes the help, and exits with 1 on a broken pipe
        ["datasheet", "--help"],
    ],
)
def test_a_reader_that_has_gone_ends_the_run_quietly(inertia_command: str, args: list[str]) -> None:
    """`inertia check | head`: 141, as a shell reports a program that SIGPIPE ended, not
    click's 1, and no traceback or 'Exception ignored' at exit."""
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    read, write = os.pipe()
    os.close(read)  # every write fails: the reader has gone
    try:
        for env in (buffered, {**buffered, "PYTHONUNBUFFERED": "1"}):  # fails at exit, at once
            done = subprocess.run(
                [inertia_command, *args], stdout=write, stderr=subprocess.PIPE, text=True,
                check=False, env=env,
            )  # fmt: skip
            assert (done.returncode, done.stderr) == (141, "")
    finally:
        os.close(write)


@pytest.mark.parametrize(
    "env",
    [{"PYTHONIOENCODING": "ascii"}, {"PYTHONIOENCODING": "latin-1"},
     {"PYTHONIOENCODING": "cp1252"},
     {"LC_ALL": "C", "PYTHONUTF8": "0", "PYTHONCOERCECLOCALE": "0"}],
)  # fmt: skip
def test_output_is_utf8_whatever_stdout_is_set_up_for(
    inertia_command: str, env: dict[str, str]
) -> None:
    """κ, v̄∞ and µs are written as UTF-8 where Python would encode stdout otherwise (a
    UnicodeEncodeError), in the tables, the help and the messages."""
    shown = {}
    for args in (["modes", MOTOR], ["modes", "--help"], ["modes", MOTOR, "--q", "2"]):
        done = subprocess.run(
            [inertia_command, *args], capture_output=True, check=False,
            env={**os.environ, **env},
        )  # fmt: skip
        assert b"Traceback" not in done.stderr, done.stderr.decode("utf-8", "replace")
        assert done.returncode == (2 if "--q" in args else 0)
        shown[tuple(args)] = done.stdout
    assert "v̄∞ [mm/s]" in shown["modes", MOTOR].decode("utf-8")  # the table, not run again


@pytest.mark.parametrize("columns", ["0", "00", ""])
def test_help_of_a_window_of_unknown_width(inertia_command: str, columns: str) -> None:
    """COLUMNS=0 is a width unknown, as to `shutil.get_terminal_size`: the help is 80
    columns wide, as where COLUMNS is unset (it was empty: rich took 0 for the width)."""
    env = {**os.environ, "COLUMNS": columns}
    done = subprocess.run(
        [inertia_command, "modes", "--help"], capture_output=True, text=True, check=False, env=env
    )
    assert done.returncode == 0
    lines = done.stdout.splitlines()
    assert "Usage: inertia modes [OPTIONS]" in done.stdout
    assert "--format" in done.stdout
    # the width in columns: a combining mark (the bar of v̄) takes none
    assert max(sum(not unicodedata.combining(c) for c in line) for line in lines) == 80


@pytest.mark.parametrize(
    ("variables", "width"),
    [  # rich pads each line to the width: 10**20 failed with an OverflowError, past a C
        # index, and 10**7 took 20 s and 0.5 GB; both are cut to 10000 columns
        ({"COLUMNS": "1" + "0" * 20}, 10_000),
        ({"COLUMNS": "10000000"}, 10_000),
        # digits to str.isdigit, which rich asks, but no number to int: a ValueError
        ({"COLUMNS": "\u00b2"}, 80),
        ({"LINES": "\u00b2"}, 80),
        # typer's own most columns, read by int() whatever it holds
        ({"TERMINAL_WIDTH": "abc"}, 80),
        # a most of 0 or fewer columns, which rich took for the width: an empty help
        ({"TERMINAL_WIDTH": "0"}, 80),
        ({"TERMINAL_WIDTH": "-1"}, 80),
        ({"TERMINAL_WIDTH": "1" + "0" * 20, "COLUMNS": "1" + "0" * 20}, 10_000),
    ],
)
def test_help_of_a_width_no_terminal_has(
    inertia_command: str, variables: dict[str, str], width: int
) -> None:
    """A COLUMNS or LINES that rich cannot lay the help out in gives a help of a width it
    can, rather than a traceback (exit code 1) or a run that fills the memory."""
    env = {**os.environ, **variables}
    done = subprocess.run(
        [inertia_command, "modes", "--help"], capture_output=True, text=True, check=False,
        env=env, timeout=60,
    )  # fmt: skip
    assert (done.returncode, done.stderr) == (0, "")
    assert "Usage: inertia modes [OPTIONS]" in done.stdout
    lines = done.stdout.splitlines()
    assert max(sum(not unicodedata.combining(c) for c in line) for line in lines) == width


def test_a_reader_that_goes_during_a_large_output_ends_the_run_quietly(
    inertia_command: str,
) -> None:
    """`inertia sweep ... | head -c 100` of 3.5 MB of CSV (50 pipe buffers): the reader
    goes while the output is being written, which cut one large write short without an
    error (exit 0)."""
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    args = ["sweep", MOTOR, "--kappa", "0.1:4:10000", "--format", "csv"]
    # unbuffered, Python's text stream writes through and passes over a short write
    for env in (buffered, {**buffered, "PYTHONUNBUFFERED": "1"}):
        with subprocess.Popen(
            [inertia_command, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env
        ) as process:
            assert process.stdout is not None
            assert process.stderr is not None
            assert len(process.stdout.read(100)) == 100
            process.stdout.close()  # the reader goes, with most of the output still to come
            stderr = process.stderr.read()
            assert (process.wait(), stderr) == (141, b"")


def test_a_closed_stdout_fails_where_output_is_written(
    inertia_command: str, tmp_path: Path
) -> None:
    """Started with stdout closed (`>&-`): a command with output says it cannot write it
    (74, as for a full disk); `datasheet`, which writes files only, is not hindered."""

    def run(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [inertia_command, *args], stderr=subprocess.PIPE, text=True, check=False,
            preexec_fn=lambda: os.close(1),
        )  # fmt: skip

    done = run("modes", MOTOR)
    assert (done.returncode, done.stderr) == (
        74,
        "inertia: cannot write the output: Bad file descriptor\n",
    )
    done = run("datasheet", MOTOR, "-o", str(tmp_path), "--format", "html")
    assert (done.returncode, done.stderr) == (0, "")
    assert [p.suffix for p in tmp_path.iterdir()] == [".html"]


FULL = "/dev/full"


@pytest.mark.skipif(not Path(FULL).exists(), reason="needs Linux's /dev/full")
def test_an_error_that_cannot_be_shown_keeps_its_exit_code(
    inertia_command: str, tmp_path: Path
) -> None:
    """stderr full or closed: the message is lost, but a bad file still exits 2 (not 1,
    a failed requirement) and nothing is written."""
    empty = tmp_path / "empty.yaml"
    empty.write_text("", encoding="utf-8")
    out = tmp_path / "out"
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    runs = [
        (stderr, closing, env)
        for stderr, closing in ((FULL, None), (None, lambda: os.close(2)))
        for env in (buffered, {**buffered, "PYTHONUNBUFFERED": "1"})  # fails at exit, at once
    ]
    with open("/dev/full", "w") as full:
        for stderr, closing, env in runs:
            for args in (["datasheet", str(empty), "-o", str(out)], ["modes", str(empty)]):
                done = subprocess.run(
                    [inertia_command, *args], stdout=subprocess.PIPE,
                    stderr=full if stderr is FULL else stderr, text=True, check=False,
                    preexec_fn=closing, env=env,
                )  # fmt: skip
                assert (done.returncode, done.stdout) == (2, ""), (stderr, env == buffered)
    assert not out.exists()


def test_a_threshold_near_one_keeps_its_digits_in_the_labels() -> None:
    """q = 0.9999999 is not 1 (which no start-up reaches): the labels say so."""
    result = invoke("modes", MOTOR, "--q", "0.9999999")
    assert result.exit_code == 0
    assert "start-up to 0.9999999·v̄∞" in result.stdout
    assert "p_0.9999999" in _rows(result.stdout)
    assert "p_0.99" in _rows(invoke("modes", MOTOR).stdout)


@pytest.mark.parametrize("interrupt", ["raised", "signalled"])
def test_ctrl_c_while_the_command_loads_is_one_line(
    interrupt: str, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """Ctrl-C in the first tenth of a second, while typer and the commands are imported,
    ends as one later would: "inertia: interrupted", exit code 130, no traceback. Held
    back until the imports are done, it cannot be lost in the import system's weak
    reference callbacks, which print a KeyboardInterrupt and carry on."""
    import importlib.abc

    import calc.__main__

    class Interrupted(importlib.abc.MetaPathFinder):
        def find_spec(self, name: str, path: object, target: object = None) -> None:
            if name == "calc.cli":
                if interrupt == "raised":
                    raise KeyboardInterrupt
                interrupt_in_a_callback()  # and the import goes on

    def interrupt_in_a_callback() -> None:
        def callback(ref: object) -> None:
            os.kill(os.getpid(), signal.SIGINT)
            for _ in range(10):  # the handler runs here, at the loop's first turn
                pass

        target = Interrupted()
        ref = weakref.ref(target, callback)
        del target  # calls back
        assert ref() is None

    ran: list[str] = []
    # What the entry point changes for the rest of the process, set back after the test:
    # the BLAS threads it asks for (in every later test's subprocesses, else), and the
    # package's attribute `calc.cli`, which the import below, where it goes on, binds to a
    # second module, not the one in sys.modules that the later tests patch.
    for name, value in calc.__main__.BLAS_THREADS.items():
        monkeypatch.setenv(name, os.environ.get(name, value))
    monkeypatch.setattr(calc, "cli", sys.modules["calc.cli"])
    monkeypatch.setattr("calc.cli.main", lambda: ran.append("the command"))
    monkeypatch.delitem(sys.modules, "calc.cli")
    monkeypatch.setattr(sys, "meta_path", [Interrupted(), *sys.meta_path])
    with pytest.raises(SystemExit) as exited:
        calc.__main__.main()
    assert exited.value.code == 130
    assert capsys.readouterr().err == "inertia: interrupted\n"
    assert ran == []


@pytest.mark.parametrize("given", [None, "3"])
def test_the_command_runs_blas_on_one_thread_unless_told(
    given: str | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    """OpenBLAS's threads only wait on each other over the command's small products (a
    signal's derivatives): with two, the study of 100 harmonics took five times the CPU
    seconds on a loaded machine. The command asks for one, as OpenBLAS reads it, before
    numpy loads (the entry point's imports load no numpy), and keeps a number given."""
    import calc.__main__

    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "0")  # to restore what the test found
    if given is None:
        monkeypatch.delenv("OPENBLAS_NUM_THREADS")
    else:
        monkeypatch.setenv("OPENBLAS_NUM_THREADS", given)
    monkeypatch.setattr(sys.modules["calc.cli"], "main", lambda: None)  # what main imports
    calc.__main__.main()
    assert os.environ["OPENBLAS_NUM_THREADS"] == ("1" if given is None else given)
    code = "import sys, calc.__main__; print('numpy' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout == "False\n"


def test_a_value_that_looks_like_an_option_is_no_repeat(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The word after an option that takes a value is that value, whatever it looks like:
    '-o --output.yaml' names a file '--output.yaml', and is no second --output; '-o -o'
    names a file '-o' (refused as a name `inertia check` passes over)."""
    monkeypatch.chdir(tmp_path)
    result = invoke("new", "Lab", "-o", "--output.yaml")
    assert result.exit_code == 0, result.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["--output.yaml"]
    for value in ("-oa", "--", "-o"):  # joined to nothing: a value, not -o again
        result = invoke("new", "Lab", "-o", value)
        assert result.exit_code == 2
        assert result.stderr.startswith(f"inertia new: -o: '{value}' does not end in .yaml")
    result = invoke("new", "Lab", "-o", "--output")  # an option's name: the value left out
    assert result.exit_code == 2
    assert result.stderr.startswith("inertia new: -o: needs a value, and --output after it")


@pytest.mark.parametrize(
    "args",
    [["modes", MOTOR, "--stick-kappa", "{}"], ["modes", MOTOR, "--slip-kappa", "{}"],
     ["modes", MOTOR, "--q", "{}"],
     ["size", MOTOR, "--target-velocity", "5 mm/s", "--min-smoothness", "{}"],
     ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--kappa", "{}"],
     ["simulate", MOTOR, "--mode", "discrete-slip-slip", "--kappa", "{}"],
     ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--periods", "{}"],
     ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--format", "csv", "--samples", "{}"],
     ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "fourier",
      "--harmonics", "{}"],
     ["simulate", MOTOR, "--mode", "discrete-stick-slip", "--signal", "two-sine",
      "--ratio", "{}"],
     ["study", MOTOR, "--max-frequency", "2kHz", "--max-harmonics", "{}"],
     ["sweep", MOTOR, "--kappa", "{}:2:3"], ["datasheet", MOTOR, "--jobs", "{}"]],
)  # fmt: skip
def test_the_example_a_number_option_is_told_of_is_taken(
    args: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """'--slip-kappa x' was told "such as 0.99", and --harmonics "such as 200": numbers the
    option refuses. The example is now one it takes: given in place of 'x', the option is
    not refused (the command may still refuse something else, or run)."""
    monkeypatch.chdir(tmp_path)  # where a datasheet without -o would go
    option = args[-2]
    refused = invoke(*args[:-1], args[-1].format("x")).stderr
    found = re.search(r"such as (\S+), not 'x'", refused)
    assert found, refused
    result = invoke(*args[:-1], args[-1].format(found[1]))
    assert f"{option}:" not in result.stderr, result.stderr


def test_the_json_names_the_file_as_messages_do(tmp_path: Path) -> None:
    """The README says what `motor.file` holds for a name with a line break, an escape
    or bytes that are no UTF-8: what every message calls the file."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "`motor.file` is the file as messages name it" in readme
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    for name, shown in [("a\nb\x1b.yaml", "a\\nb\\x1b.yaml"), ("c\udcff.yaml", "c\ufffd.yaml")]:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        data = json.loads(invoke("modes", str(path), "--format", "json").stdout)
        assert data["motor"]["file"] == f"{tmp_path}/{shown}"
        table = invoke("modes", str(path)).stdout.splitlines()[0]
        assert table.endswith(f"({tmp_path}/{shown})")


def test_the_markdown_rankings_give_each_mode_its_rank() -> None:
    """They joined the modes with '>' and '=': 'start-up (shortest first): a > b' read as
    a start-up longer than b's. Each mode now has its rank, as the JSON gives it."""
    data = json.loads(invoke("modes", MOTOR, "--format", "json").stdout)
    markdown = invoke("modes", MOTOR, "--format", "markdown").stdout
    for criterion, title in [("velocity", "velocity (highest first)"),
                             ("startup", "start-up (shortest first)"),
                             ("smoothness", "smoothness (highest first)")]:  # fmt: skip
        (line,) = [x for x in markdown.splitlines() if x.startswith(f"- {title}: ")]
        listed = [item.split(". ") for item in line.split(": ", 1)[1].split(", ")]
        assert [mode for _, mode in listed] == data["ranking"][criterion]
        ranks = {m["mode"]: m["ranks"][criterion] for m in data["modes"]}
        assert [(int(rank), mode) for rank, mode in listed] == [
            (ranks[mode], mode) for mode in data["ranking"][criterion]
        ]
    assert "3. discrete-stick-slip, 3. discrete-slip-slip" in markdown  # ς∞ 0.5 both


@pytest.mark.parametrize(
    ("args", "word"),
    [
        (["modes", "-m.yaml"], "-m.yaml"),
        (["check", "motors", "-m.yaml"], "-m.yaml"),
        (["sweep", "-m.yaml", "--kappa=1:2:2"], "-m.yaml"),
        (["datasheet", "-o", "out", "-Motor.YML"], "-Motor.YML"),  # not there: by its name
        (["modes", "-x"], "-x"),  # no motor file by its name, but a file that is there
    ],
)
def test_a_file_named_with_a_leading_dash_is_told_how_to_give_it(
    inertia_command: str, tmp_path: Path, args: list[str], word: str
) -> None:
    """click read '-m.yaml' as the short options '-m', '-.', ...: 'inertia modes: -m: no
    such option', naming an option the user did not write; now the word is named, with
    the two ways to give it, and the second is a command that reads the file."""
    (tmp_path / "motors").mkdir()
    for name in ("-m.yaml", "-x"):
        (tmp_path / name).write_bytes(PAPER_MOTOR.read_bytes())
    done = subprocess.run(
        [inertia_command, *args], capture_output=True, text=True, check=False, cwd=tmp_path
    )
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"inertia {args[0]}: {word}: is read as options, as a word that starts with '-' is; "
        f"give the file as ./{word}, or after '--' (inertia {args[0]} -- {word})\n"
    )
    if args[0] == "modes":
        followed = subprocess.run(
            [inertia_command, "modes", "--", word], capture_output=True, text=True,
            check=False, cwd=tmp_path,
        )  # fmt: skip
        assert followed.returncode == 0, followed.stderr
        assert followed.stdout.startswith(f"Hunstig 2013 test motor ({word})\n")


def test_a_name_with_a_leading_dash_is_told_how_to_give_it(
    inertia_command: str, tmp_path: Path
) -> None:
    """`inertia new '-5V stage'` was told '-5: no such option', an option the user did
    not write; a word with a space in it is no option. Given after '--', it is the name,
    and an option after it there is named, as it is no option there either: it was told
    'more arguments than the command takes'."""

    def run(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [inertia_command, "new", *args], capture_output=True, text=True, check=False,
            cwd=tmp_path,
        )  # fmt: skip

    told = run("-5V stage", "-o", "m.yaml")
    assert (told.returncode, told.stdout) == (2, "")
    assert told.stderr == (
        "inertia new: -5V stage: is read as options, as a word that starts with '-' is; "
        "give it after '--', the options before it (inertia new [OPTIONS] -- '-5V stage')\n"
    )
    late = run("--", "-5V stage", "-o", "m.yaml")
    assert (late.returncode, late.stdout) == (2, "")
    assert late.stderr == (
        "inertia new: -o: after '--' is read as NAME, not as the option; give the options "
        "before '--'\n"
    )
    assert list(tmp_path.iterdir()) == []
    done = run("-o", "m.yaml", "--", "-5V stage")
    assert done.returncode == 0, done.stderr
    assert '\nname: "-5V stage"\n' in (tmp_path / "m.yaml").read_text(encoding="utf-8")


def test_words_with_a_leading_dash_that_are_options_or_values_are_taken_as_before(
    inertia_command: str, tmp_path: Path
) -> None:
    """Where a file named like an option is there ('-h'), the option is still the option;
    an option's value that starts with '-' is a value; '-' stays standard input."""
    (tmp_path / "-h").write_text("x\n", encoding="utf-8")
    (tmp_path / "-m.yaml").write_bytes(PAPER_MOTOR.read_bytes())

    def run(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [inertia_command, *args], capture_output=True, text=True, check=False,
            cwd=tmp_path,
        )  # fmt: skip

    assert run("modes", "-h").stdout.lstrip().startswith("Usage: inertia modes")
    assert run("new", "Lab", "-o", "-n.yaml").returncode == 0
    assert (tmp_path / "-n.yaml").is_file()
    assert run("modes", "./-m.yaml", "--format=json").returncode == 0
    assert run("modes", "-").stderr == "-: standard input is not read; give the motor file's path\n"


@pytest.mark.parametrize(
    "args",
    [["check", "motor.yaml"], ["check"], ["datasheet", str(PAPER_MOTOR), "--format", "html"]],
)
def test_a_deleted_current_directory_is_said_in_one_line(
    inertia_command: str, tmp_path: Path, args: list[str]
) -> None:
    """The command run where the current directory has been deleted (by another shell, a
    `git checkout`): `inertia check` failed with a traceback, a FileNotFoundError of
    os.getcwd, and `inertia datasheet` made the datasheet before it found it could not
    write it ('No such file or directory'). Now one line says why, exit code 2."""
    gone = tmp_path / "gone"
    gone.mkdir()
    done = subprocess.run(
        ["sh", "-c", 'cd "$1" && rmdir "$1" && shift && exec "$@"', "sh", str(gone),
         inertia_command, *args],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (
        2,
        "",
        "inertia: the current directory has been deleted; change to one that exists\n",
    )
    assert not gone.exists()
