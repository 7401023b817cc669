"""calc.modes: table 2 against published/reference values, exact fractions, an
independent simulation of eqs. (2)-(3), and properties over random motors."""

from __future__ import annotations

import csv
import math
import re
from fractions import Fraction

import numpy as np
import pytest
from conftest import DATA
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_sim import simulate
from strategies import motors, qs, slip_kappas, stick_kappas

from calc.modes import (
    MIN_KAPPA,
    MODE_FUNCTIONS,
    SLIP_SLIP_KAPPA,
    STICK_SLIP_KAPPA,
    Mode,
    exact_number,
    in_full,
    indicators,
    kappa_range,
    kappa_text,
    numbers_apart,
    on_its_side,
    short_number,
    si_quantity,
)


def _reference_rows() -> list[dict[str, str]]:
    with open(DATA / "reference_modes.csv", encoding="utf-8") as stream:
        return list(csv.DictReader(line for line in stream if not line.startswith("#")))


def _at(motor, mode: Mode, kappa: float, q: float = 0.99, criterion: str = "paper"):  # type: ignore[no-untyped-def]
    acc = motor.accelerations()
    a_r = kappa * float(acc.a0_plus)
    return indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, q, criterion)  # type: ignore[arg-type]


@pytest.mark.parametrize("row", _reference_rows(), ids=lambda r: f"{r['mode']}@{r['kappa']}")
def test_reference_table(paper_motor, row) -> None:  # type: ignore[no-untyped-def]
    ind = _at(paper_motor, Mode(row["mode"]), float(row["kappa"]))
    computed = {
        "period_us": float(ind.period) * 1e6,
        "step_um": float(ind.step) * 1e6,
        "velocity_mm_s": float(ind.velocity) * 1e3,
        "startup_time_us": float(ind.startup_time) * 1e6,
        "smoothness": float(ind.smoothness),
    }
    for key, value in computed.items():
        printed = row[key]
        # 1e-6 relative, as asked; where the table's 4 decimals are coarser than that
        # (e.g. 22.7273 um), half a unit of the last printed digit is the limit.
        decimals = len(printed.partition(".")[2])
        tolerance = max(1e-6 * abs(float(printed)), 0.5 * 10.0**-decimals)
        assert value == pytest.approx(float(printed), abs=tolerance), key
    assert int(ind.startup_periods) == int(row["startup_periods"])


# With gamma = 0, a0+/ad+ = mu_0/mu_d = 11/10 and ad- = -ad+, so the steps and smoothness of
# table 2 are exact rationals in kappa (derived by hand from eqs. 18, 30, 41, 58, 32, 59):
EXACT_STEP_OVER_STROKE = {
    Mode.DISCRETE_STICK_SLIP: lambda k: 1 + Fraction(11, 10) * k,
    Mode.CONTINUOUS_STICK_SLIP: lambda k: 1 + Fraction(11, 10) * k / (Fraction(11, 10) * k + 1),
    Mode.DISCRETE_SLIP_SLIP: lambda k: 2 / (Fraction(11, 10) * k),
    Mode.CONTINUOUS_SLIP_SLIP: lambda k: 1 + 1 / (Fraction(22, 10) * k),
}


KAPPAS = [Fraction(1, 4), Fraction(1, 2), Fraction(1), Fraction(3, 2), Fraction(2), Fraction(10)]


