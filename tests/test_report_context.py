"""calc.report.context: the datasheet's numbers, recommendation and provenance."""

from __future__ import annotations

import base64
import datetime as dt
import hashlib
import math
import re
from collections.abc import Iterator, Sequence
from typing import Any
from unittest import mock

import numpy as np
import pytest
from conftest import PAPER_MOTOR, ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq
from test_datasheet_motors import INCLINED

from calc import __version__, load_motor
from calc.errors import InputError, shortened
from calc.evaluation import Sweep, evaluate, sweep
from calc.modes import Mode
from calc.motor import Motor
from calc.motorfile import parse_motor
from calc.report.context import (
    JUMP_RESOLUTION,
    JUMP_STEPS_MAX,
    _figure_sweep,
    _kappas,
    build_datasheet,
    build_date,
    index_entry,
)
from calc.report.plots import Plot, svg_data_url
from calc.report.render import render_html
from calc.requirements import check_requirements
from calc.startup import continuous_cycle, mean_velocities

DATE = dt.date(2023, 11, 14)
NBSP = "\u00a0"
DIRECTIONS = ("positive", "negative")
# display unit of each row (the table of `inertia modes`): value shown = SI * factor
ROWS = {
    "rod acceleration factor": ("kappa", 1.0),
    "rod acceleration": ("rod_acceleration", 1.0),
    "period": ("period", 1e6),
    "drive frequency": ("frequency", 1.0),
    "steady-state step": ("step", 1e6),
    "steady-state velocity": ("velocity", 1e3),
    "start-up periods": ("startup_periods", 1.0),
    "start-up time": ("startup_time", 1e6),
    "smoothness": ("smoothness", 1.0),
}


def _undrawn(alt: str) -> Plot:
    """A figure of nothing, with the text alternative given."""
    svg = b'<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"/>'
    return Plot(svg_data_url(svg), alt, 10.0, 10.0)


def _kappa_undrawn(sweeps: Sequence[Sweep], evaluations: Sequence[Any], alt: str) -> Plot:
    assert len(sweeps) == len(evaluations)  # one of each per direction, as kappa_plot takes
    return _undrawn(alt)


def _motion_undrawn(
    trajectories: Sequence[Any], titles: Sequence[str], alt: str, salt: str = "motion",
    **apart: bool,
) -> Plot:  # fmt: skip
    assert len(trajectories) == len(titles)  # as motion_plot takes them
    return _undrawn(alt)


@pytest.fixture(autouse=True)
def _figures_drawn_only_where_read(request: pytest.FixtureRequest) -> Iterator[None]:
    """The figures are drawn for the tests marked ``drawn`` (and the module's shared
    datasheets) only: the others read the datasheet's numbers and words, while drawing
    its figures takes nearly all of the time a datasheet takes to build (plots 0.55 s,
    evaluation 0.016 s, in benchmarks/datasheet_speed.py). test_report_plots.py and
    the rendering tests draw them, from these same contexts."""
    if request.node.get_closest_marker("drawn"):
        yield
        return
    with mock.patch.multiple(
        "calc.report.context", kappa_plot=_kappa_undrawn, motion_plot=_motion_undrawn
    ):
        yield


@pytest.fixture(scope="module")
def paper_sheet(paper_motor):  # type: ignore[no-untyped-def]
    return build_datasheet(paper_motor, date=DATE)


def test_a_datasheets_date_is_a_date(paper_motor: Motor) -> None:
    """date="2024-05-01" was "'str' object has no attribute 'isoformat'" from deep inside,
    and a datetime printed its time of day beside the date, '2024-05-01T13:45:00'."""
    with pytest.raises(
        TypeError,
        match=r"^date: expected a datetime\.date, not the str '2024-05-01'; such as "
        r"datetime\.date\.fromisoformat\('2024-05-01'\)$",
    ):
        build_datasheet(paper_motor, date="2024-05-01")  # type: ignore[arg-type]
    sheet = build_datasheet(paper_motor, date=dt.datetime(2024, 5, 1, 13, 45))
    assert sheet.provenance.date == "2024-05-01"


@pytest.fixture(scope="module")
def inclined():  # type: ignore[no-untyped-def]
    return parse_motor(INCLINED, "inclined.yaml")


@pytest.fixture(scope="module")
def inclined_sheet(inclined):  # type: ignore[no-untyped-def]
    """The inclined motor's datasheet, built once for the tests that read it (a
    frozen object: none can change it for the next)."""
    return build_datasheet(inclined, date=DATE)


def test_table_two_values_are_the_evaluation(paper_motor, paper_sheet) -> None:  # type: ignore[no-untyped-def]
    (sheet,) = paper_sheet.sheets  # gamma = 0: one direction
    expected = evaluate(paper_motor)
    assert [c.mode for c in sheet.columns] == [str(m) for m in Mode]  # the paper's order
    assert {row.name for row in sheet.rows} == set(ROWS)
    for row in sheet.rows:
        field, factor = ROWS[row.name]
        for cell, result in zip(row.cells, expected.modes, strict=True):
            # the same float times the display unit, as `inertia modes` computes it
            assert cell.value == getattr(result, field) * factor
            # a range of equations with an en dash, as the sheet's 'figures 6–9'
            assert cell.equation == result.mode.equations.get(field, "").replace("-", "–")
    # table 2 of the paper: every indicator of every mode carries its equation number
    for row in sheet.rows:
        if row.name in ("period", "steady-state step", "start-up time", "steady-state velocity"):
            assert all(cell.equation for cell in row.cells)
    startup = next(row for row in sheet.rows if row.name == "start-up time")
    assert startup.cells[3].equation == "55–56, 60"  # continuous slip-slip
    assert next(r.mode for r in expected.modes) is Mode.DISCRETE_STICK_SLIP
    ranks = {row.name: [c.value for c in row.cells] for row in sheet.ranks}
    assert ranks["rank by velocity"] == [expected.ranking.ranks["velocity"][m] for m in Mode]


@pytest.mark.parametrize(("kappa", "periods"), [(1.0, 2), (0.001, 1)])
def test_a_start_up_time_cites_the_closed_form_only_where_it_is_that(
    kappa: float, periods: int
) -> None:
    """Eq. (31) is continuous stick-slip's T·p = 2T, for its p_0.99 = 2 of 'all relevant
    systems'; at a stick-slip kappa of 0.001 the first period already reaches 0.99·v̄∞,
    T·p = T, and the table cited (31) beside a value half of it."""
    text = _with("").replace("stick_slip_kappa: 1.0", f"stick_slip_kappa: {kappa}")
    (sheet,) = build_datasheet(parse_motor(text), date=DATE).sheets
    rows = {row.name: row for row in sheet.rows}
    continuous = 1  # continuous stick-slip, in the paper's order of the columns
    period = rows["period"].cells[continuous].value
    startup = rows["start-up time"].cells[continuous]
    assert rows["start-up periods"].cells[continuous].value == periods
    # T·p and T are each an SI float times 1e6: p·T within a few units in the last place
    assert startup.value == pytest.approx(periods * period, rel=1e-15)
    assert startup.equation == ("31" if periods == 2 else "")


