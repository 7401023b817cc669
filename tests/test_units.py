"""calc.units: quantities with units, parsed by pint, converted to SI exactly."""

from __future__ import annotations

import hashlib
import json
import math
import os
import pickle
import re
import subprocess
import sys
import threading
import types
from pathlib import Path

import pytest

from calc import units
from calc.motorfile import parse_motor
from calc.units import Measured, parse_quantity


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("25 um", "length", 25e-6),
        ("25 µm", "length", 25e-6),  # micro sign
        ("25 μm", "length", 25e-6),  # Greek mu
        ("0.025 mm", "length", 25e-6),
        ("0.001 in", "length", 2.54e-5),
        ("2.6 g", "mass", 0.0026),  # decimal, not 0.0026000000000000003
        ("1400 mg", "mass", 0.0014),
        ("1 N", "force", 1.0),
        ("1 kg*m/s^2", "force", 1.0),
        ("9.81 m/s^2", "acceleration", 9.81),
        ("9.81 m/s²", "acceleration", 9.81),
        ("9.81 m s^-2", "acceleration", 9.81),
        ("1 g0", "acceleration", 9.80665),
        ("180 deg", "angle", math.pi),
        ("0.5 rad", "angle", 0.5),
        ("5 kHz", "frequency", 5000.0),
        ("2 ms", "time", 0.002),
        ("30 mm/s", "velocity", 0.03),
        ("-1.5e-3 m", "length", -1.5e-3),
    ],
)
def test_parse(text: str, kind: str, si: float) -> None:
    value = parse_quantity(text, kind)
    assert float(value) == si  # exact: the decimal literal times the unit's SI scale
    assert str(value) == text.strip()


@pytest.mark.parametrize(
    ("text", "hertz"),
    [
        ("48000 rpm", 800.0),
        ("1 rps", 1.0),
        ("1 cycle/s", 1.0),
        ("1 turn/s", 1.0),
        ("3 revolution/minute", 0.05),
        ("360 deg/s", 1.0),
        ("1000 rad/s", 1000 / (2 * math.pi)),  # an angular frequency: omega = 2 pi f
        ("2.5 kHz", 2500.0),
    ],
)
def test_rotational_rates_are_frequencies_of_whole_turns(text: str, hertz: float) -> None:
    # pint counts the radian as dimensionless, so on its own it reads 1 rps as 2 pi Hz;
    # relative 1e-15: the decimal literal times a scale that went through one division
    assert float(parse_quantity(text, "frequency")) == pytest.approx(hertz, rel=1e-15)


@pytest.mark.parametrize(
    ("text", "hertz"),
    [("2 kcycle/s", 2000.0), ("2 turn/ms", 2000.0), ("1 kcycle/s", 1000.0),
     ("3 Mcycle/s", 3e6), ("120000 rpm", 2000.0), ("7200 deg/s", 20.0)],
)  # fmt: skip
def test_a_prefixed_rotational_rate_is_exact(text: str, hertz: float) -> None:
    """Converted by way of rad/s and divided by 2 pi, '2 kcycle/s' and '2 turn/ms' were
    1999.9999999999998 Hz, where '2 kHz' is 2000 Hz: 2000 Hz was above a limit of 2 kcycle/s."""
    assert float(parse_quantity(text, "frequency")) == hertz


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("1 thou", "length", 2.54e-05),  # the inch of 1959 is 25.4 mm exactly
        ("5 thou", "length", 0.000127),
        ("1 ft", "length", 0.3048),
        ("1 ft/s", "velocity", 0.3048),
        ("1 lb", "mass", 0.45359237),
        ("1 oz", "mass", 0.028349523125),  # a sixteenth of a pound
        ("1 grain", "mass", 6.479891e-05),
        ("1 lbf", "force", 4.4482216152605),  # 0.45359237 kg * 9.80665 m/s^2
        ("2 ozf", "force", 0.5560277019075625),  # 2/16 of that
        ("1 kip", "force", 4448.2216152605),
        ("1 ft/s**2", "acceleration", 0.3048),
        ("1 synodic_month", "time", 2551442.8896),  # 29.530589 days
    ],
)
def test_units_defined_in_decimals_are_those_decimals(text: str, kind: str, si: float) -> None:
    """Each scale is the float nearest the unit's exact value, as a decimal literal of it
    is: pint's float arithmetic on its definitions made 1 thou 2.5399999999999997e-05 m
    and 1 lbf 4.4482216152605005 N, and 5 thou then 0.00012699999999999997 m."""
    assert float(parse_quantity(text, kind)) == si


def test_logarithmic_units_are_told_as_before() -> None:
    """pint works out its logarithmic units in floats alone (decimal ones raise
    TypeError): they are still dimensionless, not unknown."""
    with pytest.raises(ValueError, match="'3 dB' is dimensionless; expected a length"):
        parse_quantity("3 dB", "length")