@pytest.mark.parametrize(
    ("mode", "kappa"),
    [(m, k) for m in Mode for k in KAPPAS if kappa_range(m).contains(float(k))],
)
def test_exact_fractions_of_the_paper_motor(paper_motor, mode: Mode, kappa: Fraction) -> None:  # type: ignore[no-untyped-def]
    ind = _at(paper_motor, mode, float(kappa))
    # a few ulp of the float arithmetic on mu = 0.176 and 0.16
    assert float(ind.step) / 25e-6 == pytest.approx(
        float(EXACT_STEP_OVER_STROKE[mode](kappa)), rel=1e-13
    )
    smooth = Fraction(1, 2) + (Fraction(11, 10) * kappa if mode.continuous else 0)
    assert float(ind.smoothness) == pytest.approx(float(smooth), rel=1e-13)


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=40, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas, q=qs)
def test_closed_forms_match_exact_simulation(mode: Mode, motor, stick, slip, q) -> None:  # type: ignore[no-untyped-def]
    kappa = slip if mode.slip_slip else stick
    acc = motor.accelerations()
    a_r = kappa * float(acc.a0_plus)
    ind = indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, q)
    exact = indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, q, "exact")
    # enough periods for r**p to vanish: r < 1 - 1/(kappa + 1) in every mode
    count = int(min(40 * (kappa + 2), 3000))
    periods = simulate(mode, float(motor.stroke), a_r, acc, count)
    last = periods[-1]
    # the simulation adds up a few thousand parabolas: 1e-9 leaves room for that rounding
    assert last.duration == pytest.approx(float(ind.period), rel=1e-9)
    assert last.displacement == pytest.approx(float(ind.step), rel=1e-9)
    assert last.mean == pytest.approx(float(ind.velocity), rel=1e-9)
    assert last.mean / (last.v_max - last.v_min) == pytest.approx(float(ind.smoothness), rel=1e-9)
    v = float(ind.velocity)
    # p_q from the definition, on the simulated periods; away from ties at the threshold
    paper = next(n for n, p in enumerate(periods, 1) if p.paper_mean >= q * v)
    true = next(n for n, p in enumerate(periods, 1) if p.mean >= q * v)
    near_tie = any(
        abs(p.paper_mean / (q * v) - 1) < 1e-9 or abs(p.mean / (q * v) - 1) < 1e-9
        for p in periods[: true + 1]
    )
    if not near_tie:
        assert int(ind.startup_periods) == paper
        assert int(exact.startup_periods) == true


@settings(max_examples=200, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas, q=qs)
def test_properties_of_table_2(motor, stick, slip, q) -> None:  # type: ignore[no-untyped-def]
    for mode in Mode:
        kappa = slip if mode.slip_slip else stick
        ind = _at(motor, mode, kappa, q)
        # two formulas of the paper for one quantity: v T = x (within float rounding)
        assert float(ind.velocity * ind.period) == pytest.approx(float(ind.step), rel=1e-12)
        assert float(ind.smoothness) >= 0.5
        assert float(ind.startup_time) >= float(ind.period) * (1 - 1e-15)
        assert int(ind.startup_periods) >= 1
        exact = _at(motor, mode, kappa, q, "exact")
        # the exact mean never exceeds criterion (60)'s, so it never needs fewer periods
        assert int(exact.startup_periods) >= int(ind.startup_periods)
        assert int(exact.startup_periods) <= int(ind.startup_periods) + 1


@settings(max_examples=60, deadline=None)
@given(motor=motors())
def test_velocity_trends_with_kappa(motor) -> None:  # type: ignore[no-untyped-def]
    stick = np.linspace(0.01, 1.0, 50)
    slip = np.linspace(1.01, 20.0, 50)
    for mode, kappas, trend in [
        (Mode.DISCRETE_STICK_SLIP, stick, 1),
        (Mode.CONTINUOUS_STICK_SLIP, stick, 1),
        (Mode.DISCRETE_SLIP_SLIP, slip, -1),  # figure 10: falls with kappa
    ]:
        velocity = _at(motor, mode, kappas).velocity  # type: ignore[arg-type]
        assert np.all(trend * np.diff(velocity) > 0), mode
        smooth = _at(motor, mode, kappas).smoothness  # type: ignore[arg-type]
        assert np.all(np.diff(smooth) > 0) if mode.continuous else np.all(smooth == 0.5)