def test_table_two_has_the_digits_of_inertia_modes_at_a_tie() -> None:
    """mu_0 = 1.5 mu_d at kappa = 2 makes continuous slip-slip's step 7/6 of the stroke:
    7152.845 µm for 6131.01 µm, a tie at 6 digits. The float of that step, 0.007152845 m,
    lies below it (7152.8449999999997 µm), and `inertia modes` writes 7152.84; the
    datasheet, which divided by 1e-6, wrote 7152.85."""
    from decimal import Decimal

    from calc.tables import render_table

    text = (
        PAPER_MOTOR.read_text(encoding="utf-8")
        .replace("stroke: 25 um", "stroke: 6131.01 um")
        .replace("dynamic: 0.16", "dynamic: 0.0232")
        .replace("static: 0.176", "static: 0.0348")
    )
    motor = parse_motor(text)
    step = evaluate(motor).mode("continuous-slip-slip").step
    exact = Decimal(step) * 10**6  # the float's own value, in µm, without rounding
    assert f"{exact:.6g}" == "7152.84"
    modes = render_html(build_datasheet(motor, date=DATE)).partition('<table class="modes">')[2]
    assert ">7152.84</span>" in modes
    assert "7152.85" not in modes
    assert "7152.84" in render_table(evaluate(motor))


def test_best_cells_and_recommended_column(paper_sheet) -> None:  # type: ignore[no-untyped-def]
    (sheet,) = paper_sheet.sheets
    rows = {row.name: row for row in sheet.rows}
    best = [c.best for c in rows["steady-state velocity"].cells]
    assert best == [False, False, False, True]  # continuous slip-slip is fastest at kappa 2
    assert [c.best for c in rows["start-up time"].cells] == [False, False, True, False]
    assert [c.recommended for c in sheet.columns] == [False, False, False, True]


def test_derived_quantities_of_section_2_3(paper_sheet) -> None:  # type: ignore[no-untyped-def]
    derived = {(d.symbol.base, d.symbol.sub, d.symbol.sup): d.values for d in paper_sheet.derived}
    # F_c = F_M - m_S g = 1 - 1.4e-3 * 9.81; a0+ = mu_0 F_c / m_S (table 1 of the paper)
    assert derived[("F", "c", "")] == pytest.approx((0.986266,), rel=1e-12)
    assert derived[("a", "0", "+")] == pytest.approx((0.176 * 0.986266 / 1.4e-3,), rel=1e-12)
    assert derived[("a", "d", "−")] == pytest.approx((-0.16 * 0.986266 / 1.4e-3,), rel=1e-12)
    assert paper_sheet.symmetric


def test_parameters_as_written(paper_sheet) -> None:  # type: ignore[no-untyped-def]
    values = {p.name: p.value for p in paper_sheet.parameters}
    assert values["maximum rod displacement"] == "25 µm"
    assert values["gravitational acceleration"] == "9.81 m/s²"
    assert values["angle of rod orientation"] == "0°"
    assert values["coefficient of static friction"] == "0.176"
    notes = {p.name: p.note for p in paper_sheet.parameters}
    assert notes["gravitational acceleration"] == ""  # written in the file


def test_friction_coefficients_keep_every_digit_written() -> None:
    text = INCLINED.replace("dynamic: 0.2", "dynamic: 0.1234567").replace(
        "static: 0.24", "static: 0.12345678"
    )
    values = {p.name: p.value for p in build_datasheet(parse_motor(text), date=DATE).parameters}
    assert values["coefficient of sliding friction"] == "0.1234567"  # not 0.123457
    assert values["coefficient of static friction"] == "0.12345678"

    text = INCLINED.replace("stick_slip_kappa: 0.8", "stick_slip_kappa: 0.61234567")
    points = build_datasheet(parse_motor(text), date=DATE).operating_points
    assert [p.value for p in points] == ["0.61234567", "3"]  # as written, not to 6 digits


def test_defaults_are_marked() -> None:
    motor = parse_motor(INCLINED.replace("orientation: 30 deg\n", ""), "x.yaml")
    notes = {p.name: p.note for p in build_datasheet(motor, date=DATE).parameters}
    assert notes["gravitational acceleration"] == "default"
    assert notes["angle of rod orientation"].startswith("default")


def test_a_value_given_to_replace_is_not_marked_default() -> None:
    """A variant's values are those given to Motor.replace, not defaults, though its
    source (the file it varies) does not write them; a value the variant takes from a
    default is still marked."""
    motor = parse_motor(INCLINED, "x.yaml")  # no gravity
    variant = motor.replace(gravity="1.62 m/s^2", drive={"stick_slip_kappa": 0.5})
    sheet = build_datasheet(variant, date=DATE)
    notes = {p.name: (p.value, p.note) for p in sheet.parameters}
    assert notes["gravitational acceleration"] == ("1.62 m/s²", "")
    assert notes["angle of rod orientation"] == ("30°", "0°: horizontal")
    # the drive given anew: its stick-slip kappa as given, its slip-slip kappa Drive's
    assert [(p.value, p.note) for p in sheet.operating_points] == [
        ("0.5", "0 < κ ≤ 1"),
        ("2", "default; κ > 1"),
    ]
    # a variant that changes something else keeps the file's defaults marked
    notes = {p.name: p.note for p in build_datasheet(motor.replace(stroke="30 um")).parameters}
    assert notes["gravitational acceleration"] == "default"


def test_the_provenance_of_a_variant_names_what_was_changed() -> None:
    """A variant's datasheet gave the file it varies and that file's SHA-256 as its input,
    as if its values were the file's; it now says which were changed, and a value given
    again as it was is no change."""
    from calc.report.render import render_html

    motor = parse_motor(INCLINED, "x.yaml")
    assert build_datasheet(motor, date=DATE).provenance.varied == ""
    assert motor.replace(stroke=motor.stroke).varied == ()
    variant = motor.replace(gravity="1.62 m/s^2").replace(slider_mass="3 g", stroke="30 um")
    assert variant.varied == ("gravity", "slider_mass", "stroke")
    sheet = build_datasheet(variant, date=DATE)
    said = ", with gravity, slider mass and stroke changed in Python (Motor.replace)"
    assert sheet.provenance.varied == said
    assert f"<code>x.yaml</code>{said}</td>" in render_html(sheet)


def test_a_field_changed_back_is_no_longer_varied() -> None:
    """A field changed and then changed back, or given the file's value in another unit,
    stayed in Motor.varied, so that the datasheet said it was changed; a variant is now
    compared with the motor as read, field by field, exactly in SI."""
    motor = parse_motor(INCLINED, "x.yaml")
    back = motor.replace(stroke="30 um").replace(stroke="20 um")
    assert back.varied == ()
    assert build_datasheet(back, date=DATE).provenance.varied == ""
    assert back == motor  # equal in every field and in what was varied
    assert motor.replace(stroke="30 um").replace(stroke="0.02 mm").varied == ()
    # the value of the file, not the one before: changed twice, it is still changed
    twice = motor.replace(stroke="30 um").replace(stroke="40 um")
    assert twice.varied == ("stroke",)
    assert twice == motor.replace(stroke="40 um")
    # one field changed back leaves the others, in the order they were first changed
    mixed = motor.replace(gravity="1.62 m/s^2", stroke="30 um").replace(gravity="9.81 m/s^2")
    assert mixed.varied == ("stroke",)
    assert mixed.replace(stroke="20.0 um", gravity="1 g0").varied == ("gravity",)
    # a section given again with the file's values is no change; one value off is
    friction = {"dynamic": motor.friction.dynamic, "static": motor.friction.static}
    assert motor.replace(friction=friction).varied == ()
    assert motor.replace(friction={**friction, "static": 0.2}).varied == ("friction",)
    # no rounding is forgiven: the float after 20 um is another stroke
    assert motor.replace(stroke="20.000000000000004 um").varied == ("stroke",)


