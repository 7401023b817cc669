"""The reports of `inertia check`: JSON, JUnit XML (parsed and checked for its structure)
and GitHub workflow annotations (their syntax and escaping, and the lines they point at)."""

from __future__ import annotations

import json
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from conftest import DATA, MOTORS, ROOT
from typer.testing import CliRunner

from calc.check import FileResult, Status, check, render_github, render_junit, to_dict
from calc.cli import app

SLOW_LIFT = DATA / "check" / "slow-lift.yaml"
MANY = DATA / "invalid" / "many-problems.yaml"
runner = CliRunner()


@pytest.fixture(scope="module")
def results() -> list[FileResult]:
    """One file of each status: OK, FAIL (two failures), INVALID (four problems)."""
    found = check([MOTORS / "vertical-lift.yaml", SLOW_LIFT, MANY])
    assert [r.status for r in found] == [Status.OK, Status.FAIL, Status.INVALID]
    return found


# --- JSON ----------------------------------------------------------------------------------


def test_json_holds_every_check_in_si(results: list[FileResult]) -> None:
    data = json.loads(json.dumps(to_dict(results), allow_nan=False))
    assert data["summary"] == {"files": 3, "ok": 1, "fail": 1, "invalid": 1}
    assert data["exit_code"] == 2
    ok, fail, invalid = data["files"]
    assert (ok["status"], ok["mode"], ok["required_mode"]) == ("ok", *["continuous-slip-slip"] * 2)
    assert ok["directions"] == ["positive", "negative"]
    # vertical-lift: min_velocity, min_smoothness, max_frequency, max_acceleration, both ways
    assert len(ok["checks"]) == 8
    assert all(c["passed"] for c in ok["checks"])
    velocity = ok["checks"][0]
    assert (velocity["field"], velocity["unit"], velocity["limit"]) == (
        "requirements.min_velocity", "mm/s", 0.04,
    )  # fmt: skip
    # the same in the unit the file wrote: 40 mm/s, as written (not SI / 1e-3)
    assert velocity["limit_in_unit"] == 40.0
    assert velocity["value_in_unit"] == pytest.approx(velocity["value"] * 1e3, rel=1e-15)
    assert velocity["value_in_unit"] > 40
    lines = (MOTORS / "vertical-lift.yaml").read_text().splitlines()
    assert lines[velocity["line"] - 1].strip().startswith("min_velocity:")
    assert [c["field"] for c in fail["checks"] if not c["passed"]] == [
        "requirements.min_velocity", "actuator.max_acceleration",
    ]  # fmt: skip
    assert fail["meeting"] == []
    assert invalid["name"] is None
    assert [p["line"] for p in invalid["problems"]] == [7, 9, 11, 13]
    assert invalid["problems"][3]["field"] == "colour"
    assert invalid["problems"][0]["text"].startswith(f"{MANY}:7:11: rod_mass: ")


def test_json_through_the_command() -> None:
    result = runner.invoke(app, ["check", str(SLOW_LIFT), "--format", "json"])
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert data["files"][0]["status"] == "fail"
    assert data["exit_code"] == 1


# --- JUnit ---------------------------------------------------------------------------------


def _count(element: ET.Element, tag: str) -> int:
    return sum(1 for case in element.iter("testcase") if case.find(tag) is not None)


def test_junit_structure(results: list[FileResult]) -> None:
    text = render_junit(results)
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n')
    root = ET.fromstring(text.split("\n", 1)[1])
    assert root.tag == "testsuites"
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == [r.file for r in results]
    for suite in suites:
        cases = suite.findall("testcase")
        assert int(suite.get("tests", "")) == len(cases)
        assert int(suite.get("failures", "")) == _count(suite, "failure")
        assert int(suite.get("errors", "")) == _count(suite, "error")
        assert suite.get("skipped") == "0"
        assert float(suite.get("time", "")) >= 0
        assert cases[0].get("name") == "valid"
        for case in cases:
            assert case.get("classname") == suite.get("name") == case.get("file")
            assert float(case.get("time", "")) >= 0
            assert set(case.attrib) <= {"name", "classname", "file", "line", "time"}
            assert {child.tag for child in case} <= {"failure", "error"}
            for child in case:
                assert child.get("message")
                assert child.get("type")
                assert child.text
    for key in ("tests", "failures", "errors"):
        assert int(root.get(key, "")) == sum(int(s.get(key, "")) for s in suites)