@settings(max_examples=100, deadline=None)
@given(motor=motors())
def test_continuous_slip_slip_velocity_rises_once_a_r_exceeds_half_ad_minus(motor) -> None:  # type: ignore[no-untyped-def]
    # Eq. (57) goes as (2 a_R - a_d^-)/sqrt(a_R), whose slope has the sign of 2 a_R + a_d^-:
    # it rises with kappa (figure 10) once a_R > |a_d^-|/2, always so for gamma = 0 since
    # then a0+ >= |ad-|, but an uphill motor on a steep rod is slower at first.
    acc = motor.accelerations()
    kappas = np.linspace(1.001, 20.0, 400)
    velocity = _at(motor, Mode.CONTINUOUS_SLIP_SLIP, kappas).velocity  # type: ignore[arg-type]
    middle = 0.5 * (kappas[1:] + kappas[:-1]) * float(acc.a0_plus)
    slope_sign = np.sign(2 * middle + float(acc.ad_minus))
    clear = np.abs(2 * middle + float(acc.ad_minus)) > 1e-3 * abs(float(acc.ad_minus))
    assert np.all(np.sign(np.diff(velocity))[clear] == slope_sign[clear])


@settings(max_examples=30, deadline=None)
@given(motor=motors(incline=False))
def test_horizontal_motor_is_faster_with_kappa_in_every_continuous_mode(motor) -> None:  # type: ignore[no-untyped-def]
    velocity = _at(motor, Mode.CONTINUOUS_SLIP_SLIP, np.linspace(1.001, 20.0, 100)).velocity  # type: ignore[arg-type]
    assert np.all(np.diff(velocity) > 0)


def test_jump_at_kappa_one(paper_motor) -> None:  # type: ignore[no-untyped-def]
    # Figure 10: the velocity jumps at kappa = 1 when mu_0 != mu_d, since the slider's
    # acceleration drops from a0+ (stuck) to ad+ (sliding).
    stick = _at(paper_motor, Mode.CONTINUOUS_STICK_SLIP, 1.0)
    slip = _at(paper_motor, Mode.CONTINUOUS_SLIP_SLIP, 1.0 + 1e-12)
    assert float(slip.velocity) < float(stick.velocity)


def test_arrays_broadcast_like_scalars(paper_motor) -> None:  # type: ignore[no-untyped-def]
    kappas = np.array([1.5, 2.0, 4.0])
    batch = _at(paper_motor, Mode.CONTINUOUS_SLIP_SLIP, kappas)  # type: ignore[arg-type]
    for i, kappa in enumerate(kappas):
        one = _at(paper_motor, Mode.CONTINUOUS_SLIP_SLIP, float(kappa))
        for name in one._fields:
            assert getattr(batch, name)[i] == getattr(one, name)
    assert batch.startup_periods.dtype == np.int64


def test_continuous_stick_slip_can_start_in_one_period(paper_motor) -> None:  # type: ignore[no-untyped-def]
    # The paper's p_0.99 = 2 holds for typical kappas only: the first period's mean is
    # v1/2 = v̄∞/(1 + rho), within 1 % of v̄∞ once rho = aR/(aR - ad-) < 1/99.
    tiny = _at(paper_motor, Mode.CONTINUOUS_STICK_SLIP, 0.005)
    assert int(tiny.startup_periods) == 1
    assert int(_at(paper_motor, Mode.CONTINUOUS_STICK_SLIP, 0.5).startup_periods) == 2


@pytest.mark.parametrize("mode", [Mode.DISCRETE_STICK_SLIP, Mode.DISCRETE_SLIP_SLIP])
def test_discrete_modes_start_in_one_period_for_any_q(paper_motor, mode: Mode) -> None:  # type: ignore[no-untyped-def]
    # Every period repeats the first (eqs. 21, 44), also for the largest q below 1: the
    # rounding of x̄∞/T against v̄∞ made p = 2 for 128 of these 1000 stick-slip kappas.
    kappas = (
        np.linspace(0.01, 1.0, 1000)
        if mode is Mode.DISCRETE_STICK_SLIP
        else np.linspace(1.01, 100.0, 1000)
    )
    q = np.nextafter(1.0, 0.0)
    ind = _at(paper_motor, mode, kappas, q)  # type: ignore[arg-type]
    assert ind.startup_periods.tolist() == [1] * len(kappas)
    np.testing.assert_array_equal(ind.startup_time, ind.period)