def test_negative_direction_for_an_inclined_rod(inclined, inclined_sheet) -> None:  # type: ignore[no-untyped-def]
    sheet = inclined_sheet
    assert not sheet.symmetric
    assert [s.direction for s in sheet.sheets] == ["positive", "negative"]
    negative = evaluate(inclined, direction="negative")
    rows = {row.name: row for row in sheet.sheets[1].rows}
    for cell, result in zip(rows["steady-state velocity"].cells, negative.modes, strict=True):
        assert cell.value == pytest.approx(result.velocity * 1e3, rel=1e-15)
    # climbing is slower than descending in every mode
    positive = evaluate(inclined)
    assert all(n.velocity > p.velocity for n, p in zip(negative.modes, positive.modes, strict=True))
    assert [d.values for d in sheet.derived][1] == pytest.approx(
        (float(positive.accelerations.a0_plus), float(negative.accelerations.a0_plus))
    )


def test_no_gravity_along_the_rod_is_symmetric() -> None:
    flat = parse_motor(INCLINED.replace("orientation: 30 deg", "orientation: 0 deg"))
    weightless = parse_motor(INCLINED + "gravity: 0 m/s^2\n")
    assert flat.symmetric
    assert weightless.symmetric
    assert not parse_motor(INCLINED).symmetric


@pytest.mark.parametrize(
    ("direction", "why"),
    [
        ("  direction: positive\n", "the requirements name the other direction only"),
        ("", "the file sets no requirements.direction, which is positive by default"),
    ],
)
@pytest.mark.parametrize("section", ["requirements", "actuator"])
def test_the_direction_not_checked_is_said_why(section: str, direction: str, why: str) -> None:
    """An inclined rod checked in the positive direction only: the note under its checks
    says whether the file asked for that or left requirements.direction at its default;
    a file that names no direction (or states actuator limits only) does not 'name the
    other direction only'."""
    checks = (
        "requirements:\n  min_velocity: 30 mm/s\n"
        if section == "requirements"
        else "actuator:\n  max_frequency: 3 kHz\n"
    )
    if section == "actuator" and direction:
        checks += "requirements:\n" + direction
    elif section == "requirements":
        checks += direction
    text = INCLINED.split("actuator:")[0] + checks
    sheet = build_datasheet(parse_motor(text, "one-way.yaml"), date=DATE)
    positive, negative = sheet.sheets
    assert positive.checked
    assert positive.unchecked == ""
    assert not negative.checked
    assert negative.unchecked == f"Negative direction: not checked; {why}" + (
        " (direction: both checks both)." if "default" in why else "."
    )
    assert negative.unchecked in render_html(sheet)


DEFAULTED = "the file sets no requirements.direction, which is positive by default"
NAMED = "the requirements name the other direction only"


@pytest.mark.parametrize(
    ("written", "given", "unchecked", "why"),
    [
        ("  direction: both\n", {"min_velocity": "30 mm/s"}, "negative", DEFAULTED),
        ("", {"min_velocity": "30 mm/s", "direction": "negative"}, "positive", NAMED),
        ("", {"min_velocity": "30 mm/s", "direction": "positive"}, "negative", NAMED),
    ],
)
def test_the_direction_not_checked_of_a_variant_is_said_why_by_its_own_requirements(
    written: str, given: dict[str, str], unchecked: str, why: str
) -> None:
    """A variant given requirements of its own (Motor.replace) is not checked in one
    direction for its requirements' reason, not its file's: requirements without a
    direction, from a file whose requirements say 'both', were said to 'name the other
    direction only'; a negative direction given to a variant of a file that names none
    was said to be the positive default."""
    text = INCLINED.split("actuator:")[0] + "requirements:\n  min_velocity: 30 mm/s\n" + written
    variant = parse_motor(text, "m.yaml").replace(requirements=given)
    sheets = {s.direction: s for s in build_datasheet(variant, date=DATE).sheets}
    expected = f"{unchecked.capitalize()} direction: not checked; {why}"
    assert sheets[unchecked].unchecked.startswith(expected)
    assert sheets["negative" if unchecked == "positive" else "positive"].unchecked == ""


def test_the_direction_not_checked_of_a_motor_built_in_python_is_said_why() -> None:
    """A motor with no file whose requirements name no direction is checked in the
    positive direction by default, not because its requirements 'name the other
    direction only'."""
    read = parse_motor(INCLINED.split("actuator:")[0] + "requirements:\n  min_velocity: 30 mm/s\n")
    built = Motor(**{name: getattr(read, name) for name in read.model_fields_set})
    assert built.source is None
    negative = build_datasheet(built, date=DATE).sheets[1]
    assert negative.unchecked.startswith(f"Negative direction: not checked; {DEFAULTED}")


def test_checks_are_those_of_check_requirements(inclined, inclined_sheet) -> None:  # type: ignore[no-untyped-def]
    sheet = inclined_sheet
    verdict = check_requirements(inclined)
    for direction_sheet in sheet.sheets:
        expected = [v for v in verdict.verdicts if v.direction == direction_sheet.direction]
        assert direction_sheet.checked
        fields = [row.field for row in direction_sheet.checks]
        assert fields == [c.field for c in expected[0].checks]
        for index, row in enumerate(direction_sheet.checks):
            assert [c.passed for c in row.cells] == [v.checks[index].passed for v in expected]
    assert sheet.requirements.stated
    assert sheet.requirements.passed == verdict.passed


