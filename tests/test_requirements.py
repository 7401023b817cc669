"""calc.requirements: requirements and actuator limits against the modes."""

from __future__ import annotations

import pytest

from calc.modes import Mode
from calc.motorfile import parse_motor
from calc.requirements import check_requirements

BASE = (
    "name: m\nrod_mass: 2.6 g\nslider_mass: 1.4 g\nstroke: 25 um\ncontact_force: 1 N\n"
    "friction: {dynamic: 0.16, static: 0.176}\n"
)


def _verdict(extra: str):  # type: ignore[no-untyped-def]
    return check_requirements(parse_motor(BASE + extra))


def test_no_requirements_pass_trivially() -> None:
    verdict = _verdict("")
    assert verdict.passed
    assert not verdict.has_requirements
    assert verdict.meeting == tuple(Mode)


def test_velocity_met_by_some_modes() -> None:
    verdict = _verdict("requirements: {min_velocity: 50 mm/s}\n")
    # table 2 at the default kappas: 39.4, 60.0, 25.3, 68.3 mm/s
    assert verdict.meeting == (Mode.CONTINUOUS_STICK_SLIP, Mode.CONTINUOUS_SLIP_SLIP)
    fail = verdict.of(Mode.DISCRETE_STICK_SLIP)[0].failures[0]
    assert fail.describe() == "velocity 39.37 mm/s < min 50 mm/s"
    assert fail.field == "requirements.min_velocity"


def test_required_mode_and_closest() -> None:
    verdict = _verdict("requirements: {min_velocity: 50 mm/s, mode: discrete-slip-slip}\n")
    assert not verdict.passed
    assert verdict.closest is Mode.DISCRETE_SLIP_SLIP
    nobody = _verdict("requirements: {min_velocity: 1 m/s, max_startup_time: 1.5 ms}\n")
    assert not nobody.passed
    # continuous slip-slip (2.69 ms) fails both; of the three failing only the velocity,
    # continuous stick-slip is the fastest
    assert nobody.closest is Mode.CONTINUOUS_STICK_SLIP


def test_the_closest_of_modes_failing_alike_is_the_faster_in_its_slower_direction() -> None:
    """Every mode fails the velocity both ways; continuous slip-slip is the faster
    downhill (67.4 against 58.3 mm/s), continuous stick-slip uphill (51.23 against 50.96
    mm/s), and uphill is what the requirements hold each mode to. The closest was that of
    the direction checked first."""
    verdict = check_requirements(parse_motor(
        "name: m\nrod_mass: 3 g\nslider_mass: 1.65 g\nstroke: 20 um\ncontact_force: 0.57 N\n"
        "friction: {dynamic: 0.2, static: 0.347}\norientation: -60 deg\n"
        "drive: {stick_slip_kappa: 0.96, slip_slip_kappa: 2.34}\n"
        "requirements: {min_velocity: 10 m/s, direction: both}\n"
    ))  # fmt: skip
    downhill, uphill = verdict.evaluations
    assert (downhill.direction, uphill.direction) == ("positive", "negative")
    faster = max(Mode, key=lambda m: downhill.mode(m).velocity)
    assert faster is Mode.CONTINUOUS_SLIP_SLIP
    assert max(Mode, key=lambda m: uphill.mode(m).velocity) is Mode.CONTINUOUS_STICK_SLIP
    assert {len(v.failures) for v in verdict.verdicts} == {1}
    assert verdict.closest is Mode.CONTINUOUS_STICK_SLIP


def test_actuator_limits_are_violations() -> None:
    verdict = _verdict("actuator: {max_frequency: 1 kHz}\n")
    assert verdict.meeting == (Mode.DISCRETE_STICK_SLIP,)  # 750 Hz; the others are faster
    check = verdict.of(Mode.CONTINUOUS_SLIP_SLIP)[0].failures[0]
    assert check.describe() == "frequency 2.227 kHz > max 1 kHz"


def test_both_directions_need_the_same_mode() -> None:
    text = "orientation: 30 deg\nrequirements: {min_velocity: 60 mm/s, direction: both}\n"
    verdict = _verdict(text)
    assert verdict.directions == ("positive", "negative")
    up, down = verdict.of(Mode.CONTINUOUS_SLIP_SLIP)
    assert (up.direction, down.direction) == ("positive", "negative")
    assert down.checks[0].value > up.checks[0].value  # faster downhill
    assert verdict.passed == all(v.passed for v in verdict.of(verdict.meeting[0]))


@pytest.mark.parametrize(
    ("text", "passed"),
    [
        ("requirements: {min_smoothness: 2.5}\n", True),  # continuous slip-slip: 2.7
        ("requirements: {min_smoothness: 3}\n", False),
        ("requirements: {min_step: 50 um, max_step: 60 um}\n", True),  # discrete stick-slip: 52.5
        ("requirements: {max_frequency: 500 Hz}\n", False),
    ],
)
def test_each_requirement(text: str, passed: bool) -> None:
    assert _verdict(text).passed is passed