def test_kappa_ranges() -> None:
    assert STICK_SLIP_KAPPA.contains([0.0, 1e-9, 1.0, 1.0 + 1e-12]).tolist() == [
        False,
        True,
        True,
        False,
    ]
    assert SLIP_SLIP_KAPPA.contains([1.0, 1.0 + 1e-12, 1e9, np.inf]).tolist() == [
        False,
        True,
        True,
        False,
    ]
    assert STICK_SLIP_KAPPA.describe() == "0 < kappa <= 1"
    assert SLIP_SLIP_KAPPA.describe() == "kappa > 1"
    assert set(MODE_FUNCTIONS) == set(Mode)


@given(st.sampled_from(list(Mode)))
def test_mode_names(mode: Mode) -> None:
    assert mode.label.replace(" ", "-") == mode.value
    assert mode.continuous == ("continuous" in mode.value)
    assert set(mode.equations) == {"period", "step", "startup_time", "velocity", "smoothness"}


def test_the_equations_of_a_mode_are_read_only() -> None:
    """Mode.equations handed out the module's own dict: an edit by one caller changed the
    equation numbers of every later datasheet and `inertia size` table."""
    with pytest.raises(TypeError):
        Mode.CONTINUOUS_SLIP_SLIP.equations["velocity"] = "99"  # type: ignore[index]
    assert Mode.CONTINUOUS_SLIP_SLIP.equations["velocity"] == "57"


@given(
    st.floats(1e-12, 1e12)
    | st.floats(1 - 1e-9, 1 + 1e-9)
    | st.floats(MIN_KAPPA, MIN_KAPPA * (1 + 1e-9), exclude_min=True)
)
def test_kappa_text_stays_on_its_side_of_one_and_of_the_least_kappa(kappa: float) -> None:
    """On its side of 1 (stick-slip or slip-slip) and above MIN_KAPPA (taken), with no
    digit more than that needs."""

    def sides(number: float) -> tuple[bool, ...]:
        return (number > 1, number < 1, number > MIN_KAPPA)

    text = kappa_text(kappa)
    shown = float(text)
    assert sides(shown) == sides(kappa)
    # no digit more than that needs: as in messages (%g, 1e9) where that stays on its side
    plain = short_number(kappa)
    if sides(float(plain)) == sides(kappa):
        assert text == plain
    else:
        assert len(text) > len(plain)
        assert abs(shown - kappa) <= abs(float(plain) - kappa)
        # one digit fewer would not do
        mantissa = text.partition("e")[0].replace(".", "").lstrip("0")
        assert sides(float(f"{kappa:.{len(mantissa) - 1}g}")) != sides(kappa)


@given(st.floats(-1e300, 1e300), st.sampled_from([1e-12, 2e-6, 1.0, 1e6, 1e9, -3.5]))
def test_on_its_side_stays_on_its_side_with_no_digit_more(value: float, border: float) -> None:
    text = on_its_side(value, border)

    def side(number: float) -> int:
        return (number > border) - (number < border)

    assert side(float(text)) == side(value)
    mantissa = text.partition("e")[0].lstrip("-").replace(".", "").lstrip("0")
    if len(mantissa) > 6:  # more than short_number's digits: one fewer would cross
        assert side(float(f"{value:.{len(mantissa) - 1}g}")) != side(value)
    else:
        assert text == short_number(value)


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_exact_number_reads_back_as_the_number_with_no_digit_more(value: float) -> None:
    text = exact_number(value)
    assert float(text) == value
    assert re.search(r"e[-+]?0|e\+", text) is None  # 1e12 and 1e-7, not 1e+12 or 1e-07
    mantissa = text.partition("e")[0].lstrip("-").replace(".", "").lstrip("0")
    if len(mantissa) > 6:  # more than %g's digits: one fewer would not read back
        assert float(f"{value:.{len(mantissa) - 1}g}") != value