def test_a_check_that_fails_never_shows_its_limit() -> None:
    """Values close to their limits: each cell of the checks table has the digits that
    tell it from the limit written beside it, so that 68.3283 mm/s against '≥ 68.33
    mm/s' reads 68.328 FAIL, not 68.33 FAIL, and 2694.21 µs against '≤ 2694.2 µs'
    not 2694 FAIL."""
    sheet = build_datasheet(
        parse_motor(
            _with(
                "actuator:\n  max_frequency: 2226.99 Hz\nrequirements:\n"
                "  min_velocity: 68.33 mm/s\n  max_startup_time: 2694.2 us\n"
            )
        ),
        date=DATE,
    )
    html = render_html(sheet)
    table = html.partition('<table class="checks">')[2].partition("</table>")[0]
    rows = re.findall(r'<tr><th scope="row">.*?</tr>', table, flags=re.S)
    assert len(rows) == 3
    cells = []
    for row in rows:
        relation, limit = re.findall(
            r'<td class="num[^"]*"><span class="value">([≥≤]) ([\d.]+)<', row
        )[0]
        for shown, mark in re.findall(r'>([\d.]+)<br><span class="mark">(pass|fail)<', row):
            met = float(shown) >= float(limit) if relation == "≥" else float(shown) <= float(limit)
            assert met == (mark == "pass"), (relation, limit, shown, mark)
            cells.append(shown)
    assert len(cells) == 3 * 4
    # a little too wide for the limit column at 8.5 pt, and set at 7 pt
    assert '<td class="num fit-1"><span class="value">≥ 68.33</span> mm/s</td>' in html
    assert '<td class="num"><span class="value">≤ 2694.2</span> µs</td>' in html
    assert "68.328<br>" in html  # continuous slip-slip, 68.3283 mm/s
    # and far from the limit, 4 significant digits with their trailing zeros
    assert "1334<br>" in html  # discrete stick-slip, 1333.57 µs
    steps = build_datasheet(parse_motor(_with("requirements:\n  min_step: 20 um\n")), date=DATE)
    assert [c.text for c in steps.sheets[0].checks[0].cells] == ["52.50", "38.10", "22.73", "30.68"]
    metres = build_datasheet(parse_motor(_with("requirements:\n  min_step: 1 m\n")), date=DATE)
    # 0.0000525 m reads badly, and 1 m in µm (1000000) too: mm is where both read
    (row,) = metres.sheets[0].checks
    assert (row.limit_text, row.unit) == ("1000", "mm")
    assert [c.text for c in row.cells] == ["0.05250", "0.03810", "0.02273", "0.03068"]


def test_a_check_that_reads_badly_in_the_file_unit_is_shown_with_another_prefix(  # type: ignore[no-untyped-def]
    paper_motor,
) -> None:
    """A 0.5 µm stroke and a 2 µm step written in mm: the row, limit and values, is in
    µm (0.0006136 mm would be three zeros to count), and so is the failure the reason
    names. Each step is the paper motor's over 50: at a fixed kappa every closed form is
    proportional to the stroke."""
    text = _with("requirements:\n  min_step: 0.002 mm\n").replace(
        "stroke: 25 um ", "stroke: 0.0005 mm"
    )
    (row,) = build_datasheet(parse_motor(text), date=DATE).sheets[0].checks
    paper = evaluate(paper_motor).modes
    assert (row.relation, row.limit_text, row.unit) == ("≥", "2", "µm")
    assert [c.text for c in row.cells] == [f"{r.step / 50 * 1e6:#.4g}" for r in paper]
    sheet = build_datasheet(parse_motor(text), date=DATE)
    assert f"minimum step: 0.6136{NBSP}µm < 2{NBSP}µm" in sheet.recommendation.reason


def test_a_failure_of_the_reason_has_the_digits_of_the_checks_table() -> None:
    """The lens focus drive against 90 m/s²: a_R of continuous stick-slip is 96.1994
    m/s² in the negative direction, 96.20 in the table and so in the sentence above it,
    not 96.2 (4 significant digits, as the sentence gives its other values)."""
    text = (ROOT / "motors" / "focus-drive.yaml").read_text(encoding="utf-8")
    text = text.partition("actuator:")[0] + (
        "actuator:\n  max_acceleration: 90 m/s^2\nrequirements:\n  direction: both\n"
    )
    sheet = build_datasheet(parse_motor(text), date=DATE)
    reason = sheet.recommendation.reason.replace(NBSP, " ")
    negative = {d.direction: d for d in sheet.sheets}["negative"]
    cell = negative.checks[0].cells[1]  # continuous stick-slip
    assert (cell.text, cell.passed) == ("96.20", False)
    assert "(negative: actuator: maximum rod acceleration: 96.20 m/s² > 90 m/s²)" in reason, reason


def test_a_required_mode_failing_one_way_is_said_to_fail_that_way() -> None:
    """The lens focus drive at 33 mm/s both ways, in continuous stick-slip: it makes 34.54
    mm/s down the rod and 31.51 up it, so the verdict names the positive direction as the
    one it fails in, not both that were checked."""
    text = (ROOT / "motors" / "focus-drive.yaml").read_text(encoding="utf-8")
    text = text.partition("requirements:")[0] + (
        "requirements:\n  min_velocity: 33 mm/s\n  mode: continuous-stick-slip\n  direction: both\n"
    )
    sheet = build_datasheet(parse_motor(text), date=DATE)
    assert sheet.requirements.summary == (
        "Not met: the required mode, continuous stick-slip, fails at least one check "
        "(positive direction)."
    )
    reason = sheet.recommendation.reason.replace(NBSP, " ")
    assert "(positive: minimum velocity: 31.51 mm/s < 33 mm/s)" in reason
    both = build_datasheet(parse_motor(text.replace("33 mm/s", "40 mm/s")), date=DATE)
    assert both.requirements.summary.endswith("(positive and negative directions).")


def test_large_numbers_of_the_reason_and_the_checks_have_no_exponent() -> None:
    """A 1 mm stroke: T·p of 17 ms and a frequency limit in rpm. The sentence and the
    checks table write 17040 µs and 21127 rpm, as the box beside them does, not
    1.704e+04 µs and 2.113e+04 rpm."""
    text = _with(
        "actuator:\n  max_frequency: 3000000 rpm\nrequirements:\n  max_startup_time: 20000 us\n"
        "  min_velocity: 1 m/s\n"
    ).replace("stroke: 25 um", "stroke: 1 mm")
    sheet = build_datasheet(parse_motor(text), date=DATE)
    shown = {h.name: h for h in sheet.recommendation.highlights}
    startup = shown["start-up time"].value
    assert startup > 1e4
    reason = sheet.recommendation.reason.replace(NBSP, " ")
    assert "e+" not in reason, reason
    html = render_html(sheet)
    table = html.partition('<table class="checks">')[2].partition("</table>")[0]
    assert table
    assert not re.search(r"\de[+-]?\d", table), table
    assert "≤ 3000000</span> rpm" in table
    frequency = {row.field: row for row in sheet.sheets[0].checks}["actuator.max_frequency"]
    assert [c.text for c in frequency.cells] == [f"{c.value:.0f}" for c in frequency.cells]
    sheet = build_datasheet(parse_motor(text.replace("  min_velocity: 1 m/s\n", "")), date=DATE)
    reason = sheet.recommendation.reason.replace(NBSP, " ")
    assert f"(T·p = {startup:.0f} µs)" in reason, reason


def test_large_numbers_of_the_tables_and_the_box_have_no_exponent() -> None:
    """At kappa = 1e-7 the stick-slip period is 2 s: the modes table and the box read
    2.00815e+06 µs, where the sentences write 2008148 µs."""
    text = (
        PAPER_MOTOR.read_text(encoding="utf-8").replace(
            "stick_slip_kappa: 1.0", "stick_slip_kappa: 1e-7"
        )
        + "requirements:\n  mode: discrete-stick-slip\n"
    )
    sheet = build_datasheet(parse_motor(text), date=DATE)
    html = render_html(sheet)
    modes = html.partition('<table class="modes">')[2].partition("</table>")[0]
    box = html.partition('<dl class="highlights"')[2].partition("</dl>")[0]
    period = 2008148  # µs, the discrete stick-slip period: 635.032 µs at kappa = 1, ∝ 1/√κ
    assert f">{period}</span> <" in modes
    assert f">{period} <" in box  # its start-up time, in one period
    for part in (modes, box):
        assert "e+" not in part, part