def test_junit_a_case_per_file_and_requirement(results: list[FileResult]) -> None:
    root = ET.fromstring(render_junit(results).split("\n", 1)[1])
    ok, fail, invalid = root.findall("testsuite")
    assert [c.get("name") for c in ok.findall("testcase")] == [
        "valid", "requirements.min_velocity", "requirements.min_smoothness",
        "actuator.max_frequency", "actuator.max_acceleration",
    ]  # fmt: skip
    failed = {c.get("name"): c.find("failure") for c in fail.findall("testcase")}
    assert failed["valid"] is None
    velocity = failed["requirements.min_velocity"]
    assert velocity is not None
    assert velocity.get("message") == (
        "continuous-slip-slip (positive): velocity 43.18 mm/s < min 60 mm/s"
    )
    assert failed["actuator.max_acceleration"] is not None
    lines = SLOW_LIFT.read_text().splitlines()
    for case in fail.findall("testcase")[1:]:
        assert (
            lines[int(case.get("line", "")) - 1]
            .strip()
            .startswith(case.get("name", "").split(".")[1])
        )
    (case,) = invalid.findall("testcase")
    error = case.find("error")
    assert error is not None
    assert error.text is not None
    assert len(error.text.splitlines()) == 4
    assert case.get("line") == "7"


def test_junit_escapes_what_xml_must(tmp_path: Path) -> None:
    path = tmp_path / 'a&b<"c">.yaml'
    path.write_text("name: x\nrod_mass: 1 <g>\n", encoding="utf-8")
    text = render_junit(check([path]))
    suite = ET.fromstring(text.split("\n", 1)[1]).find("testsuite")
    assert suite is not None
    assert suite.get("name") == str(path)
    case = suite.find("testcase")
    assert case is not None
    error = case.find("error")
    assert error is not None
    assert error.text is not None
    assert "'1 <g>'" in error.text


def test_junit_is_xml_whatever_the_file_name(tmp_path: Path) -> None:
    path = tmp_path / "a\uffffb\ufffe.yaml"  # characters a file name may hold, XML not
    path.write_text("name: x\n", encoding="utf-8")
    suite = ET.fromstring(render_junit(check([path])).split("\n", 1)[1]).find("testsuite")
    assert suite is not None
    assert suite.get("name") == str(tmp_path / "a\\uffffb\\ufffe.yaml")


# --- GitHub annotations --------------------------------------------------------------------

ANNOTATION = re.compile(r"::error (?P<props>[^:]*)::(?P<message>.*)")


def _properties(text: str) -> dict[str, str]:
    return dict(item.split("=", 1) for item in text.split(","))


def test_github_annotations_point_at_the_requirement(results: list[FileResult]) -> None:
    lines = render_github(results).splitlines()
    assert lines[-1] == "inertia check: 3 files: 1 OK, 1 FAIL, 1 INVALID"
    annotations = [ANNOTATION.fullmatch(line) for line in lines[:-1]]
    assert all(annotations)
    props = [_properties(a.group("props")) for a in annotations if a]
    messages = [a.group("message") for a in annotations if a]
    assert len(props) == 2 + 4  # two failing checks, four problems; nothing for the OK file
    lift = SLOW_LIFT.read_text().splitlines()
    assert props[0]["file"] == str(SLOW_LIFT)
    assert lift[int(props[0]["line"]) - 1][int(props[0]["col"]) - 1 :].startswith("min_velocity")
    assert props[0]["title"] == "requirement not met"
    assert messages[0] == (
        "continuous-slip-slip: requirements.min_velocity (positive): "
        "velocity 43.18 mm/s < min 60 mm/s"
    )
    assert props[2] == {"file": str(MANY), "line": "7", "col": "11", "title": "invalid motor file"}
    assert messages[2].startswith("rod_mass: 2.6 has no unit")


def test_github_escapes_properties_and_data(tmp_path: Path) -> None:
    path = tmp_path / "a,b:c%.yaml"
    path.mkdir()
    (line, _) = render_github(check([path])).splitlines()
    # the folder has no motor file: a problem without a line
    assert line.startswith(f"::error file={tmp_path!s}/a%2Cb%3Ac%25.yaml,title=")
    assert line.endswith("::no motor files (*.yaml, *.yml) below this folder")