@pytest.mark.parametrize(
    ("value", "said"), [(1e-320, "1e-320"), (5e-324, "5e-324"), (-2.5e-310, "-2.5e-310")]
)
def test_exact_number_writes_a_subnormal_as_short_as_it_reads_back(value: float, said: str) -> None:
    """Below 2.2e-308 a float holds fewer digits than %g writes: '%g' of 1e-320 is
    9.99989e-321, which reads back as 1e-320 too; `--stick-kappa 1e-320` was said to be
    9.99989e-321 out of range."""
    assert exact_number(value) == said


@given(st.floats(1e16, 1e300) | st.floats(-1e300, -1e16))
def test_a_large_number_in_full_reads_back_and_adds_only_zeros(value: float) -> None:
    """in_full and significant write a large number in full: with the digits of its
    shortest text and zeros, not the float's binary tail (12345678000000000327680)."""
    from calc.templating import significant

    text = in_full(value)
    assert significant(value) == text
    assert float(text) == value
    digits = repr(value).lstrip("-").partition("e")[0].replace(".", "").strip("0")
    assert text.lstrip("-").rstrip("0") == digits.rstrip("0")


def test_kappa_text_near_one() -> None:
    assert [kappa_text(k) for k in (1.0, 1.000001, 0.9999999, 1 + 2**-52, 1 - 2**-53)] == [
        "1", "1.000001", "0.9999999", "1.0000000000000002", "0.9999999999999999",
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("seconds", "said"),
    [
        (449e-6, "449 µs"),
        (0.04945, "49.45 ms"),
        (999.96e-6, "1 ms"),  # rounded to four digits, it was '1000 µs'
        (1e-3 - 1e-12, "1 ms"),  # a hair below 1 ms, as a computed time may be
        (999.94e-6, "999.9 µs"),
        (-999.96e-6, "-1 ms"),
        (2000.0, "2000 s"),  # no prefix beyond s: in SI, with no 10³
    ],
)
def test_a_quantity_is_said_in_the_unit_that_reads_it_1_to_999(seconds: float, said: str) -> None:
    assert si_quantity(seconds, "s") == said


@pytest.mark.parametrize("mode", list(Mode))
@pytest.mark.parametrize("varied", [0, 1, 2, 3, 4])
def test_every_indicator_has_the_broadcast_shape_of_the_inputs(mode: Mode, varied: int) -> None:
    """An array of strokes gave the continuous modes one p_q and one ς∞ for all of them
    (they do not depend on the stroke), an array of q one period for all: Indicators are
    'arrays of one broadcast shape', and element i is the indicators of input i."""
    a0, ad = 123.9877257142857, 112.7161142857143
    inputs: list[float] = [25e-6, (2.0 if mode.slip_slip else 0.5) * a0, ad, -ad, 0.99]
    values = [inputs[varied], inputs[varied] * (0.9 if varied == 4 else 1.3)]
    swept = indicators(
        mode, *[np.array(values) if i == varied else v for i, v in enumerate(inputs)]
    )
    for field in swept._fields:
        assert np.shape(getattr(swept, field)) == (2,), field
    for i, value in enumerate(values):
        single = indicators(mode, *[value if j == varied else v for j, v in enumerate(inputs)])
        assert [float(getattr(swept, f)[i]) for f in swept._fields] == [
            float(getattr(single, f)) for f in single._fields
        ]


finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e300, max_value=1e300)
# numbers as files write them, whose float may lie just below its short decimal (1e-188)
decimals = st.one_of(finite, finite.map(lambda value: float(f"{value:.2g}")))