def test_the_pull_back_is_explained_where_the_acceleration_is_checked(inclined_sheet) -> None:  # type: ignore[no-untyped-def]
    """The note on the acceleration compared with the actuator's stood under tables
    that compare none."""
    note = "The acceleration compared with the actuator's is a<sub>R</sub> of the acceleration"
    both = inclined_sheet
    assert both.checks_acceleration
    assert note in render_html(both)
    text = INCLINED.replace("  max_acceleration: 500 m/s^2\n", "")
    frequency_only = build_datasheet(parse_motor(text, "inclined.yaml"), date=DATE)
    assert not frequency_only.checks_acceleration
    assert "Values in the unit of the limit." in render_html(frequency_only)
    assert note not in render_html(frequency_only)


def _with(extra: str) -> str:
    return PAPER_MOTOR.read_text(encoding="utf-8") + extra


@pytest.mark.parametrize(
    ("extra", "mode", "phrase"),
    [
        ("", Mode.CONTINUOUS_SLIP_SLIP, "The fastest of the four modes"),
        # 2227 Hz of continuous slip-slip exceeds 2 kHz: the next fastest
        ("actuator:\n  max_frequency: 2 kHz\n", Mode.CONTINUOUS_STICK_SLIP, "of the three modes"),
        # only the two continuous modes reach 50 mm/s
        ("requirements:\n  min_velocity: 50 mm/s\n", Mode.CONTINUOUS_SLIP_SLIP, "of the two modes"),
        ("requirements:\n  mode: discrete-slip-slip\n", Mode.DISCRETE_SLIP_SLIP, "requires"),
        ("requirements:\n  min_velocity: 1 m/s\n", Mode.CONTINUOUS_SLIP_SLIP, "No mode meets"),
        ("requirements:\n  min_velocity: 10 mm/s\n", Mode.CONTINUOUS_SLIP_SLIP, "All four"),
        # what is checked, as the file states it: no actuator limits where it has none
        ("actuator:\n  max_frequency: 2 kHz\n", Mode.CONTINUOUS_STICK_SLIP,
         "of the three modes that meet every actuator limit:"),
        ("requirements:\n  min_velocity: 50 mm/s\n", Mode.CONTINUOUS_SLIP_SLIP,
         "of the two modes that meet every requirement:"),
        # a mode alone has nothing to meet: the reason does not say it meets anything
        ("requirements:\n  mode: discrete-slip-slip\n", Mode.DISCRETE_SLIP_SLIP,
         "and states no requirements or actuator limits to hold it to."),
        ("requirements:\n  mode: discrete-slip-slip\n  max_frequency: 2 kHz\n",
         Mode.DISCRETE_SLIP_SLIP, "it meets every requirement."),
        ("requirements:\n  min_velocity: 1 m/s\nactuator:\n  max_frequency: 2 kHz\n",
         Mode.CONTINUOUS_STICK_SLIP, "No mode meets every requirement and actuator limit;"),
    ],
)  # fmt: skip
def test_recommendation(extra: str, mode: Mode, phrase: str) -> None:
    sheet = build_datasheet(parse_motor(_with(extra)), date=DATE)
    assert sheet.recommendation.mode == str(mode)
    assert phrase in sheet.recommendation.reason


@pytest.mark.parametrize(
    ("extra", "said"),
    [
        # every mode is above 100 Hz and 10 m/s^2: all four fail both limits
        ("actuator:\n  max_frequency: 100 Hz\n  max_acceleration: 10 m/s^2\n",
         "all four fail as many checks, and continuous slip-slip, the fastest, fails 2 checks ("),
        # the discrete modes are under 50 mm/s, all but discrete stick-slip's 52.5 um step
        # under 40 um: discrete slip-slip fails 2, the three others 1
        ("requirements:\n  min_velocity: 50 mm/s\n  min_step: 40 um\n",
         "continuous slip-slip, discrete stick-slip and continuous stick-slip fail the fewest "
         "checks, and continuous slip-slip, the fastest, fails 1 check (minimum step: "),
        # continuous slip-slip (2.7) fails the velocity alone, the others (1.6, 0.5) ς∞ too
        ("requirements:\n  min_velocity: 1 m/s\n  min_smoothness: 2\n",
         "continuous slip-slip comes closest, failing 1 check (minimum velocity: "),
    ],
)  # fmt: skip
def test_the_closest_mode_is_said_to_come_closest_only_where_it_fails_fewest(
    extra: str, said: str
) -> None:
    """Where no mode meets every check, the mode named is the one failing the fewest; where
    others fail as many, it is the fastest of them, and the reason says so: 'comes
    closest' was said of continuous slip-slip when all four failed both actuator limits."""
    reason = build_datasheet(parse_motor(_with(extra)), date=DATE).recommendation.reason
    assert said in reason, reason
    assert ("comes closest" in reason) == ("comes closest" in said), reason


def test_no_line_break_inside_a_quantity_of_the_reason(inclined_sheet) -> None:  # type: ignore[no-untyped-def]
    """'962.3 µs', 'f = 2078 Hz' and '21.93 mm/s < 40 mm/s' keep number and unit (and
    symbol and '=') on one line: the reason's spaces there do not break."""
    reason = inclined_sheet.recommendation.reason
    quantities = re.findall(r"(?:v̄∞|T·p|f)\W+=\W+[\d.]+\W+(?:mm/s|µs|Hz)", reason)
    assert len(quantities) == 3, reason
    for quantity in quantities:
        assert " " not in quantity, quantity
    failing = build_datasheet(
        parse_motor(_with("requirements:\n  min_velocity: 1 m/s\n")), date=DATE
    ).recommendation.reason
    assert f"0.06833{NBSP}m/s < 1{NBSP}m/s" in failing


def test_a_lead_reads_as_a_percent_or_a_ratio() -> None:
    """Continuous slip-slip at kappa = 1.253 is 0.1 % faster than continuous stick-slip:
    the reason says so, rather than '0% above'; from twice as fast on, a lead is a ratio,
    rather than '65525% above'."""
    text = _with("").replace("slip_slip_kappa: 2.0", "slip_slip_kappa: 1.253")
    reason = build_datasheet(parse_motor(text), date=DATE).recommendation.reason
    assert ", 0.1% above continuous stick-slip." in reason
    # at kappa = 1e6 continuous slip-slip is 39368 / 59.99 mm/s = 656 times as fast
    text = _with("").replace("slip_slip_kappa: 2.0", "slip_slip_kappa: 1e6")
    reason = build_datasheet(parse_motor(text), date=DATE).recommendation.reason
    assert ", 656 times as fast as continuous stick-slip." in reason
    from calc.report.context import _margin

    assert _margin(68.33, 59.99) == "14% above"
    assert _margin(1.99, 1.0) == "99% above"
    assert _margin(2.0, 1.0) == "2 times as fast as"
    assert _margin(2.54, 1.0) == "2.5 times as fast as"
    assert _margin(953361.87, 1.0) == "953362 times as fast as"  # written in full
    assert _margin(31.51, 31.25) == "0.8% above"
    assert _margin(1.0001, 1.0) == "less than 0.1% above"
    assert _margin(1.0 + 1e-12, 1.0) == "as fast as"