@pytest.fixture
def own_memo(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A unit memo of the test's own, so that one an older version wrote cannot answer
    for pint."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setattr(units, "_memo", units._UnitMemo())


@pytest.mark.parametrize(
    ("text", "kind", "dimension"),
    [
        ("1 eps0", "length", "[current] ** 2 * [time] ** 4 / [mass] / [length] ** 3"),
        ("1 Z_0", "force", "[mass] * [length] ** 2 / [time] ** 3 / [current] ** 2"),
        ("1 a_u_intensity", "time", "[mass] / [time] ** 3"),
    ],
)
@pytest.mark.usefixtures("own_memo")
def test_whole_powers_of_a_dimension_are_written_whole(
    text: str, kind: str, dimension: str
) -> None:
    """These units' powers pass through the square root of the fine-structure constant:
    in decimal they are Decimal('3.0'), which pint wrote '[time] ** 3.0'; the dimensions
    expected are pint's own in floats, as the message wrote them before."""
    message = f"'{text}' is of dimension {dimension}; expected"
    with pytest.raises(ValueError, match=re.escape(message)):
        parse_quantity(text, kind)


@pytest.mark.parametrize(
    ("value", "kind", "message"),
    [
        ("25 g", "length", "'25 g' is a mass; expected a length such as '25 um'"),
        ("5 m/m", "angle", "'5 m/m' is not an angle"),
        ("5 %", "angle", "'5 %' is not an angle"),
        ("3 s", "velocity", "'3 s' is a time; expected a velocity"),
        ("3 m*s", "velocity", "'3 m*s' is of dimension [length] * [time]"),
        ("25 %", "length", "'25 %' is dimensionless; expected a length such as '25 um'"),
        ("2 mm/m", "velocity", "'2 mm/m' is dimensionless; expected a velocity such as"),
        ("5 rad/s^2", "frequency", "'5 rad/s^2' is of dimension 1 / [time] ** 2 times an angle"),
        ("5 deg*m/s", "velocity", "'5 deg*m/s' is of dimension [length] / [time] times an angle"),
        ("5 rpm", "time", "'5 rpm' is a frequency; expected a time"),
        (25, "length", "25 has no unit; write it with one, such as '25 m' or '25 um'"),
        (
            2.5e-05,
            "length",
            "2.5e-05 has no unit; write it with one, such as '2.5e-05 m' or '2.5e-05 um'",
        ),
        ("25", "length", "'25' has no unit"),
        (True, "length", "got the boolean true"),
        (None, "mass", "got an empty value"),
        ([1], "mass", "got a list"),
        ("abc", "length", "'abc' does not start with a number"),
        ("1 2 m", "length", "cannot read the unit '2 m'"),
        # not "unknown unit 'degdegree' in 'deg°'", as pint spells '°' before it reads
        ("30 deg\u00b0", "angle", "'30 deg\u00b0': cannot read the unit 'deg\u00b0'; expected"),
        ("25 \u00b0m", "length", "'25 \u00b0m': cannot read the unit '\u00b0m'; expected a"),
        ("1 m**9**9**9", "length", "the unit 'm**9**9**9' has a power of a power"),
        ("1 m^01", "length", "the unit 'm^01' has the power '^01' with a leading zero; write "
         "the power as 1"),
        ("1e400 m", "length", "'1e400 m' is beyond the numbers this tool computes with (about "
         "1e308 in SI units); expected a length such as '25 um'"),
        ("1 foo", "length", "unknown unit 'foo'"),
        ("1 " + "m" * 200, "length", "too long for a quantity"),
        # numbers as YAML 1.1 wrote them, or in another base: said in decimal, and where
        # no unit was written, with the SI and the usual one rather than one guessed
        ("25_000", "length", "'25_000': a number has no underscores; write 25000 with a unit, "
         "such as '25000 m' or '25000 um'"),
        ("25_000 nm", "length", "'25_000 nm': a number has no underscores; write '25000 nm'"),
        ("0b1", "length", "'0b1': the number of a quantity is decimal; write 1 with a unit, "
         "such as '1 m' or '1 um'"),
        ("-0x1F", "angle", "'-0x1F': the number of a quantity is decimal; write -31 with a "
         "unit, such as '-31 rad' or '-31 deg'"),
        ("0o17 um", "length", "'0o17 um': the number of a quantity is decimal; write '15 um'"),
        ("0o17um", "length", "'0o17um': the number of a quantity is decimal; write '15 um'"),
        ("0x10cm", "length", "unknown unit 'x10cm'"),  # 16 cm, or 268 m: not guessed
        ("0x1F_FF Hz", "frequency", "'0x1F_FF Hz': the number of a quantity is decimal; "
         "write '8191 Hz'"),
        ("0x__1 Hz", "frequency", "unknown unit 'x__1'"),  # no number at all: as before
        # a decimal comma, or commas between thousands: not the number 1 and a unit ',5 N'
        ("1,5 N", "force", "'1,5 N': a number has a decimal point, not a comma; write '1.5 N'"),
        ("1,4g", "mass", "'1,4g': a number has a decimal point, not a comma; write '1.4 g'"),
        ("1,500 N", "force", "'1,500 N': a number has a decimal point, not a comma, and none "
         "between thousands; write '1.500 N' or '1500 N'"),
        ("25,000,000 pm", "length", "'25,000,000 pm': a number has no commas between "
         "thousands; write '25000000 pm'"),
        ("2,5", "length", "'2,5': a number has a decimal point, not a comma; write 2.5 with a "
         "unit, such as '2.5 m' or '2.5 um'"),
        ("1,5,3 N", "force", "cannot read the unit ',5,3 N'"),  # no number it could be
        # spaces between thousands, as SI writes them: not 25 and a unit '000 nm'
        ("25 000 nm", "length", "'25 000 nm': a number has no spaces between thousands; "
         "write '25000 nm'"),
        ("1\u202f500\u202f000 nm", "length", "no spaces between thousands; write '1500000 nm'"),
        ("25 000", "length", "'25 000': a number has no spaces between thousands; write "
         "25000 with a unit, such as '25000 m' or '25000 um'"),
        ("25 00 nm", "length", "cannot read the unit '00 nm'"),  # no thousands
        # a power of ten as documents write it: not the number and a unit '×10⁻⁵ m'
        ("2.5\u00d710\u207b\u2075 m", "length", "'2.5\u00d710\u207b\u2075 m': a power of ten "
         "is written with an 'e'; write '2.5e-5 m'"),
        ("25 x 10^-6 m", "length", "write '25e-6 m'"),
        ("5 \u00b7 10^(3) Hz", "frequency", "write '5e3 Hz'"),
        # a minus as documents write it, pasted: said as such, not as "no number"
        ("\u221230 deg", "angle", "'\u221230 deg': a minus is the ASCII '-', not '\u2212' "
         "(U+2212 MINUS SIGN); write '-30 deg'"),
        ("2.5e\u20135 m", "length", "'2.5e\u20135 m': a minus is the ASCII '-', not '\u2013' "
         "(U+2013 EN DASH); write '2.5e-5 m'"),
        ("\u2212\u221230 deg", "angle", "'\u2212\u221230 deg' does not start with a number"),
        ("30 m\u2212s", "length", "cannot read the unit 'm\u2212s'"),  # no minus makes it
        # a sign that looks like the degree's: the ordinal of a Spanish keyboard, a ring
        ("30 \u00ba", "angle", "'30 \u00ba': the degree sign is '\u00b0', not '\u00ba' "
         "(U+00BA MASCULINE ORDINAL INDICATOR); write '30\u00b0'"),
        ("-30\u02da", "angle", "'-30\u02da': the degree sign is '\u00b0', not '\u02da' "
         "(U+02DA RING ABOVE); write '-30\u00b0'"),
        ("30 \u00ba", "length", "'30 \u00ba': unknown unit '\u00ba'; expected a length"),
        ("\uff12\uff15 um", "length", "'\uff12\uff15 um': a number is written in the digits "
         "0-9; write '25 um'"),  # full-width digits, which Decimal reads
        ("\u0662\u0660us", "time", "'\u0662\u0660us': a number is written in the digits 0-9; "
         "write '20 us'"),  # Arabic-Indic
        # units that pint reads as another than the one a motor file may well mean
        ("1 mil", "length", "'1 mil' is an angle, the angular mil; a thousandth of an inch is "
         "'1 thou'"),
        # its plural, as '5 mils' is as often written: was "is an angle; expected a length"
        ("5 mils", "length", "'5 mils' is an angle, in angular mils; a thousandth of an inch "
         "is '5 thou'"),
        # within a unit too: '1 mil/s' had read "is a frequency", with no word of the inch
        ("1 mil/s", "velocity", "'1 mil/s': 'mil' is the angular mil; a thousandth of an inch "
         "is 'thou': write '1 thou/s'"),
        ("2 mil s^-2", "acceleration", "'2 mil s^-2': 'mil' is the angular mil; a thousandth of "
         "an inch is 'thou': write '2 thou s^-2'"),
        ("-3 mil/s", "velocity", "write '30 thou/s'"),
        ("5 mil", "velocity", "'5 mil' is an angle; expected a velocity"),  # no thou reads
        ("1 mils/s", "velocity", "'1 mils/s' is a frequency"),  # pint's plural: no 'thous'
        ("1.4 G", "mass", "'1.4 G' is the gauss, a magnetic flux density; a gram is '1.4 g'"),
        ("30 ms", "velocity", "'30 ms' is a time, in milliseconds; metres per second are '30 m/s'"),
        # metres per second run together, as SI documents write m s^-2 unspaced: per ms
        ("9.81 ms^-2", "acceleration", "'9.81 ms^-2': 'ms' is the millisecond; metres per "
         "second squared are '9.81 m s^-2'"),  # was "of dimension 1 / [time] ** 2"
        ("9.81 ms-2", "acceleration", "'9.81 ms-2': 'ms' is the millisecond; metres per "
         "second squared are '9.81 m s^-2'"),  # was "cannot read the unit 'ms-2'"
        ("30 ms\u207b\u00b9", "velocity", "'30 ms\u207b\u00b9': 'ms' is the millisecond; "
         "metres per second are '30 m s^-1'"),  # was "is a frequency"
        ("1 g", "acceleration", "'1 g' is a mass, in grams; the standard gravity is '1 g0'"),
        # with a number a gravity takes: 0 (weightless), else 1 g0, not the 9.81 of m/s^2
        ("0 g", "acceleration", "'0 g' is a mass, in grams; the standard gravity is '0 g0'"),
        ("-1 g", "acceleration", "'-1 g' is a mass, in grams; the standard gravity is '1 g0'"),
        # 'G', as g-forces are written, is the gauss: not "of dimension [mass] ** 0.5 / ..."
        ("1 G", "acceleration", "'1 G' is the gauss, a magnetic flux density; the standard "
         "gravity is '1 g0'"),
        ("-1 G", "acceleration", "'-1 G' is the gauss, a magnetic flux density; the standard "
         "gravity is '1 g0'"),
        ("0 M/S^2", "acceleration", "write '0 m/s^2' (a unit's case matters)"),
        # a mass for a force, as a weight is often written: its force unit offered
        ("1 kg", "force", "'1 kg' is a mass; expected a force such as '1 N', or '1 kgf' for a "
         "weight in kgf"),
        ("-2 lb", "force", "'-2 lb' is a mass; expected a force such as '1 N', or '1 lbf' for a "
         "weight in lbf"),
        ("1 grain", "force", "'1 grain' is a mass; expected a force such as '1 N'"),  # no grainf
        # a '#' in text that is no plain YAML scalar (an option, a quoted value) is no comment
        ("25 um#x_R", "length", "cannot read the unit 'um#x_R'"),
        ("25 g#x_R", "length", "cannot read the unit 'g#x_R'"),  # 25 g is no length either
        # the grain, of the kind asked for, where a gram is as likely meant
        ("1.4 gr", "mass", "'1.4 gr' reads as grains (a grain is 64.8 mg), not grams; write "
         "'1.4 g', or '1.4 grain' for grains"),
        ("2.6 kgr", "mass", "'2.6 kgr' reads as kilograins (a grain is 64.8 mg), not kilograms; "
         "write '2.6 kg'"),
        ("3 mgr", "mass", "'3 mgr' reads as milligrains (a grain is 64.8 mg), not milligrams; "
         "write '3 mg'"),
        ("-1 gr", "mass", "'-1 gr' reads as grains (a grain is 64.8 mg), not grams; write "
         "'1.4 g', or '1.4 grain' for grains"),
        ("1000 1/s", "frequency", "'1000 1/s': cannot read the unit '1/s'; write it as a power, "
         "'s^-1'; expected a frequency such as '5 kHz'"),
        # in 0-9 the number would be refused too: what else is wrong is said, not "write '25 g'"
        ("\uff12\uff15 g", "length", "'\uff12\uff15 g' is a mass; expected a length such as "
         "'25 um'"),
        ("\uff12\uff15 mil", "length", "'\uff12\uff15 mil' is an angle, the angular mil; a "
         "thousandth of an inch is '25 thou'"),
        # a velocity, a mass, a length is positive: not "are '-5 m/s'", which is refused
        ("-5 ms", "velocity", "'-5 ms' is a time, in milliseconds; metres per second are '30 m/s'"),
        ("0 G", "mass", "'0 G' is the gauss, a magnetic flux density; a gram is '1.4 g'"),
        ("-2 mil", "length", "'-2 mil' is an angle, the angular mil; a thousandth of an inch is "
         "'25 thou'"),
        # s^-1 is no length, m^-1 no frequency
        ("1000 1/s", "length", "'1000 1/s': cannot read the unit '1/s'; expected a length such "
         "as '25 um'"),
        ("30 1/m", "frequency", "'30 1/m': cannot read the unit '1/m'; expected a frequency such "
         "as '5 kHz'"),
        ("30 1/min", "frequency", "'30 1/min': cannot read the unit '1/min'; write it as a power, "
         "'min^-1'; expected a frequency such as '5 kHz'"),
        # a number over a unit reads as the number and '/s': told the power too
        ("1/s", "frequency", "'1/s': the unit '/s' has '/' without a unit before it; write "
         "'1 s^-1'; expected a frequency such as '5 kHz'"),
        ("1000 /min", "frequency", "'1000 /min': the unit '/min' has '/' without a unit before "
         "it; write '1000 min^-1'; expected a frequency such as '5 kHz'"),
        ("1/m", "frequency", "'1/m': the unit '/m' has '/' without a unit before it; expected "
         "a frequency such as '5 kHz'"),
        # a product sign between the number and its unit, as in '5 · mN': the unit to write
        ("5 \u00b7 mN", "force", "'5 \u00b7 mN': the unit '\u00b7 mN' has '\u00b7' without a "
         "unit before it; write '5 mN'; expected a force such as '1 N'"),
        ("25*um", "length", "'25*um': the unit '*um' has '*' without a unit before it; write "
         "'25 um'; expected a length such as '25 um'"),
        ("25 * g", "length", "'25 * g': the unit '* g' has '*' without a unit before it; "
         "expected a length such as '25 um'"),  # '25 g' no length either: no fix to give
        # a power as SI documents write it, without '^': told to raise it
        ("9.81 m s-2", "acceleration", "'9.81 m s-2': cannot read the unit 'm s-2'; write a "
         "power with '^', 'm s^-2'; expected an acceleration such as '9.81 m/s^2'"),
        ("9.81 m/s2", "acceleration", "'9.81 m/s2': unknown unit 's2' in 'm/s2'; write a power "
         "with '^', 'm/s^2'; expected an acceleration such as '9.81 m/s^2'"),
        ("50 mm s-1", "velocity", "'50 mm s-1': cannot read the unit 'mm s-1'; write a power "
         "with '^', 'mm s^-1'; expected a velocity such as '30 mm/s'"),
        # only where the power written so is of the kind asked for: m s^-2 is no velocity
        ("9.81 m s-2", "velocity", "'9.81 m s-2': cannot read the unit 'm s-2'; expected a "
         "velocity such as '30 mm/s'"),
        # a common unit of the kind in another case: told the unit, not only refused
        ("5 KHz", "frequency", "'5 KHz' is not a frequency as its unit is written; write "
         "'5 kHz' (a unit's case matters)"),
        ("5000 hz", "frequency", "write '5000 Hz' (a unit's case matters)"),
        ("5 MHZ", "frequency", "write '5 MHz'"),  # not the millihertz
        ("2 mS", "time", "'2 mS' is not a time as its unit is written; write '2 ms'"),  # siemens
        ("2 MS", "time", "write '2 ms'"),  # not the megasecond
        ("50 mm/S", "velocity", "write '50 mm/s'"),
        ("9.81 M/S^2", "acceleration", "write '9.81 m/s^2'"),
        ("1 kn", "force", "'1 kn' is not a force as its unit is written; write '1 kN'"),  # knots
        ("25 UM", "length", "write '25 um'"),
        ("25 \u039cM", "length", "write '25 µm'"),  # a capital mu
        ("3 KG", "mass", "write '3 kg'"),
        ("-3 KG", "mass", "write '1.4 kg'"),  # with a number the field takes
        ("-30 DEG", "angle", "write '-30 deg'"),  # which an angle may be
        (10**400, "length", "10000000000000000000000000000000000000000…0000000000 (401 "
         "digits) has no unit; write a number with one, such as '25 um'"),
        # pint multiplies in its pure numbers, as units: '25 um%' was taken as 0.25 um,
        # '60 mm/s%' as a limit of 0.6 mm/s (which a slow motor then met), '10kHz%' as
        # 100 Hz, where a plain number with a '%' is refused
        ("25 um %", "length", "'25 um %' has a pure number in its unit, percent (0.01); "
         "expected a length such as '25 um'"),
        ("25 um/%", "length", "'25 um/%' has a pure number in its unit, percent (0.01)"),
        ("25 um % %", "length", "'25 um % %' has a pure number in its unit, percent (0.01)"),
        ("25 um percent", "length", "has a pure number in its unit, percent (0.01)"),
        ("25 um ppm", "length", "has a pure number in its unit, ppm (1e-06)"),
        ("25 um permille", "length", "has a pure number in its unit, permille (0.001)"),
        ("25 um pi", "length", "has a pure number in its unit, pi (3.14159)"),
        ("25 um count", "length", "has a pure number in its unit, count (1)"),
        ("25 um bit", "length", "has a pure number in its unit, bit (1)"),
        ("25 um % ppm", "length", "has pure numbers in its unit, percent (0.01) and ppm (1e-06)"),
        ("60 mm/s%", "velocity", "'60 mm/s%' has a pure number in its unit, percent (0.01); "
         "expected a velocity"),
        ("10kHz%", "frequency", "'10kHz%' has a pure number in its unit, percent (0.01)"),
        ("10 rpm %", "frequency", "'10 rpm %' has a pure number in its unit, percent (0.01)"),
        ("30 deg %", "angle", "'30 deg %' has a pure number in its unit, percent (0.01); "
         "expected an angle"),
        ("1 rad pi", "angle", "has a pure number in its unit, pi (3.14159)"),
    ],
)  # fmt: skip
def test_refuse(value: object, kind: str, message: str) -> None:
    with pytest.raises(ValueError, match="^.*" + __import__("re").escape(message)):
        parse_quantity(value, kind)


@pytest.mark.parametrize(
    ("value", "kind", "si"),
    [("30 deg", "angle", math.radians(30)), ("1 turn", "angle", 2 * math.pi),
     ("2 rad/s", "frequency", 1 / math.pi), ("60 rpm", "frequency", 1.0),
     ("3 mm/m", "velocity", None)],
)  # fmt: skip
def test_angles_are_no_pure_numbers(value: str, kind: str, si: float | None) -> None:
    """pint's angles are dimensionless as its pure numbers are: they are still units of
    an angle, and of a frequency of turns (a ratio of lengths is what it was: no
    velocity)."""
    if si is None:
        with pytest.raises(ValueError, match=re.escape(f"'{value}' is dimensionless")):
            parse_quantity(value, kind)
    else:
        assert parse_quantity(value, kind) == pytest.approx(si, rel=1e-15)  # float rounding


def test_every_unit_a_case_slip_is_told_to_write_is_taken() -> None:
    """The fix is followed, not refused next: each common unit is of its kind, and one that
    is another unit in another case (Ms, mHz) is still taken as written."""
    from calc.units import _COMMON_UNITS

    for kind, common in _COMMON_UNITS.items():
        for unit in common:
            assert parse_quantity(f"2 {unit}", kind).unit == unit
    assert float(parse_quantity("2 Ms", "time")) == 2e6
    assert float(parse_quantity("5 mHz", "frequency")) == 5e-3


def test_the_gravity_a_gram_is_told_to_write_is_taken() -> None:
    """'0 g' is told '0 g0', a gravity a file takes (weightless), and '-1 g' the standard
    gravity '1 g0': not '9.81 g0', which is 96 m/s^2."""
    assert float(parse_quantity("0 g0", "acceleration")) == 0.0
    assert float(parse_quantity("1 g0", "acceleration")) == pytest.approx(9.80665)


def test_a_grain_written_out_is_taken() -> None:
    assert float(parse_quantity("1.4 grain", "mass")) == pytest.approx(1.4 * 64.79891e-6)


def test_measured_is_a_float_that_remembers_its_unit() -> None:
    value = parse_quantity("30 mm/s", "velocity")
    assert isinstance(value, float)
    assert value * 2 == 0.06
    assert (value.unit, value.scale) == ("mm/s", pytest.approx(1e-3))
    clone = __import__("pickle").loads(__import__("pickle").dumps(value))
    assert isinstance(clone, Measured)
    assert clone.unit == "mm/s"
    assert str(clone) == "30 mm/s"


def test_a_measured_is_read_only_as_a_float_is() -> None:
    """Its unit and number took writes, and a default (gravity '9.81 m/s^2') is one object
    shared by every motor that states none: one motor's edit made another print
    '1.62 m/s^2' while it computed with 9.81."""
    text = "name: x\nrod_mass: 2 g\nslider_mass: 1 g\nstroke: 25 um\ncontact_force: 1 N\n"
    text += "friction: {dynamic: 0.16, static: 0.176}\n"
    motor = parse_motor(text)
    for name in ("unit", "scale", "number", "other"):
        with pytest.raises(AttributeError, match=rf"^a Measured is read-only.*'{name}' cannot"):
            setattr(motor.gravity, name, "1.62")
        with pytest.raises(AttributeError, match="read-only"):
            delattr(motor.gravity, name)
    assert str(parse_motor(text).gravity) == "9.81 m/s^2"


def memo_file(cache: Path) -> Path:
    """The memo file of this pint under the cache folder ``cache`` ($XDG_CACHE_HOME)."""
    memo = units._UnitMemo()
    assert memo.locate()
    assert memo.path is not None
    assert memo.path.parent == cache / "inertia-calc"
    return memo.path


def test_unit_memo_round_trip(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    memo = units._UnitMemo()
    monkeypatch.setattr(units, "_memo", memo)
    first = float(parse_quantity("3 furlong", "length"))
    assert first == pytest.approx(3 * 201.168, rel=1e-5)  # pint's survey furlong
    stored = json.loads(memo_file(tmp_path).read_text())
    assert stored["units"]["furlong"][0] == "length"
    # a fresh process reads it back and does not need pint for it
    again = units._UnitMemo()
    monkeypatch.setattr(units, "_memo", again)
    monkeypatch.setattr(units, "facts_from_pint", lambda text: pytest.fail("pint was asked"))
    assert float(parse_quantity("3 furlong", "length")) == first


def test_installs_that_share_a_cache_keep_their_memos(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Two installs of pint (virtual environments sharing a home) stamp their memos
    differently. With one file for both, each run found the other's memo stale, asked pint
    again and wrote over it; each now keeps a file of its own."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    first = memo_file(tmp_path)
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    parse_quantity("3 furlong", "length")
    monkeypatch.setattr(units, "MEMO_VERSION", units.MEMO_VERSION + 1000)  # another stamp
    second = memo_file(tmp_path)
    assert second != first
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    parse_quantity("3 furlong", "length")
    assert sorted(tmp_path.joinpath("inertia-calc").iterdir()) == sorted([first, second])
    monkeypatch.setattr(units, "MEMO_VERSION", units.MEMO_VERSION - 1000)  # the first again
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    monkeypatch.setattr(units, "facts_from_pint", lambda text: pytest.fail("pint was asked"))
    assert float(parse_quantity("3 furlong", "length")) == pytest.approx(603.5, rel=1e-4)


def test_the_memo_of_a_pint_upgraded_or_gone_is_deleted(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Each upgrade of pint left its memo behind for good. When the memo of a new pint is
    first written, those of a pint that is gone or replaced are deleted; those of a pint
    still there, damaged ones and files not written as memos are kept."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    folder = tmp_path / "inertia-calc"
    folder.mkdir()
    kept_pint, gone_pint = tmp_path / "kept" / "pint.py", tmp_path / "gone" / "pint.py"
    for origin in (kept_pint, gone_pint):
        origin.parent.mkdir()
        origin.write_text("x = 1\n")
    upgraded = tmp_path / "C:upgraded" / "pint.py"  # a ':' in the path, as on Windows
    upgraded.parent.mkdir()
    upgraded.write_text("x = 1\n")

    def memo_of(origin: Path, version: int = units.MEMO_VERSION) -> Path:
        os.utime(origin, ns=(10**18, 10**18))  # 2001: older than the pint installed
        info = origin.stat()
        stamp = f"{version}:{origin}:{info.st_mtime_ns}:{info.st_size}"
        path = folder / f"units-{hashlib.sha256(stamp.encode()).hexdigest()[:16]}.json"
        path.write_text(json.dumps({"stamp": stamp, "units": {}}))
        return path

    kept, old_version, gone, replaced = (
        memo_of(kept_pint), memo_of(kept_pint, 1), memo_of(gone_pint), memo_of(upgraded)
    )  # fmt: skip
    gone_pint.unlink()
    upgraded.write_text("x = 2  # a new release\n")
    damaged = folder / "units-0123456789abcdef.json"
    damaged.write_text("{not json")
    named = folder / "units-mine.json"  # no memo's name: the hash of its stamp
    named.write_text(gone.read_text())
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    parse_quantity("3 furlong", "length")
    assert sorted(folder.iterdir()) == sorted(
        [kept, old_version, damaged, named, memo_file(tmp_path)]
    )
    assert not replaced.exists()
    gone_pint.write_text("x = 1\n")
    later = memo_of(gone_pint)  # looked for only when a new pint's memo is first written
    gone_pint.unlink()
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    parse_quantity("3 fathom", "length")
    assert later.exists()


@pytest.mark.parametrize("shared", [True, False])
def test_machines_that_share_a_cache_do_not_delete_each_others_memos(
    shared: bool, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Two machines or containers sharing a home, each with a pint of its own: at the same
    path with another time (``shared``), or at a path the other cannot see. Each found the
    other's memo replaced or gone when it first wrote its own, and deleted it: every run
    after one on the other machine asked pint again, for good. Of two such memos only the
    one of the older pint may go now, once."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    asked: list[str] = []
    ask = units.facts_from_pint
    monkeypatch.setattr(units, "facts_from_pint", lambda text: asked.append(text) or ask(text))
    find_spec = units.importlib.util.find_spec

    def run_on(machine: str, time: int) -> int:
        """A query on ``machine``, whose pint has the time ``time``; how often pint was asked."""
        origin = tmp_path / ("pint" if shared else machine) / "__init__.py"
        origin.parent.mkdir(exist_ok=True)
        origin.write_text("x = 1\n")
        os.utime(origin, ns=(time, time))
        spec = types.SimpleNamespace(origin=str(origin))
        monkeypatch.setattr(
            units.importlib.util,
            "find_spec",
            lambda name: spec if name == "pint" else find_spec(name),
        )
        monkeypatch.setattr(units, "_memo", units._UnitMemo())
        before = len(asked)
        parse_quantity("3 furlong", "length")
        if not shared:  # not there for the other machine
            origin.unlink()
        return len(asked) - before

    older, newer = ("a", 1_600_000_000 * 10**9), ("b", 1_700_000_000 * 10**9)
    runs = [older, newer, older, newer, older, newer]
    assert [run_on(*run) for run in runs] == [1, 1, 1, 0, 0, 0]


def test_unit_memo_survives_garbage(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "inertia-calc").mkdir()
    memo_file(tmp_path).write_text("{not json")
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    assert float(parse_quantity("25 um", "length")) == 25e-6


@pytest.mark.parametrize(
    "units_entry",
    [{"g": ["bogus", "[mass]", 0.001]}, {"g": ["mass", "[mass]", "0.001"]}, [], {"g": 1}],
    ids=["unknown kind", "scale as text", "a list", "not a triple"],
)
def test_a_damaged_memo_with_the_right_stamp_is_not_used(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, units_entry: object
) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    located = units._UnitMemo()
    assert located.locate()
    stamp = located.stamp  # that of this pint: the memo would be used if it were sound
    (tmp_path / "inertia-calc").mkdir()
    memo = {"stamp": stamp, "units": units_entry}
    memo_file(tmp_path).write_text(json.dumps(memo))
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    assert float(parse_quantity("2.6 g", "mass")) == 0.0026


@pytest.mark.parametrize(
    "content",
    ["[" * 100_000 + "]" * 100_000, '{"stamp": ' + "[" * 50_000 + "]" * 50_000 + "}"],
    ids=["nested list", "nested stamp"],
)
def test_a_deeply_nested_memo_is_not_a_bad_unit(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, content: str
) -> None:
    """json.loads raises RecursionError, no ValueError, on nesting this deep: the memo is
    then unused, not the first unit of the file refused ("cannot read the unit 'g'")."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "inertia-calc").mkdir()
    memo_file(tmp_path).write_text(content)
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    assert float(parse_quantity("2.6 g", "mass")) == 0.0026


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_memo_that_is_a_pipe_is_not_waited_for(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Reading a FIFO would wait for a writer for ever: only a regular file is read."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "inertia-calc").mkdir()
    os.mkfifo(memo_file(tmp_path))
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    found: list[float] = []
    reading = threading.Thread(
        target=lambda: found.append(float(parse_quantity("2.6 g", "mass"))), daemon=True
    )
    reading.start()
    reading.join(timeout=30)
    assert found == [0.0026], "the unit memo waited for a writer to its FIFO"


def test_unit_memo_is_optional_on_a_read_only_home(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))  # a file where a folder must be
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    assert float(parse_quantity("25 um", "length")) == 25e-6


def test_a_memo_that_cannot_be_put_in_place_leaves_no_temporary_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A folder where the memo would go: the memo written beside it could not replace it,
    and stayed, as '.units.PID.json', for each run."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    memo_file(tmp_path).mkdir(parents=True)
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    assert float(parse_quantity("25 um", "length")) == 25e-6
    assert [p.name for p in (tmp_path / "inertia-calc").iterdir()] == [memo_file(tmp_path).name]


def test_a_memo_cut_short_by_a_full_disk_leaves_no_temporary_file(tmp_path: Path) -> None:
    """A file size limit of 64 bytes, as a full disk or a quota: the part of the memo that
    was written stayed behind, as '.units.PID.json', a new one for each run."""
    import subprocess
    import sys

    script = (
        "import resource; resource.setrlimit(resource.RLIMIT_FSIZE, (64, 64)); "
        "from calc.units import parse_quantity; print(float(parse_quantity('25 um', 'length')))"
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=False,
        env={**os.environ, "XDG_CACHE_HOME": str(tmp_path)},
    )  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "2.5e-05\n", "")
    assert list((tmp_path / "inertia-calc").iterdir()) == []


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("25 um)", "'25 um)': the unit 'um)' has a ')' without a '(' before it"),
        ("25 um)(", "'25 um)(': the unit 'um)(' has a ')' without a '(' before it"),
        ("25 (um", "'25 (um': the unit '(um' has a '(' without a ')' after it"),
        ("25 ()um", "'25 ()um': the unit '()um' has '()' with no unit inside"),
        ("25 um**", "'25 um**': the unit 'um**' has '**' without a whole power from -99 to 99 "
                    "after it, such as 2"),
        ("25 um**one", "'25 um**one': the unit 'um**one' has '**' without a whole power"),
        ("1 m**1e400", "'1 m**1e400': the unit 'm**1e400' has '**' without a whole power"),
        ("1 m**1.5", "'1 m**1.5': the unit 'm**1.5' has '**' without a whole power"),
        ("1 m**100", "'1 m**100': the unit 'm**100' has the power '**100', out of range; a "
                     "power is from -99 to 99"),
        ("1 m^-(100)", "'1 m^-(100)': the unit 'm^-(100)' has '^' without a whole power"),
        ("1 m^(-100)", "'1 m^(-100)': the unit 'm^(-100)' has the power '^(-100)', out of range"),
        ("1 m⁻¹⁰⁰", "'1 m⁻¹⁰⁰': the unit 'm⁻¹⁰⁰' has the power '⁻¹⁰⁰', out of range"),
        ("1 m^" + "9" * 80, f"'1 m^{'9' * 80}': the unit 'm^{'9' * 80}' has the power "
                            f"'^{'9' * 80}', out of range"),
        ("1 m^001", "'1 m^001': the unit 'm^001' has the power '^001' with a leading zero; "
                    "write the power as 1"),
        ("1 m^-0099", "'1 m^-0099': the unit 'm^-0099' has the power '^-0099' with a leading "
                      "zero; write the power as -99"),
        ("1 m^000", "'1 m^000': the unit 'm^000' has the power '^000', which leaves no unit"),
        ("1 m**-0", "'1 m**-0': the unit 'm**-0' has the power '**-0', which leaves no unit"),
        ("1 m⁰", "'1 m⁰': the unit 'm⁰' has the power '⁰', which leaves no unit"),
        ("1 m⁻", "'1 m⁻': the unit 'm⁻' has '⁻', which is not a whole power such as ² or ⁻¹"),
        ("1 ^2", "'1 ^2': the unit '^2' has the power '^2' without a unit before it"),
        ("1 m*", "'1 m*': the unit 'm*' has '*' without a unit after it"),
        ("1 m/(s*)", "'1 m/(s*)': the unit 'm/(s*)' has '*' without a unit after it"),
        ("1 /m", "'1 /m': the unit '/m' has '/' without a unit before it"),
        ("1 m//s", "'1 m//s': the unit 'm//s' has '/' without a unit before it"),
        ("1 m*foo", "'1 m*foo': unknown unit 'foo' in 'm*foo'"),
    ],
)  # fmt: skip
def test_an_unreadable_unit_is_said_plainly(value: str, message: str) -> None:
    """Each once gave pint's parser's own words (a tokenizer's 'EOF in multi-line
    statement', 'AssertionError', a 'ParserHelper') or, for 1e400, a dimension
    '[length] ** inf'; the message names what is wrong and ends with what is right."""
    expected = re.escape(message) + ".*; expected a length such as '25 um'$"
    with pytest.raises(ValueError, match=f"^{expected}"):
        parse_quantity(value, "length")


@pytest.mark.parametrize(
    ("value", "kind", "si"),
    [("1 (m/s)^2/m", "acceleration", 1.0), ("1 m^(-2)*m^3", "length", 1.0),
     ("1 m/(s s)", "acceleration", 1.0), ("1 m ** 2 / m", "length", 1.0),
     ("1 m**+2/m", "length", 1.0), ("1 m³/m²", "length", 1.0), ("1 s⁻¹", "frequency", 1.0)],
)  # fmt: skip
def test_unit_expressions_that_are_read(value: str, kind: str, si: float) -> None:
    assert float(parse_quantity(value, kind)) == si


def test_a_relative_cache_home_is_ignored(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The XDG base directory spec: a relative $XDG_CACHE_HOME is invalid and ignored.
    Taken as it is, it left a folder 'cache/inertia-calc/' in whatever folder a command
    ran in (a repository of motor files, where git then shows it)."""
    work, home = tmp_path / "work", tmp_path / "home"
    work.mkdir()
    home.mkdir()
    monkeypatch.chdir(work)
    monkeypatch.setenv("XDG_CACHE_HOME", "cache")
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.setattr(units, "_memo", units._UnitMemo())
    assert float(parse_quantity("3 furlong", "length")) == pytest.approx(603.5, rel=1e-4)
    assert list(work.iterdir()) == []
    assert len(list((home / ".cache" / "inertia-calc").glob("units-*.json"))) == 1


@pytest.mark.parametrize(
    ("written", "shown"),
    [("90°", "90°"), ("90 °", "90°"), ("30 deg", "30 deg"), ("25 um", "25 um")],
)
def test_a_quantity_is_shown_as_written_the_degree_sign_unspaced(written: str, shown: str) -> None:
    """'orientation: 90°' was shown back as 'inclined at 90 °'."""
    kind = "length" if written.endswith("um") else "angle"
    assert str(parse_quantity(written, kind)) == shown


@pytest.mark.parametrize(
    ("unit", "shown"),
    [
        ("meter / second ** 2", "meter / second²"),  # pint's, of pint.Quantity(9.81, "m/s**2")
        ("kilogram * meter / second ** 2", "kilogram·meter / second²"),
        ("m s ^ -2", "m s⁻²"),
        ("m/s **2", "m/s²"),
        ("m/s^2", "m/s²"),
        ("m s^(-2)", "m s⁻²"),
    ],
)
def test_a_power_is_typeset_with_spaces_around_its_operator(unit: str, shown: str) -> None:
    """A power written with spaces around '**' or '^', as pint writes the unit of a
    quantity given to Motor.replace, was typeset in the datasheet as '9.81 meter /
    second··2' (each '*' a dot), and 'm s ^ -2' was left as it was."""
    assert units.pretty_unit(unit) == shown


@pytest.mark.parametrize(
    ("unit", "shown"),
    [("\u03bcm", "\u00b5m"), ("\u03bcg", "\u00b5g"), ("mm/\u03bcs", "mm/\u00b5s"),
     ("um", "\u00b5m"), ("\u00b5s", "\u00b5s")],
)  # fmt: skip
def test_micro_is_typeset_as_the_micro_sign_however_written(unit: str, shown: str) -> None:
    """A file's 'slider_mass: 1400000 \u03bcg' with the Greek letter mu (U+03BC) was shown
    so in the datasheet, beside the micro sign (U+00B5) of 'max_startup_time: 2000 us'
    and of the tool's own units (T [\u00b5s]) in the same table."""
    assert units.pretty_unit(unit) == shown


@pytest.mark.parametrize(
    ("value", "kind", "message"),
    [("1e307 (ym/Ym)^6 yHz", "frequency", "less than 1e-100 Hz"),  # 1e-312 Hz
     ("1 (ym/Ym)^7 m/s", "velocity", "less than 1e-100 m/s"),  # 1e-336 m/s: 0 in doubles
     ("1e-300 (Ym/ym)^6 m/s", "velocity", "more than 1e100 m/s")],
)  # fmt: skip
def test_a_unit_too_small_or_large_to_show_numbers_in_is_refused(
    value: str, kind: str, message: str
) -> None:
    """Results are shown in the unit written: in the first, 1 kHz was inf; the second
    was refused as 'out of range: must be positive', the unit having underflowed to 0."""
    with pytest.raises(ValueError, match=f"the unit '[^']+' is {re.escape(message)}, beyond"):
        parse_quantity(value, kind)


def test_a_pint_cache_file_cut_short_is_written_anew(tmp_path: Path) -> None:
    """A file of pint's definition cache cut short (a run stopped while pint wrote it, a
    full disk) made pint fail on every later run, which then did without the cache; the
    file stayed as it was. Now it is removed, and pint writes it whole again."""
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path)}
    build = [sys.executable, "-c", "from calc import units; units.registry()"]
    subprocess.run(build, check=True, env=env)
    pickles = sorted((tmp_path / "pint").glob("*.pickle"), key=lambda p: p.stat().st_size)
    assert pickles, "pint kept no cache"
    whole = {p: p.read_bytes() for p in pickles}
    biggest = pickles[-1]
    biggest.write_bytes(whole[biggest][:1000])  # as a run stopped while writing leaves it
    (tmp_path / "pint" / "nonsense.pickle").write_bytes(b"not pickled")
    other = tmp_path / "pint" / "of-another-pint.pickle"  # loads, but is not ours: kept
    other.write_bytes(pickle.dumps({"kept": True}))
    subprocess.run(build, check=True, env=env)
    # written whole once more: it loads, at its first length (the bytes may differ in
    # the order of a set's strings, which hash differently in each process)
    assert {p: p.stat().st_size for p in pickles} == {p: len(b) for p, b in whole.items()}
    assert pickle.loads(biggest.read_bytes()) is not None
    assert not (tmp_path / "pint" / "nonsense.pickle").exists()
    assert pickle.loads(other.read_bytes()) == {"kept": True}


def test_threads_asking_the_memo_at_once_each_get_their_answer(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A thread that put its unit in the memo while another wrote the memo to its file
    made the writer fail with 'dictionary changed size during iteration', a RuntimeError
    from Motor.replace or load_motor in a thread pool (the README's promise: any thread
    may call them). Here the writer is held mid-write, at an entry it reads, until the
    other thread has asked for its unit or one second has passed: the memo's lock makes
    it wait."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    memo = units._UnitMemo()
    assert memo.facts("um").kind == "length"
    failed: list[BaseException] = []

    def ask(unit: str) -> None:
        try:
            memo.facts(unit)
        except BaseException as exc:  # the test's own thread: told in its assertion
            failed.append(exc)

    other = threading.Thread(target=ask, args=("mm",))

    class HeldEntry:
        dimension, scale, asked = "[length]", 1.0, False

        @property
        def kind(self) -> str:
            if not self.asked:
                self.asked = True
                other.start()
                other.join(timeout=1.0)
            return "length"

    memo.entries["held"] = HeldEntry()  # type: ignore[assignment]
    memo.entries["after"] = memo.entries["um"]
    ask("nm")  # written to the file with the held entry
    other.join()
    assert failed == []
    assert {"um", "mm", "nm"} <= set(memo.entries)
    assert memo.facts("mm").kind == "length"


@pytest.mark.skipif(not hasattr(os, "fork"), reason="no fork on this system")
def test_a_process_forked_while_a_thread_holds_the_memo_asks_it_anew(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A datasheet batch forks its workers: one forked while another thread held the
    memo's lock would wait for ever at its first new unit (here: killed after 5 s)."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    memo = units._UnitMemo()
    monkeypatch.setattr(units, "_memo", memo)
    memo.facts("um")
    with memo._lock:  # as another thread's facts() holds it
        pid = os.fork()
        if pid == 0:  # pragma: no cover - the child, which coverage does not follow
            import signal

            signal.alarm(5)
            os._exit(0 if memo.facts("furlong").kind == "length" else 1)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