def test_a_long_key_is_shortened_in_every_format_but_json(tmp_path: Path) -> None:
    """A key pasted by mistake (301 characters) is printed as its start and end and its
    length in an annotation, as in the text and JUnit reports; JSON's field keeps it."""
    key = "k" * 300 + "x"
    path = tmp_path / "m.yaml"
    path.write_text((MOTORS / "hunstig2013.yaml").read_text() + f"{key}: 1\n")
    results = check([path])
    shown = f"{'k' * 41}…{'k' * 9}x (301 characters): unknown key; expected one of: "
    (annotation, _) = render_github(results).splitlines()
    assert annotation.startswith(
        f"::error file={path},line=16,col=1,title=invalid motor file::{shown}"
    )
    (error,) = ET.fromstring(render_junit(results)).iter("error")
    assert error.get("message", "").startswith(f"{path}:16:1: {shown}")
    assert to_dict(results)["files"][0]["problems"][0]["field"] == key


def test_github_without_position(tmp_path: Path) -> None:
    (line, _) = render_github(check([tmp_path / "gone.yaml"])).splitlines()
    title = "title=invalid motor file"
    assert line == f"::error file={tmp_path}/gone.yaml,{title}::no such file; check the path"


def test_installed_command_formats(inertia_command: str) -> None:
    for output_format in ("json", "junit", "github"):
        done = subprocess.run(
            [inertia_command, "check", "motors", "--format", output_format],
            capture_output=True, text=True, check=False, cwd=ROOT,
        )  # fmt: skip
        assert done.returncode == 0, done.stdout + done.stderr
        assert done.stderr == ""
    assert done.stdout.startswith("inertia check: ")  # github: no annotation for OK files


def test_a_limit_in_its_unit_is_the_number_written(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """10 g0 is 98.0665 m/s^2, which divided back by g0 gives 10.000000000000002: the JSON
    gives the 10 the file wrote, and the message says 10 g0."""
    from calc.check import check

    motor = tmp_path / "m.yaml"
    motor.write_text((MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
                     + "actuator: {max_acceleration: 10 g0}\n", encoding="utf-8")  # fmt: skip
    (entry,) = to_dict(check([motor]))["files"]
    (limit, *_) = entry["checks"]
    assert (limit["limit"], limit["limit_in_unit"], limit["unit"]) == (98.0665, 10.0, "g0")
    assert limit["message"].endswith(" 10 g0")


def test_a_limit_in_a_unit_too_small_to_show_the_value_in_is_invalid(tmp_path: Path) -> None:
    """1e307 (ym/Ym)^6 yHz is 1e-5 Hz, a limit in range; but in that unit of 1e-312 Hz
    the mode's frequency is inf, which the JSON cannot hold (a ValueError, a traceback)."""
    spec = tmp_path / "m.yaml"
    text = SLOW_LIFT.read_text(encoding="utf-8")
    spec.write_text(text.replace("min_velocity: 60 mm/s", "max_frequency: 1e307 (ym/Ym)^6 yHz"))
    result = runner.invoke(app, ["check", str(spec), "--format", "json"])
    assert result.exit_code == 2, result.output
    (problem,) = json.loads(result.stdout)["files"][0]["problems"]
    assert problem["field"] == "requirements.max_frequency"
    assert "is less than 1e-100 Hz" in problem["message"]


def test_a_value_that_reads_badly_in_the_file_unit_is_said_with_another_prefix(
    tmp_path: Path,
) -> None:
    """A 0.5 µm stroke and a 2 µm step written in mm: FAIL says 'step 0.6136 um < min 2
    um', not 0.0006136 mm < 0.002 mm; the JSON keeps the file's unit, message too. The
    step is that of the paper's motor over 50 (each closed form is proportional to the
    stroke at a fixed kappa): 30.68 µm / 50."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    spec = tmp_path / "m.yaml"
    spec.write_text(
        text.replace("stroke: 25 um ", "stroke: 0.0005 mm")
        + "requirements: {min_step: 0.002 mm, mode: continuous-slip-slip}\n",
        encoding="utf-8",
    )
    result = runner.invoke(app, ["check", str(spec)])
    assert result.exit_code == 1, result.output
    assert "requirements.min_step: step 0.6136 um < min 2 um" in result.stdout
    github = runner.invoke(app, ["check", str(spec), "--format", "github"]).stdout
    assert "step 0.6136 um < min 2 um" in github
    done = runner.invoke(app, ["check", str(spec), "--format", "json"])
    (entry,) = json.loads(done.stdout)["files"][0]["checks"]
    assert (entry["unit"], entry["limit_in_unit"]) == ("mm", 0.002)
    assert entry["value_in_unit"] == pytest.approx(30.68e-3 / 50, rel=2e-4)  # 4 digits
    assert entry["message"] == "step 0.0006136 mm < min 0.002 mm"