@settings(max_examples=30, deadline=None)
@given(
    velocity=st.floats(20, 90),
    frequency=st.floats(500, 4000),
    slip=st.floats(1.05, 6),
    stick=st.floats(0.1, 1),
)
def test_recommendation_is_the_fastest_mode_within_the_limits(
    velocity: float, frequency: float, slip: float, stick: float
) -> None:
    """Against the evaluation compared by hand, not against check_requirements."""
    text = _with(
        f"requirements:\n  min_velocity: {velocity:.3f} mm/s\n"
        f"actuator:\n  max_frequency: {frequency:.1f} Hz\n"
    ).replace("stick_slip_kappa: 1.0", f"stick_slip_kappa: {stick:.3f}")
    text = text.replace("slip_slip_kappa: 2.0", f"slip_slip_kappa: {slip:.3f}")
    motor = parse_motor(text)
    results = evaluate(motor).modes
    ok = [
        r
        for r in results
        if r.velocity >= round(velocity, 3) * 1e-3 and r.frequency <= round(frequency, 1)
    ]
    from calc.report import context

    mode, reason = context._recommend(check_requirements(motor))
    if ok:
        assert mode is max(ok, key=lambda r: r.velocity).mode
    else:
        assert reason.startswith("No mode meets")


def test_provenance(paper_motor, paper_sheet) -> None:  # type: ignore[no-untyped-def]
    provenance = paper_sheet.provenance
    assert provenance.version == __version__
    assert provenance.sha256 == hashlib.sha256(PAPER_MOTOR.read_bytes()).hexdigest()
    assert provenance.file == paper_motor.source.file
    assert provenance.date == "2023-11-14"
    assert provenance.q == 0.99


def test_build_date_honours_source_date_epoch() -> None:
    assert build_date({"SOURCE_DATE_EPOCH": "1700000000"}) == dt.date(2023, 11, 14)
    assert build_date({"SOURCE_DATE_EPOCH": "0"}) == dt.date(1970, 1, 1)
    today = dt.datetime.now(dt.UTC).date()
    assert build_date({}) in (today, today + dt.timedelta(days=1))  # midnight in between
    assert build_date({"SOURCE_DATE_EPOCH": ""}) in (today, today + dt.timedelta(days=1))
    with pytest.raises(InputError, match="SOURCE_DATE_EPOCH: 'yesterday' is not a date"):
        build_date({"SOURCE_DATE_EPOCH": "yesterday"})
    assert build_date({"SOURCE_DATE_EPOCH": " -86400\n"}) == dt.date(1969, 12, 31)
    # an ASCII integer, as `date +%s` writes it: not what else int() would take
    for odd in (
        "1_700_000_000",
        "\uff11\uff17\uff10\uff10\uff10\uff10\uff10\uff10\uff10\uff10",
        "+1700000000",
        "--1",
        "-",
    ):
        with pytest.raises(InputError, match="is not a date"):
            build_date({"SOURCE_DATE_EPOCH": odd})


@pytest.mark.parametrize("seconds", ["99999999999999", "-99999999999999", "1" + "0" * 400])
def test_a_source_date_epoch_beyond_the_calendar_is_said_so(seconds: str) -> None:
    """A whole number of seconds beyond year 9999 was said to be "not a date", as 'soon'
    was; it is one, out of range."""
    message = (
        f"SOURCE_DATE_EPOCH: '{shortened(seconds)}' is out of range: a date of years 1 to 9999, "
        "from -62135596800 to 253402300799 seconds since 1970-01-01 00:00 UTC"
    )
    with pytest.raises(InputError, match="^" + re.escape(message) + "$"):
        build_date({"SOURCE_DATE_EPOCH": seconds})
    assert build_date({"SOURCE_DATE_EPOCH": "253402300799"}) == dt.date(9999, 12, 31)
    assert build_date({"SOURCE_DATE_EPOCH": "-62135596800"}) == dt.date(1, 1, 1)


def test_index_entry(paper_sheet) -> None:  # type: ignore[no-untyped-def]
    entry = index_entry(paper_sheet, "a.html", None)
    assert (entry.name, entry.html, entry.pdf) == ("Hunstig 2013 test motor", "a.html", None)
    assert entry.mode == "continuous slip-slip"
    assert entry.velocity == pytest.approx(68.3283, rel=1e-6)  # mm/s, `inertia modes` table
    assert entry.requirements == "none stated"


def test_a_symmetric_motor_checked_in_the_negative_direction_only() -> None:
    motor = parse_motor(_with("requirements:\n  min_velocity: 30 mm/s\n  direction: negative\n"))
    (sheet,) = build_datasheet(motor, date=DATE).sheets
    assert sheet.direction == "negative"
    assert sheet.checked
    assert [row.field for row in sheet.checks] == ["requirements.min_velocity"]
    # figures 6-9 are of that direction, as their caption says: so is their alt text
    assert "negative direction" in sheet.motion.alt
    assert "positive" not in sheet.motion.alt


@pytest.mark.parametrize("gamma", ["30 deg", "-30 deg"])
def test_the_highlights_are_of_the_direction_the_reason_names(gamma: str) -> None:
    """Both directions required: the reason counts the slower one, and so do the figures
    below it and the index row, whichever direction that is."""
    text = (ROOT / "motors" / "focus-drive.yaml").read_text(encoding="utf-8")
    motor = parse_motor(text.replace("orientation: 30 deg", f"orientation: {gamma}"))
    sheet = build_datasheet(motor, date=DATE)
    mode = Mode(sheet.recommendation.mode)
    velocity = {d: evaluate(motor, direction=d).mode(mode).velocity for d in DIRECTIONS}
    slower = min(DIRECTIONS, key=lambda d: velocity[d])
    assert velocity["positive"] != velocity["negative"]
    assert sheet.recommendation.direction == slower
    assert (
        sheet.recommendation.where == f"{slower} direction, the slower of the two the file requires"
    )
    shown = {h.name: h.value for h in sheet.recommendation.highlights}
    assert shown["steady-state velocity"] == velocity[slower] * 1e3
    speed = f"v̄∞ = {velocity[slower] * 1e3:.4g} mm/s (in the slower, {slower} direction)"
    assert speed in sheet.recommendation.reason.replace(NBSP, " ")
    entry = index_entry(sheet, "a.html", None)
    assert (entry.velocity, entry.direction) == (velocity[slower] * 1e3, slower)


def test_the_reason_gives_the_start_up_time_in_the_unit_of_the_highlights(paper_sheet) -> None:  # type: ignore[no-untyped-def]
    """The sentence and the box below it show one start-up time, in one unit (µs, as every
    table of the datasheet), the sentence to 4 significant digits."""
    shown = {h.name: h for h in paper_sheet.recommendation.highlights}["start-up time"]
    assert shown.unit == "µs"
    assert f"(T·p = {shown.value:.4g} µs) at f = " in paper_sheet.recommendation.reason.replace(
        NBSP, " "
    )
    assert " ms)" not in paper_sheet.recommendation.reason