def test_a_failing_check_never_reads_as_equal() -> None:
    """One ulp under 10 g0 (98.0665 m/s^2) divides back to exactly 10: the limit as written
    would print '10 g0 < min 10 g0'; the digits then come from the SI values alike."""
    import math

    from calc.requirements import Check

    limit = 98.0665
    value = math.nextafter(limit, 0.0)
    assert value / 9.80665 == 10.0
    check = Check("requirements.x", "rod_acceleration", value, limit, "min", False, "g0",
                  9.80665, 10.0)  # fmt: skip
    shown, bound = check.describe().removeprefix("rod_acceleration ").split(" < min ")
    assert shown != bound
    passing = Check("requirements.x", "rod_acceleration", 2 * limit, limit, "min", True, "g0",
                    9.80665, 10.0)  # fmt: skip
    assert passing.describe() == "rod_acceleration 20.00 g0 ≥ min 10 g0"  # as the datasheet


def _small_stroke_step(limit: str):  # type: ignore[no-untyped-def]
    """A 0.5 µm stroke written in mm, with a step requirement ``limit``."""
    base = BASE.replace("stroke: 25 um", "stroke: 0.0005 mm")
    return check_requirements(parse_motor(base + f"requirements: {{min_step: {limit}}}\n"))


def test_a_value_that_reads_badly_in_the_file_unit_is_shown_with_another_prefix() -> None:
    """A step of 0.6136 µm in mm is 0.0006136 mm, three zeros to count; it is said in µm,
    and the limit too, with its digits as written (0.002 mm: 2 um). The reference: every
    closed form is proportional to the stroke at a fixed kappa, so the step is that of
    the paper's 25 µm motor over 50 (4 digits shown: the value is exact to 1e-15)."""
    from calc.evaluation import evaluate

    paper = evaluate(parse_motor(BASE)).mode(Mode.CONTINUOUS_SLIP_SLIP).step
    check = _small_stroke_step("0.002 mm").of(Mode.CONTINUOUS_SLIP_SLIP)[0].failures[0]
    assert check.describe() == f"step {paper / 50 * 1e6:.4g} um < min 2 um"
    assert check.in_shown_unit() == ("um", 1e-6, 2.0)
    # the file's unit where asked for (the JSON of inertia check), and kept in the API
    assert check.describe(as_written=True) == f"step {paper / 50 * 1e3:.4g} mm < min 0.002 mm"
    assert (check.unit, check.scale, check.limit_in_unit) == ("mm", 1e-3, 0.002)


def test_a_check_is_shown_in_one_unit_in_every_mode() -> None:
    """The discrete stick-slip step, 1.05 µm, would read well in mm (0.00105); the
    continuous slip-slip one does not: the field is shown in µm in every mode."""
    verdict = _small_stroke_step("0.002 mm")
    units = {c.unit_shown() for v in verdict.verdicts for c in v.checks}
    assert units == {"um"}


@pytest.mark.parametrize(
    ("limit", "unit"),
    [
        ("0.0005 mm", "um"),  # the limit itself reads badly: 0.5 um
        ("2 um", "um"),  # as written: it reads well (0.6136 um beside 2 um)
        ("0.002 mm", "um"),
        ("2000 nm", "nm"),  # 613.6 nm beside 2000 nm
        ("2e-9 km", "um"),  # in m and mm values read badly (0.0006136 mm); um is nearest
    ],
)
def test_the_unit_shown_is_the_nearest_prefix_that_reads(limit: str, unit: str) -> None:
    check = _small_stroke_step(limit).of(Mode.CONTINUOUS_SLIP_SLIP)[0].checks[0]
    assert check.unit_shown() == unit


def test_a_unit_without_prefixes_is_kept() -> None:
    """10 million g0 would read better in no other unit: 'Mg0' is none."""
    verdict = _verdict("actuator: {max_acceleration: 1e-5 g0}\n")
    check = verdict.of(Mode.DISCRETE_STICK_SLIP)[0].failures[0]
    assert check.unit_shown() == "g0"
    assert check.describe().endswith("> max 1e-5 g0")


@pytest.mark.parametrize(
    ("limit", "described"),
    [
        # f of continuous slip-slip is 2226.9955 Hz: 2226.995 rounds to 2226.99 at the six
        # digits that tell it from 2227, which misstated the limit the file writes
        ("2226.995 Hz", "frequency 2227 Hz > max 2226.995 Hz"),
        ("2.226995 kHz", "frequency 2.227 kHz > max 2.226995 kHz"),
        ("2226.9955 Hz", "frequency 2227 Hz > max 2226.9955 Hz"),
        ("3 kHz", "frequency 2.227 kHz ≤ max 3 kHz"),  # as before
    ],
)
def test_a_limit_is_described_with_the_digits_the_file_writes(limit: str, described: str) -> None:
    verdict = _verdict(f"requirements: {{min_velocity: 1 mm/s, max_frequency: {limit}}}\n")
    check = verdict.of(Mode.CONTINUOUS_SLIP_SLIP)[0].checks[-1]
    assert check.describe() == described


def test_a_value_is_never_shown_beyond_a_limit_it_is_within() -> None:
    """2226.9955 Hz below a limit of 2226.9956 Hz: to 4-7 digits it reads 2227 or
    2226.996, above the limit shown with all its digits."""
    verdict = _verdict("requirements: {min_velocity: 1 mm/s, max_frequency: 2226.9956 Hz}\n")
    check = verdict.of(Mode.CONTINUOUS_SLIP_SLIP)[0].checks[-1]
    assert check.passed
    assert check.describe() == "frequency 2226.9955 Hz ≤ max 2226.9956 Hz"
