"""calc.check and `inertia check`: finding motor files, the verdict of each, the text report
and the exit status; unreadable files; the bundled motors and the bad-file corpus."""

from __future__ import annotations

import os
import re
import stat
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from conftest import DATA, MOTORS, ROOT, unprivileged
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from calc.check import (
    FileResult,
    Status,
    check,
    check_file,
    discover,
    exit_code,
    render_github,
    render_junit,
    render_text,
    to_dict,
)
from calc.cli import app
from calc.evaluation import evaluate
from calc.modes import Mode
from calc.motorfile import load_motor, parse_motor
from calc.requirements import check_requirements

CORPUS = sorted((DATA / "invalid").glob("*.yaml"))
SLOW_LIFT = DATA / "check" / "slow-lift.yaml"
BASE = (
    "name: m\nrod_mass: 2.6 g\nslider_mass: 1.4 g\nstroke: 25 um\ncontact_force: 1 N\n"
    "friction: {dynamic: 0.16, static: 0.176}\n"
)
runner = CliRunner()


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def statuses(results: list) -> dict[str, Status]:  # type: ignore[type-arg]
    return {Path(r.file).name: r.status for r in results}


# --- discovery -----------------------------------------------------------------------------


def test_discover_finds_yaml_below_a_folder_in_order(tmp_path: Path) -> None:
    for name in ("b.yaml", "a.yml", "sub/c.YAML", "notes.txt", ".hidden.yaml", ".git/x.yaml"):
        write(tmp_path, name, BASE)
    (tmp_path / "dir.yaml").mkdir()
    (tmp_path / "broken.yaml").symlink_to(tmp_path / "gone.yaml")
    found = [Path(f).relative_to(tmp_path).as_posix() for f in discover(str(tmp_path))]
    assert found == ["a.yml", "b.yaml", "broken.yaml", "dir.yaml", "sub/c.YAML"]