def test_a_symmetric_motor_required_both_ways_is_described_once() -> None:
    """gamma = 0: both directions are the same motor, so each failure is listed once and
    no direction is called the slower."""
    motor = parse_motor(
        _with(
            "actuator:\n  max_frequency: 100 Hz\nrequirements:\n  min_velocity: 1 m/s\n"
            "  direction: both\n"
        )
    )
    assert check_requirements(motor).directions == ("positive", "negative")
    sheet = build_datasheet(motor, date=DATE)
    reason = sheet.recommendation.reason.replace(NBSP, " ")
    assert (
        "the fastest, fails 2 checks (minimum velocity: 0.06833 m/s < 1 m/s; actuator: maximum "
        in reason
    )
    assert "positive" not in reason
    assert "negative" not in reason
    assert (sheet.recommendation.where, index_entry(sheet, None, None).direction) == ("", "")
    free = build_datasheet(parse_motor(_with("requirements:\n  direction: both\n")), date=DATE)
    assert "slower" not in free.recommendation.reason


@pytest.mark.drawn
def test_kappas_near_one_are_shown_on_their_side_of_one() -> None:
    near = INCLINED.replace("stick_slip_kappa: 0.8", "stick_slip_kappa: 0.99999999").replace(
        "slip_slip_kappa: 3", "slip_slip_kappa: 1.0000001"
    )
    sheet = build_datasheet(parse_motor(near, "near.yaml"), date=DATE)
    assert [p.value for p in sheet.operating_points] == ["0.99999999", "1.0000001"]
    row = sheet.sheets[0].rows[0]
    assert row.name == "rod acceleration factor"
    assert row.format == "kappa"
    html = render_html(sheet)
    # the operating point, and the two stick-slip modes of table 2 in each direction
    assert (
        len(
            re.findall(
                r'<td class="num[^"]*">(<span class="value">)?0.99999999(</span>)?</td>', html
            )
        )
        == 1 + 2 * 2
    )
    assert (
        len(
            re.findall(
                r'<td class="num[^"]*">(<span class="value">)?1.0000001(</span>)?</td>', html
            )
        )
        == 1 + 2 * 2
    )
    svg = base64.b64decode(sheet.sheets[0].motion.src.partition(",")[2]).decode()
    assert "Figure 6 · discrete stick-slip, κ = 0.99999999" in svg
    assert "Figure 9 · continuous slip-slip, κ = 1.0000001" in svg


@pytest.mark.parametrize(
    ("signal", "shown"),
    [
        ("", ""),
        ("  signal:\n    type: two-sine\n", "two-sine"),
        ("  signal:\n    type: fourier\n    harmonics: 5\n", "fourier (N = 5)"),
        (
            "  signal:\n    type: pullback\n    pullback_time: 20 us\n",
            "pullback (pull-back in 20 µs)",
        ),
        (
            "  signal:\n    type: two-sine\n    ratio: 0.4\n    phase: 170 deg\n"
            "    amplitude: 0.005 mm\n    frequency: 2 kHz\n",
            "two-sine (A₁ = 0.005 mm, A₂/A₁ = 0.4, φ = 170°, f = 2 kHz)",
        ),
    ],
)
def test_the_drive_signal_is_shown_as_written(signal: str, shown: str) -> None:
    """As written, and, as the reason's quantities, with no line break between a number
    and its unit or around an '=' (the PDF's note broke 'pull-back in 20' from 'µs')."""
    text = INCLINED.replace("drive:\n", "drive:\n" + signal)
    sheet = build_datasheet(parse_motor(text, "signal.yaml"), date=DATE)
    assert sheet.signal.replace(NBSP, " ").replace("\u2060", "") == shown
    # nor at the slash of A₂/A₁ (word joiners), which the PDF's note broke after it
    assert not re.search(r"\d [^\W\d]| = |\w/\w", sheet.signal), sheet.signal
    html = render_html(sheet)
    assert ("Drive signal of the file" in html) == bool(shown)
    said = f"for <code>inertia simulate</code>: {sheet.signal}. Table 2"
    assert said in html or not shown


def test_the_caption_says_where_rows_have_scales_of_their_own(inclined_sheet) -> None:  # type: ignore[no-untyped-def]
    far = INCLINED.replace("slip_slip_kappa: 3", "slip_slip_kappa: 1e6")
    sheet = build_datasheet(parse_motor(far, "far.yaml"), date=DATE)
    assert [s.motion_rows_apart for s in sheet.sheets] == [True, True]
    html = render_html(sheet)
    assert html.count("the two rows have scales of their own") == 2
    near = inclined_sheet
    assert [s.motion_rows_apart for s in near.sheets] == [False, False]
    assert render_html(near).count("with equal scales throughout") == 2


def test_the_caption_says_where_each_figure_has_a_time_axis_of_its_own() -> None:
    """On a steep rod that friction barely holds, the slider of a discrete mode slides
    downhill for some 90 periods of the continuous one: rows of their own do not help."""
    barely = INCLINED.replace("orientation: 30 deg", "orientation: 90 deg").replace(
        "contact_force: 1.5 N", "contact_force: 0.1 N"
    )
    sheet = build_datasheet(parse_motor(barely, "barely.yaml"), date=DATE)
    positive, negative = sheet.sheets
    assert not positive.motion_figures_apart
    assert negative.motion_rows_apart
    assert negative.motion_figures_apart
    html = render_html(sheet)
    assert html.count("each figure has a time axis and a displacement scale of its own") == 1
    assert "stick-slip and slip-slip are too far apart" not in html


def _startup_periods_by_eq_60(motor: Motor, kappa: float, q: float = 0.99) -> int:
    """p_q of continuous slip-slip from the sequences (55)-(56) of the paper, criterion
    (60), and v̄∞ of eq. (57): written out here, apart from calc.startup's closed form."""
    acc = evaluate(motor).accelerations
    ad_plus, ad_minus = float(acc.ad_plus), float(acc.ad_minus)
    a_r = kappa * float(acc.a0_plus)
    dt1 = (2 * motor.stroke / a_r) ** 0.5
    steady = (
        ad_plus * (ad_minus - 2 * a_r) / (ad_minus - ad_plus) * (motor.stroke / (2 * a_r)) ** 0.5
    )
    v_min, v_max, p = 0.0, ad_plus * dt1, 1
    while (v_max + v_min) / 2 < q * steady:
        dt2 = v_max / (a_r - ad_minus)  # the rod, from rest, meets the slider
        v_min = v_max + ad_minus * dt2  # eq. (55)
        v_max = v_min + ad_plus * (dt1 - dt2)  # eq. (56)
        p += 1
    return p


def test_the_caption_says_where_a_start_up_goes_on_beyond_its_figure() -> None:
    """Figures 6-9 show at most 40 periods of the fastest mode; at kappa = 50 the paper's
    motor needs 128 periods of continuous slip-slip, its fastest, to reach 0.99 v̄∞: figure 9
    ends with the slider at about 80 % of it, which the caption must say."""
    paper = parse_motor(PAPER_MOTOR.read_text(encoding="utf-8"))
    motor = paper.replace(drive={"slip_slip_kappa": 50.0})
    periods = _startup_periods_by_eq_60(motor, 50.0)
    assert periods == 128
    datasheet = build_datasheet(motor, date=DATE)
    (sheet,) = datasheet.sheets
    assert sheet.motion_cut == (
        f"Figure 9 shows 40 of the {periods} periods its start-up to 0.99·v̄∞ takes "
        "(T·p\u00a0=\u00a011495\u00a0µs, figure 11)."
    )
    assert sheet.motion_cut in render_html(datasheet)
    # at kappa = 2 it takes 6 periods, and figure 9 shows 8.9
    assert _startup_periods_by_eq_60(paper, 2.0) == 6
    assert build_datasheet(paper, date=DATE).sheets[0].motion_cut == ""