@given(decimals, st.integers(-3, 3), st.booleans())
@settings(max_examples=400, deadline=None)
def test_numbers_apart_tell_any_two_numbers_apart_in_the_fewest_digits(
    value: float, ulps: int, whole: bool
) -> None:
    """A limit of 1.6 next to the float just below it read 'min 1.6000000000000001', the
    digits of its binary value, though the file says 1.6 and that is the float: each
    number now gets as many digits as tell the two apart and no more than its own."""
    other = value
    for _ in range(abs(ulps)):
        other = math.nextafter(other, math.inf if ulps > 0 else -math.inf)
    first, second = numbers_apart(value, other, whole)
    assert (first == second) == (value == other)
    assert (float(first) == float(second)) == (value == other)  # not 2e4 beside 20000
    for number, text in ((value, first), (other, second)):
        # repr's digits; one more for a number halfway between two of them (2**-24), which
        # '%g' rounds to the even one, which reads back as another number
        assert _significant(text) <= max(4, _significant(repr(number)) + 1)
    assert numbers_apart(1.5999999999999999, 1.6) == ("1.5999999999999999", "1.6")
    # 20000 at its own 4 digits is '2e4', which read as 20000, as 20000.5 does at 5
    assert numbers_apart(20000.0, 20000.5) == ("20000", "20000.5")
    above = math.nextafter(1e-188, 1.0)  # 1e-188 is 9.999999999999999e-189 at 16 digits
    assert numbers_apart(1e-188, above) == ("1e-188", "1.0000000000000001e-188")
    tie = -(2.0**-24)  # -5.960464477539063e-08, a tie at 16 digits
    assert numbers_apart(tie, math.nextafter(tie, 0.0)) == (
        "-5.9604644775390625e-8",
        "-5.960464477539062e-8",
    )


def _significant(text: str) -> int:
    """The digits of a number's text from its first non-zero to its last: '-1.50e3': 2."""
    return len(re.sub(r"e.*|[-.]", "", text).strip("0")) or 1


def test_sections_and_equations_are_those_of_the_paper() -> None:
    """The datasheet cites these: section 4.1, 4.2, 4.4 and 4.5 of [1] derive the four
    modes, and table 2 numbers the equation of each indicator (T, x̄∞, T p_0.99, v̄∞,
    ς∞ in its rows); continuous slip-slip has no closed start-up, sequences (55)-(56)
    with criterion (60) instead."""
    table_2 = {  # mode: (section, T, x̄∞, T p_0.99, v̄∞, ς∞)
        Mode.DISCRETE_STICK_SLIP: ("4.1", "19", "18", "21", "20", "22"),
        Mode.CONTINUOUS_STICK_SLIP: ("4.2", "28", "30", "31", "29", "32"),
        Mode.DISCRETE_SLIP_SLIP: ("4.4", "42", "41", "44", "43", "45"),
        Mode.CONTINUOUS_SLIP_SLIP: ("4.5", "46", "58", "55-56, 60", "57", "59"),
    }
    for mode, (section, *numbers) in table_2.items():
        assert mode.section == section
        fields = ["period", "step", "startup_time", "velocity", "smoothness"]
        assert mode.equations == dict(zip(fields, numbers, strict=True))


@pytest.mark.parametrize(
    ("given", "meant"),
    [("fast", ""), ("Continuous_Slip_Slip", "; did you mean 'continuous-slip-slip'?"),
     ("continous-slip-slip", "; did you mean 'continuous-slip-slip'?"), (3, "")],
)  # fmt: skip
def test_a_name_that_is_no_mode_is_told_the_modes(given: object, meant: str) -> None:
    """Mode('fast'), and so evaluate(...).mode('fast') and modes=['fast'], was Enum's
    "'fast' is not a valid Mode", which names no mode to give instead."""
    told = (
        f"{given!r} is not a valid Mode; the modes are discrete-stick-slip, "
        f"continuous-stick-slip, discrete-slip-slip and continuous-slip-slip{meant}"
    )
    with pytest.raises(ValueError, match=f"^{re.escape(told)}$"):
        Mode(given)