def test_the_files_below_the_current_folder_are_named_as_given_alone(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`inertia check .` named them './a.yaml' and './sub/b.yaml' (in GitHub annotations
    too), where `inertia check ./a.yaml` names 'a.yaml'; so did `inertia datasheet .`."""
    from calc.report.batch import motor_files

    for name in ("a.yaml", "sub/b.yaml"):
        write(tmp_path, name, BASE)
    monkeypatch.chdir(tmp_path)
    assert discover(".") == ["a.yaml", "sub/b.yaml"]
    assert motor_files(["."]) == ["a.yaml"]
    assert discover("sub") == ["sub/b.yaml"]  # as before


def test_discover_goes_below_more_folders_than_python_recurses(tmp_path: Path) -> None:
    # Python 3.11's os.walk (and os.makedirs) recurse once per level: past the recursion
    # limit they failed with a RecursionError, a traceback of `inertia check`
    # (at a limit of 300, so that the path stays far below PATH_MAX under pytest-xdist too)
    folder = tmp_path
    for _ in range(400):
        folder = folder / "d"
        folder.mkdir()
    motor = write(folder, "m.yaml", BASE)
    write(tmp_path, "z.yaml", BASE)
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(300)
    try:
        assert discover(str(tmp_path)) == [str(tmp_path / "z.yaml"), str(motor)]
    finally:  # shutil.rmtree, with which pytest removes old tmp_paths, recurses too
        sys.setrecursionlimit(limit)
        motor.unlink()
        for inner in (folder, *folder.parents):
            if inner == tmp_path:
                break
            inner.rmdir()


def test_discover_takes_a_file_whatever_its_name(tmp_path: Path) -> None:
    path = write(tmp_path, "motor.txt", BASE)
    assert discover(str(path)) == [str(path)]
    assert discover("no/such/file.yaml") == ["no/such/file.yaml"]


def test_links_to_folders_are_not_followed(tmp_path: Path) -> None:
    write(tmp_path, "real/a.yaml", BASE)
    (tmp_path / "top").mkdir()
    (tmp_path / "top" / "loop").symlink_to(tmp_path / "top")  # would never end
    (tmp_path / "top" / "real").symlink_to(tmp_path / "real")
    assert discover(str(tmp_path / "top")) == []


def test_a_file_reached_twice_is_checked_once(tmp_path: Path) -> None:
    path = write(tmp_path, "m.yaml", BASE)
    results = check([tmp_path, path, tmp_path / "." / "m.yaml"])
    assert [r.file for r in results] == [str(path)]
    (tmp_path / "link.yaml").symlink_to("m.yaml")  # as datasheet does: one file, one result
    # under its own name, though the link's sorts first: annotations at the file's lines
    assert [r.file for r in check([tmp_path])] == [str(path)]
    assert [r.file for r in check([tmp_path / "link.yaml", tmp_path])] == [
        str(tmp_path / "link.yaml")  # a link named on the command line is taken as named
    ]
    os.link(path, tmp_path / "hard.yaml")  # another name of the same file: once as well
    assert [r.file for r in check([tmp_path / "hard.yaml", tmp_path])] == [
        str(tmp_path / "hard.yaml")
    ]


def test_a_file_and_a_link_to_it_below_two_paths_is_checked_under_its_own_name(
    tmp_path: Path,
) -> None:
    """The link in one folder, the file in another: the file's name whichever folder is
    named first, as where both are in one folder, so that GitHub's annotations are at
    the file's lines and not at those of a link."""
    path = write(tmp_path / "motors", "m.yaml", BASE)
    (tmp_path / "links").mkdir()
    (tmp_path / "links" / "m.yaml").symlink_to(path)
    for paths in (
        [tmp_path / "links", tmp_path / "motors"],
        [tmp_path / "motors", tmp_path / "links"],
    ):
        assert [r.file for r in check(paths)] == [str(path)]
    assert [r.file for r in check([tmp_path / "links" / "m.yaml", tmp_path / "motors"])] == [
        str(tmp_path / "links" / "m.yaml")  # a link named as a path is taken as named
    ]


def test_files_without_an_inode_number_are_told_apart_by_path(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """st_ino identifies a file only where it is not 0 (os.stat_result): a file system
    that gives 0 for every file (some Windows network shares) must not make every file
    after the first one 'reached twice'."""
    from calc import files

    real_stat = os.stat

    def without_inode(path: Any, **options: Any) -> os.stat_result:
        found = list(real_stat(path, **options))
        if str(path).startswith(str(tmp_path)):
            found[stat.ST_INO], found[stat.ST_DEV] = 0, 0
        return os.stat_result(found)

    write(tmp_path, "a.yaml", BASE)
    write(tmp_path, "b.yaml", BASE)
    monkeypatch.setattr(files.os, "stat", without_inode)
    assert [Path(r.file).name for r in check([tmp_path])] == ["a.yaml", "b.yaml"]
    assert len(check([tmp_path / "a.yaml", tmp_path / "." / "a.yaml"])) == 1


def test_an_empty_folder_is_invalid(tmp_path: Path) -> None:
    (results,) = check([tmp_path, tmp_path / "."])  # once, however often it is named
    assert results.status is Status.INVALID
    assert (
        str(results.problems[0]) == f"{tmp_path}: no motor files (*.yaml, *.yml) below this folder"
    )


def test_a_pattern_no_shell_expanded_is_said_so(tmp_path: Path) -> None:
    write(tmp_path, "m.yaml", BASE)
    (result,) = check([tmp_path / "*.yaml"])  # as cmd.exe, or a quoted '*.yaml', passes it
    assert result.status is Status.INVALID
    assert str(result.problems[0]) == (
        f"{tmp_path / '*.yaml'}: no such file; a pattern such as *.yaml is not expanded here: "
        "name the folder, and every motor file below it is checked"
    )
    pattern = tmp_path / "*.yaml"
    assert len(check([pattern, pattern, tmp_path / "." / "*.yaml"])) == 1  # named twice: once
    write(tmp_path, "[m].yaml", BASE)  # a file of that name is checked
    assert [r.status for r in check([tmp_path / "[m].yaml"])] == [Status.OK]


# --- verdicts ------------------------------------------------------------------------------


def test_each_status_and_exit_code(tmp_path: Path) -> None:
    write(tmp_path, "ok.yaml", BASE + "requirements: {min_velocity: 50 mm/s}\n")
    write(tmp_path, "plain.yaml", BASE)
    results = check([tmp_path])
    assert statuses(results) == {"ok.yaml": Status.OK, "plain.yaml": Status.OK}
    assert exit_code(results) == 0
    write(tmp_path, "slow.yaml", BASE + "requirements: {min_velocity: 1 m/s}\n")
    assert exit_code(check([tmp_path])) == 1
    write(tmp_path, "bad.yaml", BASE + "stroke: 3\n")
    results = check([tmp_path])
    assert statuses(results)["bad.yaml"] is Status.INVALID
    assert exit_code(results) == 2
    assert exit_code([]) == 0


def test_a_required_mode_without_requirements_is_named(tmp_path: Path) -> None:
    """requirements.mode alone: valid and OK, and the line says that nothing holds the
    named mode to anything, rather than that the file states no requirements at all."""
    from calc.report.context import build_datasheet

    path = write(tmp_path, "m.yaml", BASE + "requirements: {mode: discrete-slip-slip}\n")
    (result,) = check([path])
    assert result.status is Status.OK
    assert render_text([result]).splitlines()[0] == (
        f"OK      {path}: valid; it states no requirements or actuator limits to hold "
        "discrete-slip-slip (requirements.mode) to"
    )
    sheet = build_datasheet(load_motor(path))
    assert sheet.requirements.summary == (
        "The motor file states no requirements and no actuator limits to hold discrete "
        "slip-slip (requirements.mode) to."
    )


def test_the_datasheet_names_the_modes_meeting_the_requirements_as_check_does(
    tmp_path: Path,
) -> None:
    """Fastest first, as check's line: the datasheet named them in the paper's order, the
    slowest of the three first, where check named the fastest as the one that meets; and
    its note under the checks table did still, below the box that named them fastest
    first."""
    from calc.report.context import build_datasheet
    from calc.report.render import render_html

    path = write(tmp_path, "m.yaml", BASE + "requirements: {min_velocity: 30 mm/s}\n")
    (result,) = check([path])
    assert render_text([result]).splitlines()[0] == (
        f"OK      {path}: continuous-slip-slip meets the requirements (also met by "
        "continuous-stick-slip, discrete-stick-slip)"
    )
    sheet = build_datasheet(load_motor(path))
    assert sheet.requirements.summary == (
        "Met by continuous slip-slip, continuous stick-slip, discrete stick-slip (positive "
        "direction)."
    )
    assert (
        "Meeting every check: continuous slip-slip, continuous stick-slip, discrete "
        "stick-slip." in render_html(sheet)
    )


def test_a_large_number_is_written_in_full_as_the_datasheet_writes_it(tmp_path: Path) -> None:
    """A limit of 120000 rpm (2 kHz): the message wrote 'frequency 1.336e+05 rpm > max
    1.2e+05 rpm', where the datasheet's checks table writes both in full."""
    from calc.report.context import build_datasheet

    limit = "actuator: {max_frequency: 120000 rpm}\nrequirements: {mode: continuous-slip-slip}\n"
    path = write(tmp_path, "m.yaml", BASE + limit)
    (result,) = check([path])
    assert result.status is Status.FAIL
    (line,) = render_text([result]).splitlines()[:1]
    said = re.search(r"frequency (\d+) rpm > max 120000 rpm", line)
    assert said is not None, line
    sheet = build_datasheet(load_motor(path))
    assert f"text='{said[1]}'" in repr(sheet)  # the same figure in its checks table


def test_a_limit_a_rounding_above_the_value_fails_and_says_both_as_written(
    tmp_path: Path,
) -> None:
    """As the README says: ς∞ of continuous stick-slip at κ = 1 is 1.6 in decimal and
    1.5999999999999999 in binary (μ0/μd = 0.176/0.16). It is held to 1.6 exactly, and the
    limit keeps its own digits: it read 'min 1.6000000000000001', its binary value."""
    path = write(tmp_path, "m.yaml", BASE + "requirements: {mode: continuous-stick-slip, "
                 "min_smoothness: 1.6}\n")  # fmt: skip
    (result,) = check([path])
    assert result.status is Status.FAIL
    first = render_text([result]).splitlines()[0]
    assert first.endswith("requirements.min_smoothness: smoothness 1.5999999999999999 < min 1.6")


def test_ok_names_the_fastest_mode_that_meets_them(tmp_path: Path) -> None:
    # table 2 at the default kappas: 68.3 (cont. slip-slip), 60.0 (cont. stick-slip),
    # 39.4, 25.3 mm/s; start-up 2.69, 1.27, 1.33, 0.90 ms
    path = write(tmp_path, "m.yaml", BASE + "requirements: {min_velocity: 30 mm/s, "
                 "max_startup_time: 2 ms}\n")  # fmt: skip
    result = check_file(str(path))
    assert result.status is Status.OK
    assert result.meeting == (Mode.CONTINUOUS_STICK_SLIP, Mode.DISCRETE_STICK_SLIP)
    assert result.mode is Mode.CONTINUOUS_STICK_SLIP
    assert render_text([result]).splitlines()[0] == (
        f"OK      {path}: continuous-stick-slip meets the requirements "
        "(also met by discrete-stick-slip)"
    )


def test_ok_names_the_mode_fastest_in_its_slower_direction(tmp_path: Path) -> None:
    """Continuous slip-slip is the faster downhill (67.4 against 58.3 mm/s), continuous
    stick-slip uphill (51.23 against 50.96 mm/s); with both directions required a mode
    counts with its slower one, as the datasheet recommends it. OK named the faster in
    the direction checked first, and the datasheet of the same file another mode."""
    from calc.report.context import build_datasheet

    path = write(tmp_path, "m.yaml", (
        "name: m\nrod_mass: 3 g\nslider_mass: 1.65 g\nstroke: 20 um\ncontact_force: 0.57 N\n"
        "friction: {dynamic: 0.2, static: 0.347}\norientation: -60 deg\n"
        "drive: {stick_slip_kappa: 0.96, slip_slip_kappa: 2.34}\n"
        "requirements: {min_velocity: 10 mm/s, direction: both}\n"
    ))  # fmt: skip
    result = check_file(str(path))
    assert result.status is Status.OK
    assert result.meeting[:2] == (Mode.CONTINUOUS_STICK_SLIP, Mode.CONTINUOUS_SLIP_SLIP)
    assert result.mode is Mode.CONTINUOUS_STICK_SLIP
    assert build_datasheet(load_motor(path)).recommendation.mode == str(result.mode)
    assert to_dict([result])["files"][0]["mode"] == "continuous-stick-slip"


def test_modes_that_tie_in_velocity_are_named_in_the_rankings_order(tmp_path: Path) -> None:
    """At kappa 0.66116 and 1.25 the discrete modes run at 32.0108 mm/s both, a unit in
    the last place apart, and share a velocity rank; within 1 kHz they alone are left.
    OK named the one a unit faster, discrete slip-slip, where `inertia modes` names the
    fastest within the limits in the ranking's order, discrete stick-slip."""
    from calc.report.context import build_datasheet
    from calc.tables import render_table

    path = write(tmp_path, "m.yaml", BASE + (
        "drive: {stick_slip_kappa: 0.6611570247933884, slip_slip_kappa: 1.25}\n"
        "actuator: {max_frequency: 1 kHz}\nrequirements: {min_velocity: 1 mm/s}\n"
    ))  # fmt: skip
    motor = load_motor(path)
    evaluation = evaluate(motor)
    tied = (Mode.DISCRETE_STICK_SLIP, Mode.DISCRETE_SLIP_SLIP)
    assert evaluation.ranking.ranks["velocity"][tied[0]] == 3
    assert evaluation.ranking.ranks["velocity"][tied[1]] == 3
    result = check_file(str(path))
    assert result.meeting == tied
    assert result.mode is Mode.DISCRETE_STICK_SLIP
    assert "fastest within the actuator limits: discrete stick-slip" in render_table(evaluation)
    assert build_datasheet(motor).recommendation.mode == str(result.mode)


def test_a_failing_value_has_the_digits_of_the_datasheets_checks_table(tmp_path: Path) -> None:
    """a_R of continuous slip-slip at kappa = 3 is 371.96 m/s² (372.0 to 4 digits), as
    the datasheet's table and reason write it; FAIL said 372, as '%g' drops the zero."""
    from calc.report.context import build_datasheet

    path = write(tmp_path, "m.yaml", BASE + (
        "drive: {slip_slip_kappa: 3}\nactuator: {max_acceleration: 100 m/s^2}\n"
        "requirements: {mode: continuous-slip-slip}\n"
    ))  # fmt: skip
    result = check_file(str(path))
    assert result.status is Status.FAIL
    line = render_text([result]).splitlines()[0]
    assert line.endswith("rod_acceleration 372.0 m/s^2 > max 100 m/s^2"), line
    reason = build_datasheet(load_motor(path)).recommendation.reason.replace("\u00a0", " ")
    assert "372.0 m/s² > 100 m/s²" in reason, reason


def test_no_requirements_is_ok_and_says_so(tmp_path: Path) -> None:
    result = check_file(str(write(tmp_path, "m.yaml", BASE)))
    assert result.status is Status.OK
    assert result.mode is None
    assert result.findings == ()
    assert render_text([result]).startswith(f"OK      {result.file}: valid; it states no ")


def test_fail_lists_each_failing_requirement_in_the_files_units(tmp_path: Path) -> None:
    text = BASE + "actuator: {max_frequency: 1 kHz}\nrequirements: {min_velocity: 0.05 m/s}\n"
    result = check_file(str(write(tmp_path, "m.yaml", text)))
    assert result.status is Status.FAIL
    # only discrete stick-slip (750 Hz) is within 1 kHz and it runs at 39.4 mm/s; the others
    # fail the frequency only: continuous slip-slip is the fastest of them
    assert result.mode is Mode.CONTINUOUS_SLIP_SLIP
    line = render_text([result]).splitlines()[0]
    assert line == (
        f"FAIL    {result.file}: no mode meets them; closest continuous-slip-slip (as close: "
        "continuous-stick-slip, discrete-stick-slip): actuator.max_frequency: frequency "
        "2.227 kHz > max 1 kHz"
    )


def test_fail_names_the_modes_as_close_as_the_closest(tmp_path: Path) -> None:
    """A step limit that continuous stick-slip fails (22.4 um) ties it with continuous
    slip-slip, which fails the start-up time, each in both directions: the line named the
    faster alone, so that who lowered max_step read only of a start-up time."""
    text = (MOTORS / "positioning-stage.yaml").read_text(encoding="utf-8")
    path = write(tmp_path, "stage.yaml", re.sub(r"max_step: .*", "max_step: 20 um", text))
    (result,) = check([path])
    assert render_text([result]).splitlines()[0] == (
        f"FAIL    {path}: no mode meets them; closest continuous-slip-slip (as close: "
        "continuous-stick-slip, discrete-slip-slip): requirements.max_startup_time (both "
        "directions): startup_time 3.915 ms > max 2 ms"
    )


def test_required_mode_and_both_directions() -> None:
    result = check_file(str(SLOW_LIFT))
    assert result.status is Status.FAIL
    assert result.mode is Mode.CONTINUOUS_SLIP_SLIP
    failures = [(f.direction, f.check.field, f.location) for f in result.failures]
    text = SLOW_LIFT.read_text().splitlines()
    assert [(d, field) for d, field, _ in failures] == [
        ("positive", "requirements.min_velocity"),  # 43.2 mm/s climbing
        ("negative", "actuator.max_acceleration"),  # a_R = 2.5 a0- = 174.5 m/s^2 going down
    ]
    for _, field, location in failures:
        assert location is not None
        assert text[location.line - 1][location.column - 1 :].startswith(field.split(".")[1])
    assert "continuous-slip-slip (required): requirements.min_velocity (positive): " in (
        render_text([result])
    )


def test_a_failure_alike_in_both_directions_is_listed_once(tmp_path: Path) -> None:
    """On a level rod (g·sin γ = 0) the negative direction is the mirror image of the
    positive one: its failures are the same, and are said once for both, in every
    format; on an inclined rod they differ and are said each with its direction."""
    level = tmp_path / "level.yaml"
    level.write_text(
        (MOTORS / "hunstig2013.yaml").read_text()
        + "requirements:\n  min_velocity: 300 mm/s\n  direction: both\n"
    )
    (result,) = check([level])
    assert [f.direction for f in result.failures] == ["positive", "negative"]
    once = "requirements.min_velocity (both directions): velocity 68.33 mm/s < min 300 mm/s"
    tied = "continuous-stick-slip, discrete-stick-slip, discrete-slip-slip"  # all fail it
    line = render_text([result]).splitlines()[0]
    assert line.endswith(f"closest continuous-slip-slip (as close: {tied}): {once}")
    (annotation,) = render_github([result]).splitlines()[:-1]
    assert annotation.endswith(f"::continuous-slip-slip: {once}")
    assert render_junit([result]).count("(both directions)") == 2  # message and text
    inclined = tmp_path / "inclined.yaml"
    inclined.write_text(level.read_text().replace("orientation: 0 deg", "orientation: 10 deg"))
    (result,) = check([inclined])
    text = render_text([result])
    assert "(both directions)" not in text
    assert "requirements.min_velocity (positive): " in text
    assert "requirements.min_velocity (negative): " in text


def test_invalid_lists_every_problem_under_one_status(tmp_path: Path) -> None:
    result = check_file(str(DATA / "invalid" / "many-problems.yaml"))
    lines = render_text([result]).splitlines()
    assert lines[0].startswith(f"INVALID {result.file}:7:11: rod_mass: ")
    assert [line[:8] for line in lines[1:4]] == [" " * 8] * 3
    assert lines[3].endswith("colour: unknown key; expected one of: name, description, "
                             "rod_mass, slider_mass, stroke, contact_force, friction, "
                             "orientation, gravity, drive, actuator, requirements")  # fmt: skip
    assert lines[4] == "1 file: 0 OK, 0 FAIL, 1 INVALID"


REQUIREMENT_VALUES = {
    "min_velocity": ("mm/s", 1e-3, st.floats(5, 120)),
    "max_startup_time": ("ms", 1e-3, st.floats(0.3, 5)),
    "min_smoothness": ("", 1.0, st.floats(0.3, 5)),
    "max_frequency": ("kHz", 1e3, st.floats(0.3, 5)),
}
QUANTITY = {"min_velocity": "velocity", "max_startup_time": "startup_time",
            "min_smoothness": "smoothness", "max_frequency": "frequency"}  # fmt: skip


@settings(max_examples=60, deadline=None)
@given(
    chosen=st.dictionaries(
        st.sampled_from(sorted(REQUIREMENT_VALUES)),
        st.floats(0, 1),
        min_size=1,
    ),
    data=st.data(),
    gamma=st.floats(-30, 30),
    direction=st.sampled_from(["positive", "negative", "both"]),
    required=st.none() | st.sampled_from(list(Mode)),
)
def test_verdict_against_the_evaluation(chosen, data, gamma, direction, required) -> None:  # type: ignore[no-untyped-def]
    """The status and the reported mode, recomputed from `evaluate` directly."""
    limits = {name: data.draw(REQUIREMENT_VALUES[name][2], label=name) for name in chosen}
    lines = [f"  {n}: {v!r} {REQUIREMENT_VALUES[n][0]}".rstrip() for n, v in limits.items()]
    lines.append(f"  direction: {direction}")
    if required is not None:
        lines.append(f"  mode: {required}")
    text = BASE + f"orientation: {gamma!r} deg\nrequirements:\n" + "\n".join(lines) + "\n"
    motor = parse_motor(text)
    directions = ["positive", "negative"] if direction == "both" else [direction]
    results = {d: evaluate(motor, direction=d) for d in directions}  # type: ignore[arg-type]

    def meets(mode: Mode) -> bool:
        for d in directions:
            r = results[d].mode(mode)
            for name, number in limits.items():
                value, limit = getattr(r, QUANTITY[name]), number * REQUIREMENT_VALUES[name][1]
                if (value < limit) if name.startswith("min") else (value > limit):
                    return False
        return True

    candidates = [required] if required else list(Mode)
    meeting = [m for m in candidates if meets(m)]
    result = _check_text(text)
    assert result.status is (Status.OK if meeting else Status.FAIL)
    if meeting:
        fastest = max(meeting, key=lambda m: min(results[d].mode(m).velocity for d in directions))
        assert result.mode is fastest
    elif required:
        assert result.mode is required
    assert all(not f.check.passed for f in result.failures)
    assert bool(result.failures) is (not meeting)


def _check_text(text: str) -> FileResult:
    """The check of a file holding ``text`` (hypothesis runs many: no fixture folder)."""
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "motor.yaml"
        path.write_text(text, encoding="utf-8")
        return check_file(str(path))


# --- unreadable files ----------------------------------------------------------------------


def test_unreadable_files_are_invalid_and_the_check_goes_on(tmp_path: Path) -> None:
    write(tmp_path, "a-good.yaml", BASE)
    (tmp_path / "b-folder.yaml").mkdir()
    (tmp_path / "c-broken.yaml").symlink_to(tmp_path / "gone.yaml")
    write(tmp_path, "d-good.yaml", BASE)
    results = check([tmp_path])
    assert [r.status for r in results] == [
        Status.OK, Status.INVALID, Status.INVALID, Status.OK,
    ]  # fmt: skip
    lines = render_text(results).splitlines()
    assert lines[1] == f"INVALID {tmp_path}/b-folder.yaml: is a directory, not a motor file"
    assert lines[2] == (
        f"INVALID {tmp_path}/c-broken.yaml: broken symbolic link to '{tmp_path}/gone.yaml'"
        "; point it at the motor file, or give the file's own path"
    )
    assert lines[4] == "4 files: 2 OK, 0 FAIL, 2 INVALID"


def test_permission_denied_is_invalid_and_the_check_goes_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    secret = write(tmp_path, "a-secret.yaml", BASE)
    write(tmp_path, "b-good.yaml", BASE)
    real_open = Path.open

    def refuse(self: Path, *args: object, **kwargs: object):  # type: ignore[no-untyped-def]
        if self.name == secret.name:
            raise PermissionError(13, "Permission denied")
        return real_open(self, *args, **kwargs)  # type: ignore[call-overload]

    # CI runs as root, which reads every file whatever its mode: refuse the open instead
    monkeypatch.setattr(Path, "open", refuse)
    results = check([tmp_path])
    assert [r.status for r in results] == [Status.INVALID, Status.OK]
    assert str(results[0].problems[0]) == f"{secret}: cannot read: Permission denied"


def test_a_folder_that_cannot_be_read_is_reported_once(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Found below one path and named as another, in either order, an unreadable folder
    is one INVALID line, as a file reached twice is one result."""
    locked = tmp_path / "tree" / "locked"
    write(locked, "hidden.yaml", BASE)
    write(tmp_path / "tree", "seen.yaml", BASE)
    real_scandir = os.scandir

    def refuse(path: Any = ".") -> Any:
        if os.path.samefile(path, locked):
            raise PermissionError(13, "Permission denied", str(path))
        return real_scandir(path)

    # CI runs as root, which reads every folder whatever its mode: refuse the listing
    monkeypatch.setattr(os, "scandir", refuse)
    for paths in ([tmp_path / "tree", locked], [locked, tmp_path / "tree"]):
        assert render_text(check(paths)).splitlines() == [
            f"INVALID {locked}: cannot read the directory: Permission denied",
            f"OK      {tmp_path}/tree/seen.yaml: valid; it states no requirements or actuator "
            "limits",
            "2 files: 1 OK, 0 FAIL, 1 INVALID",
        ]


def test_files_and_folders_named_or_found_that_cannot_be_read(
    tmp_path: Path, inertia_command: str
) -> None:
    """Real permissions, through the installed command: a file named on the command line
    that cannot be read is INVALID like one found in a folder, and so is a folder that
    cannot be read (os.walk passes over it unless asked); the others are still checked."""
    good = write(tmp_path, "good.yaml", BASE)
    secret = write(tmp_path, "secret.yaml", BASE)
    locked = tmp_path / "tree" / "locked"
    locked.mkdir(parents=True)
    write(locked, "hidden.yaml", BASE)
    write(tmp_path / "tree", "seen.yaml", BASE)
    secret.chmod(0)
    locked.chmod(0)
    try:
        command = [inertia_command, "check", "secret.yaml", "good.yaml", "tree"]
        done = subprocess.run(unprivileged(command), capture_output=True,
                              text=True, check=False, cwd=tmp_path)  # fmt: skip
        made = subprocess.run(
            unprivileged(
                [inertia_command, "datasheet", "secret.yaml", "good.yaml", "-o", "out",
                 "--format", "html"]
            ),
            capture_output=True, text=True, check=False, cwd=tmp_path,
        )  # fmt: skip
    finally:
        secret.chmod(0o644)
        locked.chmod(0o755)
    assert done.returncode == 2, done.stderr
    assert done.stdout.splitlines() == [
        "INVALID secret.yaml: cannot read: Permission denied",
        f"OK      {good.name}: valid; it states no requirements or actuator limits",
        "INVALID tree/locked: cannot read the directory: Permission denied",
        "OK      tree/seen.yaml: valid; it states no requirements or actuator limits",
        "4 files: 2 OK, 0 FAIL, 2 INVALID",
    ]
    assert made.returncode == 2
    assert made.stderr.splitlines()[-1] == "secret.yaml: cannot read: Permission denied"
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["index.html", "m.html"]


# --- the bundled motors and the corpus -----------------------------------------------------


def test_every_bundled_motor_passes() -> None:
    results = check([MOTORS])
    assert len(results) >= 4
    assert {r.status for r in results} == {Status.OK}, render_text(results)
    # the examples state requirements and actuator limits, and one needs a climbing rod
    examples = [r for r in results if r.motor and r.motor.requirements]
    assert len(examples) >= 3
    assert all(r.motor and r.motor.actuator for r in examples)
    assert any(r.motor and r.motor.orientation > 0 for r in examples)
    assert any(r.verdict and r.verdict.required_mode for r in examples)


def test_the_corpus_is_large_enough() -> None:
    assert len(CORPUS) >= 40


def test_the_whole_corpus_is_invalid_with_its_expected_lines() -> None:
    results = check([DATA / "invalid"])
    assert [Path(r.file) for r in results] == CORPUS
    for result in results:
        assert result.status is Status.INVALID, result.file
        shown = "\n".join(str(p) for p in result.problems)
        for line in Path(result.file).read_text(encoding="utf-8").splitlines():
            if line.startswith("# expect: "):
                expect = line.removeprefix("# expect: ")
                assert (f"{result.file}:{expect}" if expect[0].isdigit() else expect) in shown


# --- the command ---------------------------------------------------------------------------


def test_readme_example_is_what_the_command_prints(monkeypatch: pytest.MonkeyPatch) -> None:
    """The console block of the README's 'Checking motor specs in CI', run for real."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("### `inertia check [PATHS...]`", 1)[1]
    block = re.search(r"```console\n\$ (inertia check [^\n]*)\n(.*?)```", section, re.S)
    assert block is not None
    args = block.group(1).split()[2:]
    monkeypatch.chdir(ROOT)
    result = runner.invoke(app, ["check", *args])
    assert result.stdout == block.group(2)
    assert result.exit_code == 2


@pytest.mark.parametrize(
    ("given", "said"), [("motors", "the str 'motors'"), (Path("motors"), "the path 'motors'")]
)
def test_one_path_for_the_list_of_paths_is_a_type_error(given: str | Path, said: str) -> None:
    # a str is a sequence of its letters: check("motors") checked 'm', 'o', 't', 'r'
    # and 's', five INVALID files; a Path failed with "'PosixPath' object is not iterable"
    with pytest.raises(TypeError, match=re.escape(f"{said}; give a list of them, ['motors']")):
        check(given)  # type: ignore[arg-type]


def test_default_path_is_motors(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["check"])
    assert result.exit_code == 2
    # the folder checked by default, missing, is said to be the default, with what to give
    assert result.stdout.splitlines()[0] == (
        "INVALID motors: no such folder here; it is what is checked when no path is given: "
        "name the motor files or folders to check, such as 'inertia check my-motor.yaml'"
    )
    named = runner.invoke(app, ["check", "motors"])  # named, it is a path like any other
    assert named.stdout.splitlines()[0] == "INVALID motors: no such file; check the path"
    write(tmp_path, "motors/m.yaml", BASE)
    result = runner.invoke(app, ["check"])
    assert result.exit_code == 0
    assert result.stdout.startswith("OK      motors/m.yaml: ")


def test_bad_option_is_one_line_on_stderr() -> None:
    result = runner.invoke(app, ["check", "--format", "xml"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert "inertia check: --format: " in result.stderr
    assert len(result.stderr.splitlines()) == 1


@pytest.mark.parametrize(
    ("files", "code"),
    [(["motors"], 0), (["motors", str(SLOW_LIFT)], 1), ([str(SLOW_LIFT), str(CORPUS[0])], 2)],
)
def test_installed_command_exit_codes(inertia_command: str, files: list[str], code: int) -> None:
    done = subprocess.run(
        [inertia_command, "check", *files], capture_output=True, text=True, check=False, cwd=ROOT
    )
    assert done.returncode == code, done.stdout + done.stderr
    assert done.stderr == ""
    assert "Traceback" not in done.stdout
    assert done.stdout.splitlines()[-1].startswith(f"{len(discover_all(files))} file")


def discover_all(files: list[str]) -> list[str]:
    return [f for given in files for f in discover(str(ROOT / given))]


def _exponent(unit: str) -> st.SearchStrategy[str]:
    return st.builds(lambda m, e: f"{m!r}e{e} {unit}", st.floats(1, 9.9), st.integers(-30, 30))


@settings(max_examples=150, deadline=None)
@given(
    slider=_exponent("kg"), stroke=_exponent("m"), force=_exponent("N"),
    gamma=st.floats(-179.9, 179.9), gravity=_exponent("m/s^2"),
    stick=st.floats(1e-9, 1.0), slip=st.floats(1.0 + 1e-9, 1e9),
)  # fmt: skip
def test_extreme_motors_never_break_the_check(  # type: ignore[no-untyped-def]
    slider, stroke, force, gamma, gravity, stick, slip
) -> None:
    """Any file the loader takes is checked without an exception, and its JSON is finite."""
    import json
    import warnings

    from calc.check import render_github, render_junit, to_dict

    text = (
        f"name: x\nrod_mass: 1 g\nslider_mass: {slider}\nstroke: {stroke}\n"
        f"contact_force: {force}\nfriction: {{dynamic: 0.16, static: 0.176}}\n"
        f"orientation: {gamma!r} deg\ngravity: {gravity}\n"
        f"drive: {{stick_slip_kappa: {stick!r}, slip_slip_kappa: {slip!r}}}\n"
        "actuator: {max_frequency: 5 kHz, max_acceleration: 3000 m/s^2}\n"
        "requirements: {min_velocity: 30 mm/s, max_startup_time: 2 ms, min_smoothness: 1,\n"
        "  min_step: 1 um, max_step: 1 m, direction: both}\n"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow or invalid-value warnings either
        results = [_check_text(text)]
        json.dumps(to_dict(results), allow_nan=False)
        render_text(results), render_junit(results), render_github(results)


def test_a_limit_changed_in_python_is_not_located_at_the_files_line() -> None:
    """A check of a variant's requirement (Motor.replace) was located at the line of the
    file's own limit, which the variant does not have; it now has none, while a
    limit the variant keeps has the file's."""
    text = BASE + "requirements:\n  min_velocity: 300 mm/s\n  max_frequency: 1 Hz\n"
    motor = parse_motor(text, "lab.yaml")
    variant = motor.replace(requirements={"min_velocity": "400 mm/s", "max_frequency": "1 Hz"})
    located = {}
    for checked in (motor, variant):
        result = FileResult("lab.yaml", Status.FAIL, 0.0, check_requirements(checked))
        located[checked is variant] = {f.check.field: f.location for f in result.failures}
    assert {field: (where.line, where.column) for field, where in located[False].items()} == {  # type: ignore[union-attr]
        "requirements.min_velocity": (8, 3),
        "requirements.max_frequency": (9, 3),
    }
    assert located[True] == {
        "requirements.min_velocity": None,
        "requirements.max_frequency": located[False]["requirements.max_frequency"],
    }