@pytest.mark.parametrize("drive", [{"slip_slip_kappa": 1e12}, {"stick_slip_kappa": 1.1e-12}])
def test_a_datasheet_at_the_extreme_kappas(drive: dict[str, float]) -> None:
    """Figures 10-12 sweep from half the stick-slip operating point to 1.25 times the
    slip-slip one, but no further than the 1e-12 < kappa <= 1e12 that calc.sweep takes."""
    motor = parse_motor(PAPER_MOTOR.read_text(encoding="utf-8")).replace(drive=drive)
    assert build_datasheet(motor, date=DATE).name == "Hunstig 2013 test motor"


# Figure 11: T·p jumps where p_q steps by one. A step left between two kappas of the
# grid (0.019 apart on the paper's motor) was drawn as a slant over that kappa step, which
# showed start-up times no kappa has.
EXAMPLES = sorted((ROOT / "motors").glob("*.yaml"))


def _wide_steps(drawn) -> list[tuple[str, float, float, int]]:  # type: ignore[no-untyped-def]
    """Steps of p_q between neighbouring kappas of ``drawn``'s curves further apart than
    JUMP_RESOLUTION, and by at most JUMP_STEPS_MAX: those the figure would slant."""
    wide = []
    for curve in drawn.curves:
        p, kappa = curve.indicators.startup_periods, curve.kappa
        for i in np.flatnonzero(np.diff(p)):
            steps = abs(int(p[i + 1] - p[i]))
            if kappa[i + 1] - kappa[i] > JUMP_RESOLUTION * kappa[i + 1] and steps <= JUMP_STEPS_MAX:
                wide.append((str(curve.mode), float(kappa[i]), float(kappa[i + 1]), steps))
    return wide


def _drawn_sweeps(motor: Motor) -> list[Sweep]:
    """The sweeps figures 10-12 of ``motor``'s datasheet are drawn from, one per direction."""
    shown: list[Sweep] = []
    with mock.patch("calc.report.context.kappa_plot", side_effect=lambda s, e, a: shown.extend(s)):
        build_datasheet(motor, date=DATE)
    return shown


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_the_jumps_of_figure_11_are_drawn_at_their_kappa(path) -> None:  # type: ignore[no-untyped-def]
    motor = load_motor(path)
    shown = _drawn_sweeps(motor)
    assert [s.direction for s in shown] == (["positive"] if motor.symmetric else list(DIRECTIONS))
    for drawn in shown:
        grid = sweep(motor, _kappas(motor), direction=drawn.direction)
        assert _wide_steps(grid)  # the grid alone slants (a test that can fail)
        assert _wide_steps(drawn) == []
        # every kappa of the grid is still drawn, with the same values
        for curve, on_grid in zip(drawn.curves, grid.curves, strict=True):
            kept = np.isin(curve.kappa, on_grid.kappa)
            assert np.array_equal(curve.kappa[kept], on_grid.kappa)
            for ours, theirs in zip(curve.indicators, on_grid.indicators, strict=True):
                assert np.array_equal(ours[kept], theirs, equal_nan=True)


@pytest.mark.parametrize("slip", [2.0, 50.0])  # figure 11 on a linear and on a log axis
def test_a_jump_is_where_the_start_up_criterion_is_met_exactly(slip: float) -> None:
    """Each jump of continuous slip-slip's p_q is where the mean velocity (60) of the period
    before it meets q·v̄∞ exactly: a root of that smooth function of kappa, found by
    brentq between the two kappas of the grid around the jump, independently of the
    integer p_q the bisection steps by."""
    motor = parse_motor(
        PAPER_MOTOR.read_text().replace("slip_slip_kappa: 2.0", f"slip_slip_kappa: {slip}")
    )
    kappas = _kappas(motor)
    acc = motor.accelerations("positive")
    q = 0.99

    def excess(kappa: float, period: int) -> float:
        a_r = kappa * float(acc.a0_plus)
        cycle = continuous_cycle(motor.stroke, a_r, acc.ad_plus, acc.ad_minus)
        mean = float(mean_velocities(period, cycle, "paper"))
        return mean / float(cycle.steady_mean) - q

    grid = sweep(motor, kappas).curve("continuous-slip-slip")
    curve = _figure_sweep(motor, kappas, "positive").curve("continuous-slip-slip")
    p = curve.indicators.startup_periods
    checked = 0
    for i in np.flatnonzero(np.diff(p) == 1):
        low, high = float(curve.kappa[i]), float(curve.kappa[i + 1])
        outer = np.searchsorted(grid.kappa, high)  # the grid's kappas either side
        a, b = float(grid.kappa[outer - 1]), float(grid.kappa[outer])
        root = brentq(excess, a, b, args=(int(p[i]),), xtol=1e-15, rtol=1e-15)
        # the bisection's bracket holds the root, up to the rounding of the root's own
        # function (its mean meets q·v̄∞ to some 1e-15 relative, a few 1e-14 of kappa)
        assert low - 1e-13 * high <= root <= high + 1e-13 * high
        checked += 1
    assert checked >= 8  # the paper's motor has 8 jumps from kappa 1 to 4


def test_the_curves_of_figures_10_to_12_meet_at_kappa_1(paper_motor) -> None:  # type: ignore[no-untyped-def]
    """The stick-slip curves end at kappa = 1 and the slip-slip ones begin at the double next
    above it, where the values jump (discrete: v̄∞ 39.37 mm/s at 1, 35.79 just above);
    the slip-slip curves began at the grid's next kappa, 1.01875."""
    (drawn,) = _drawn_sweeps(paper_motor)
    for curve in drawn.curves:
        end = curve.kappa[0] if curve.mode.slip_slip else curve.kappa[-1]
        assert end == (np.nextafter(1.0, 2.0) if curve.mode.slip_slip else 1.0)
    stick = drawn.curve("discrete-stick-slip").indicators.velocity[-1]
    slip = drawn.curve("discrete-slip-slip").indicators.velocity[0]
    # the jump at kappa = 1, from eqs. (20) and (43) of the paper with a_R = a0+: sqrt(x a0+/2)
    # and a_d+ sqrt(x/(2 a0+)); rel 1e-12: the slip-slip value is at 1 + 2.2e-16, a few
    # roundings of the formula
    acc = paper_motor.accelerations("positive")
    x, a0, ad = paper_motor.stroke, float(acc.a0_plus), float(acc.ad_plus)
    assert stick == pytest.approx(math.sqrt(x * a0 / 2), rel=1e-12)
    assert slip == pytest.approx(ad * math.sqrt(x / (2 * a0)), rel=1e-12)
    assert stick * 1e3 == pytest.approx(39.3681, abs=1e-4)  # table 2, kappa = 1
