"""The motor definition: pydantic models of a motor file, in SI units once validated.

Quantities are strings with units ('25 um'), checked for their dimension and converted
to SI floats (:class:`calc.units.Measured`, which remembers the unit written).  Friction
coefficients and kappa are plain numbers.  The physics is checked as the model is built:
the slider must press on the rod (F_c > 0) and the motor must hold and drive the slider
both ways (a0+ > 0 > a0-, ad+ > 0 > ad-, section 2.3 of the paper).
"""

from __future__ import annotations

import math
import numbers
import os
import re
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation, localcontext
from typing import Annotated, Any, Literal, Self

import numpy as np
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    GetCoreSchemaHandler,
    GetJsonSchemaHandler,
    PrivateAttr,
    model_validator,
)
from pydantic.json_schema import JsonSchemaValue
from pydantic_core import PydanticCustomError, core_schema

from calc.accelerations import (
    Accelerations,
    characteristic_accelerations,
    contact_force,
    incline,
)
from calc.errors import BIDI_CONTROLS, beyond_range, describe, shortened
from calc.modes import (
    SLIP_SLIP_KAPPA_INPUT,
    STICK_SLIP_KAPPA_INPUT,
    Interval,
    Mode,
    exact_number,
    nearest_taken,
    numbers_apart,
    on_its_side,
    real_number,
    rounded_onto,
    short_number,
)
from calc.units import (
    KINDS,
    Measured,
    OverflowingError,
    comment_needs_space,
    comment_slip,
    comment_unspaced,
    measured_of_kind,
    no_unit,
    number_meant,
    offered_units,
    parse_quantity,
    whole_written,
    within_a_turn,
)
from calc.yamlfile import ZERO_WIDTH, YamlDocument, yaml11_number

Direction = Literal["positive", "negative"]
DIRECTIONS: tuple[Direction, ...] = ("positive", "negative")
# a number in the digits 0-9 (a validator in Python reads \d as any digit, '２５'), then a
# unit, which starts with no digit, comma, point or underscore ('1,4 g', '25 000 nm' and
# '25_000 nm' are no number and unit); the look-ahead keeps '25' from reading as the
# number 2, unit '5'. The line breaks that end a block scalar ('stroke: >' on its own
# line) are spaces after the unit, as the loader reads them: '.' matches none of them, in
# an editor's (ECMA) regex as in Python's, so they follow it, a line break first: no two
# parts of the pattern can take the same spaces, which would make a long run of spaces
# before a stray letter quadratic to refuse. A number in another base ('0x1F um', '0o17um',
# '0b1 um') is no 0 followed by a unit 'x1F um'.
QUANTITY_PATTERN = (
    r"^(?!\s*[-+]?0(?:[xX][0-9a-fA-F_]|[oO][0-7_]|[bB][01_]))"
    r"\s*[-+]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][-+]?[0-9]+)?(?![0-9.]|[eE][-+]?[0-9])"
    r"\s*[^\s0-9.,_].*(\n\s*)?$"
)


def _fail(reason: str, field: str | None = None, **more: str) -> PydanticCustomError:
    context: dict[str, Any] = {"reason": reason, **more}
    if field is not None:
        context["field"] = field
    return PydanticCustomError("motor", "{reason}", context)


class Quantity:
    """Annotation for a quantity field: the kind it must be and its admissible range."""

    def __init__(
        self,
        kind: str,
        *,
        minimum: float | None = None,
        exclusive: bool = True,
        maximum: float | None = None,
        rule: str = "",
    ) -> None:
        self.kind = KINDS[kind]
        self.kind_name = kind
        self.minimum = minimum
        self.exclusive = exclusive
        self.maximum = maximum
        self.rule = rule

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        return core_schema.no_info_plain_validator_function(
            self.validate,
            serialization=core_schema.plain_serializer_function_ser_schema(str, when_used="json"),
        )

    def __get_pydantic_json_schema__(
        self, schema: core_schema.CoreSchema, handler: GetJsonSchemaHandler
    ) -> JsonSchemaValue:
        return {
            "type": "string",
            "pattern": QUANTITY_PATTERN,
            "description": f"{self.kind.noun.split(' ', 1)[1]} with a unit, e.g. "
            f"'{self.kind.example}'{'; ' + self.rule if self.rule else ''}",
            "examples": [self.kind.example],
        }

    def validate(self, value: object) -> Measured:
        if isinstance(value, Measured):  # of another kind or not finite: read as its text
            ok = measured_of_kind(value, self.kind_name)
            measured = value if ok else self._parse(str(value))
        else:
            measured = self._parse(value)
        low, high = self.minimum, self.maximum
        # a value beyond an inclusive bound by the rounding of its unit's scale is the
        # bound: '200 grad' is pi + 1 ulp, which is 180 deg
        for bound, beyond in ((high, 1.0), (None if self.exclusive else low, -1.0)):
            if bound is not None and 0 < beyond * (measured - bound) <= 4 * math.ulp(bound):
                measured = Measured(bound, measured.unit, measured.scale, measured.number)
        if low is not None and (measured < low or (self.exclusive and measured == low)):
            raise _fail(f"'{measured}' is out of range: {self.rule}{self._unit_hint(measured)}")
        if high is not None and measured > high:
            raise _fail(f"'{measured}' is out of range: {self.rule}{self._unit_hint(measured)}")
        return measured

    def _unit_hint(self, measured: Measured) -> str:
        """For an angle in radians beyond a bound of pi by less than the rounding of its
        last digit (3.1416 rad): the bound; for one that would fit in degrees: the likely
        slip."""
        if self.kind_name == "angle" and measured.scale == 1.0:
            sign = "-" if measured < 0 else ""
            if abs(abs(measured) - math.pi) <= _half_last_digit(measured.number):
                return (
                    f"; {measured.number} {measured.unit} is {sign}pi rounded, just beyond "
                    f"{sign}180 deg: write '{sign}180 deg'"
                )
            degrees = float(measured)
            if self.minimum is not None and self.minimum <= degrees * math.pi / 180 <= (
                self.maximum or 0
            ):
                return f"; did you mean '{measured.number} deg'?"
        return ""

    def _parse(self, value: object) -> Measured:
        try:
            return parse_quantity(value, self.kind_name)
        except OverflowingError as exc:  # 1e400 km: out of range like 1e300 km, if there is one
            bound = self.maximum if exc.sign > 0 else self.minimum
            raise _fail(
                f"'{value}' is out of range: {self.rule}" if bound is not None else str(exc)
            ) from None
        except ValueError as exc:
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                # the loader says it again with the number as the file writes it
                taken = self._units_in_range(value)
                beyond = self.rule if taken == [] else ""
                units = taken if taken and taken != offered_units(self.kind) else []
                reason = str(exc)
                if beyond or units:
                    number = value if isinstance(value, int) else float(value)
                    reason = no_unit(number, self.kind_name, beyond=beyond, units=units)
                raise _fail(
                    reason, no_unit=self.kind_name, beyond=beyond, units=" ".join(units)
                ) from None
            slip = comment_slip(value, self.kind_name) if isinstance(value, str) else None
            comment = "" if slip is None else slip + self._beyond(str(value))
            raise _fail(str(exc), comment=comment) from None  # said of a plain scalar only

    def _units_in_range(self, number: float) -> list[str] | None:
        """The units the message offers ``number``, given without a unit, in (see
        :func:`calc.units.offered_units`) in which it is in range: none for
        ``orientation: 200`` (200 rad and 200 deg), 'deg' alone for ``orientation: 30``
        (30 rad is beyond 180 deg); None where no reading is offered (401 digits, inf)."""
        try:
            amount = float(number)
        except OverflowError:  # 401 digits: told to write a number, no reading offered
            return None
        if not math.isfinite(amount):
            return None
        taken = []
        for unit in offered_units(self.kind):
            try:
                self.validate(parse_quantity(f"{amount!r} {unit}", self.kind_name))
            except (ValueError, PydanticCustomError):
                continue
            taken.append(unit)
        return taken

    def _beyond(self, value: str) -> str:
        """ ", though '-25 um' is out of range: RULE" where ``value`` is one with a comment
        but no space before its '#' ('-25 um#x_R') whose fix, the quantity before it, is
        out of range, so that the fix is not followed only to be refused next; else ''."""
        unspaced = comment_unspaced(value)
        if unspaced is None:
            return ""
        try:
            measured = parse_quantity(unspaced[0], self.kind_name)
        except ValueError:  # not the fix the message writes
            return ""
        try:
            self.validate(measured)
        except PydanticCustomError:
            return f", though '{unspaced[0]}' is out of range: {self.rule}"
        return ""


def _half_last_digit(number: str) -> float:
    """Half a unit of the last digit written: 5e-05 for '3.1416', 0.5 for '3'; 0 for
    text that is no decimal number."""
    try:
        exponent = Decimal(number).as_tuple().exponent
    except InvalidOperation:
        return 0.0
    return 0.5 * 10.0**exponent if isinstance(exponent, int) else 0.0


class Number:
    """Annotation for a plain number (no unit), e.g. a friction coefficient or kappa, or
    with ``integer`` a count such as the number of harmonics."""

    def __init__(
        self, noun: str, example: str, admissible: Interval, rule: str, *, integer: bool = False
    ) -> None:
        self.noun = noun
        self.example = example
        self.admissible = admissible
        self.rule = rule
        self.integer = integer

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        return core_schema.no_info_plain_validator_function(self.validate)

    def __get_pydantic_json_schema__(
        self, schema: core_schema.CoreSchema, handler: GetJsonSchemaHandler
    ) -> JsonSchemaValue:
        low = self.admissible.low
        bounds: dict[str, float] = (
            {"minimum": math.floor(low) + 1} if self.integer else {"exclusiveMinimum": low}
        )
        if math.isfinite(self.admissible.high):
            key = "maximum" if self.admissible.high_inclusive else "exclusiveMaximum"
            bounds[key] = self.admissible.high
        else:  # finite: JSON has no inf, but YAML's .inf and 1e400 are one to an editor too
            bounds["maximum"] = sys.float_info.max
        kind = "a whole number" if self.integer else "a plain number"
        return {
            "type": "integer" if self.integer else "number",
            "description": f"{self.noun}, {kind}; {self.rule}",
            "examples": [int(self.example) if self.integer else float(self.example)],
            **bounds,
            **({} if self.integer else {"not": NOT_A_NUMBER}),
        }

    def validate(self, value: object) -> float:
        if isinstance(value, Measured) and value.unit:  # another motor's quantity: a float
            value = str(value)  # refused as its text is, '0.16 m'
        value = _as_python_number(value)
        accepted = (int,) if self.integer else (int, float)
        if isinstance(value, bool) or not isinstance(value, accepted):
            kind = "a whole number" if self.integer else "a plain number"
            message = f"{self.noun} is {kind} such as {self.example}, not "
            if isinstance(value, float):  # where a whole number is asked for
                raise _number_fail(message + "the number {number}" + self._hint(value), repr(value))
            message += describe(value)
            comment = self._comment_hint(value)  # said of a plain scalar only (motorfile)
            raise _fail(message + self._hint(value), comment=message + comment if comment else "")
        shown = str(value) if isinstance(value, int) else exact_number(value)
        if isinstance(value, int) and abs(value) > 1e300:  # beyond a float
            huge = f"a number of {len(shown.lstrip('-'))} digits"
            bound = self.admissible.high if value > 0 else self.admissible.low
            if self.integer or math.isfinite(bound):  # beyond the bound, too
                raise _fail(f"{huge} is out of range: {self.rule}")
            raise _fail(f"{self.noun} must be a finite number such as {self.example}, not {huge}")
        if not math.isfinite(value):
            raise _number_fail(
                f"{self.noun} must be a finite number such as {self.example}, not {{number}}",
                str(value),
            )
        if not bool(self.admissible.contains(float(value))):
            template = f"{{number}} is out of range: {self.rule}"
            nearest = nearest_taken(float(value), lambda x: bool(self.admissible.contains(x)))
            if nearest is None or self.integer:
                raise _number_fail(template, shown)
            # where the file writes a number beyond the border, which its float is not
            rounded = f"{{number}} {rounded_onto(float(value), self.rule, nearest)}"
            raise _fail(
                template.replace("{number}", shown),
                number=template,
                rounded=rounded,
                nearest=exact_number(nearest),
            )
        return value if self.integer else float(value)

    def _hint(self, value: object) -> str:
        """What to write for ``value``, which is not a number of the kind asked for:
        '; write ...', or '' where there is nothing to tell."""
        if _quoted_number(value):
            return "; write it without quotes"
        if isinstance(value, float):  # 5.0, 1e1; not 1e300, of hundreds of digits
            number = whole_written(repr(value)) if value.is_integer() else None
            if number is None:
                return ""
            fix = f"; write {number}, without a decimal point or an exponent"
            return fix + self._beyond([number])
        if not isinstance(value, str):
            return ""
        older = yaml11_number(value)
        if older is not None:
            number = shortened(older[0])
            if number != older[0]:  # too long to quote: 1e400
                return f"; write it with an exponent ({older[1]})"
            return f"; write {number} ({older[1]}){self._beyond([number])}"
        return meant_fix(value, self._beyond, whole=self.integer)

    def _comment_hint(self, value: object) -> str:
        """For a number with a comment after it but no space before its '#' ('0.16#mu_d',
        which a plain YAML scalar reads as one piece of text): '; a comment needs ...';
        else ''."""
        unspaced = comment_unspaced(value) if isinstance(value, str) else None
        if unspaced is None or not YAML_NUMBER.fullmatch(unspaced[0]):
            return ""
        # harmonics: 5.0#x is told '5 #x', which is taken; 5.5#x has no fix
        number = whole_written(unspaced[0]) if self.integer else unspaced[0]
        if number is None:
            return ""
        fix = f"'{number} {unspaced[1]}'{self._beyond([number])}"
        return f"; {comment_needs_space(str(value))}: write {fix}"

    def _beyond(self, numbers: list[str]) -> str:
        """', though 10 is out of range: RULE' where every number a hint would have written
        is out of range, so that it is not followed only to be refused next."""
        return beyond_range(numbers, lambda x: bool(self.admissible.contains(x)), self.rule)


NOT_A_NUMBER: JsonSchemaValue = {
    "description": "not .nan: a number is at least 0 or below it, NaN neither",
    "type": "number",
    "minimum": 0,
    "exclusiveMaximum": 0,
}
"""What a plain number's JSON Schema refuses beside its bounds: YAML's .nan, which passes
every bound of a schema (each refuses a number that compares beyond it, and NaN compares
with none), as it passed the schema of kappa, a friction coefficient, a smoothness and an
amplitude ratio, which the loader refuses ('must be a finite number')."""


def _as_python_number(value: object) -> object:
    """A number of numpy's or of the standard library's other kinds (np.int64, np.float32,
    Decimal, Fraction), as given in Python (:meth:`Motor.replace`), as the int or float a
    motor file's YAML gives, so that it is checked as one; anything else as it is.

    >>> _as_python_number(np.int64(5)), _as_python_number(Decimal("0.16"))
    (5, 0.16)
    """
    if isinstance(value, np.bool_):
        return bool(value)  # a truth value, refused as the file's true is
    if isinstance(value, (bool, int, float)) or not isinstance(value, (numbers.Real, Decimal)):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    return real_number(value)  # a float: Decimal('snan') nan, Fraction(10**400) inf


def _number_fail(template: str, number: str) -> PydanticCustomError:
    """A problem that names a number: ``{number}`` in ``template``, which the loader fills
    in with the number as the file writes it (1e400 and 1e-400, where the float is inf
    and 0), else with ``number``."""
    return _fail(template.replace("{number}", shortened(number)), number=template)


# YAML 1.2's plain number in decimal, as motor files and plain-number options write one;
# text that reads as one was written in quotes.
YAML_NUMBER = re.compile(r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?")
# A percentage, where a fraction is asked for: 16 % is 0.16.
_PERCENT = re.compile(rf"\s*({YAML_NUMBER.pattern})\s*(?:%|percent)\s*")


def meant_fix(text: str, beyond: Callable[[list[str]], str], *, whole: bool = False) -> str:
    """'; write 0.16 (a decimal point, not a comma)' or '; write 0.99 for 99 %' for text
    meant as a number (:func:`calc.units.number_meant`, :func:`percent_meant`; with
    ``whole``, where a whole number is asked for, no percentage), followed by what
    ``beyond`` says of the numbers written (', though 1.5 is out of range: ...'); '' where
    no number is seen. A file's numbers and the options' are told alike.

    >>> meant_fix("0,16", lambda numbers: ""), meant_fix("150 %", lambda n: ", though ...")
    ('; write 0.16 (a decimal point, not a comma)', '; write 1.5 for 150 %, though ...')
    """
    meant = number_meant(text, whole=whole)
    if meant is not None:  # 0,16 and ２
        return f"; write {' or '.join(map(shortened, meant[0]))} ({meant[1]}){beyond(meant[0])}"
    fraction = None if whole else percent_meant(text)
    if fraction is not None:  # 16 %
        return f"; write {shortened(fraction)} for {shortened(text.strip())}{beyond([fraction])}"
    return ""


def percent_meant(text: str) -> str | None:
    """The fraction a percentage means ('0.16' for '16 %'), every digit kept; None for
    text that is no percentage, or one far beyond any fraction asked for (1e999999 %).

    >>> percent_meant("16 %"), percent_meant("17.6percent"), percent_meant("0.16")
    ('0.16', '0.176', None)
    """
    percent = _PERCENT.fullmatch(text)
    if percent is None:
        return None
    percentage = Decimal(percent[1])
    if abs(percentage.adjusted()) > 30:
        return None
    with localcontext() as context:
        context.prec = len(percent[1]) + 2  # exact: only the exponent changes
        fraction = percentage.scaleb(-2).normalize()
    return f"{fraction:f}"


def _quoted_number(value: object) -> bool:
    """Whether ``value`` is text that YAML would have read as a number without quotes:
    '0.16' where 0.16 was meant (not 'inf', 'nan' or '1_0', which are text either way)."""
    return isinstance(value, str) and YAML_NUMBER.fullmatch(value) is not None


POSITIVE = Interval(0.0, math.inf, high_inclusive=False)

# Upper bounds far above any inertia motor, below which no result overflows.
MAX_MASS, MAX_LENGTH, MAX_FORCE, MAX_GRAVITY = 1e3, 1.0, 1e6, 1e6  # kg, m, N, m/s^2
# mu_0 F_c / m_S at most: with kappa <= 1e12, a_R stays below 1e24 m/s^2
MAX_SPECIFIC_FRICTION = 1e12  # m/s^2
# mu_d F_c / m_S at least: with kappa > 1e-12 no product of accelerations underflows (at
# 1e-300 the step of continuous slip-slip was 0/0) and no period overflows
MIN_SPECIFIC_FRICTION = 1e-6  # m/s^2
# mu_0 / mu_d at most (real contacts: 1 to about 2): with kappa <= 1e12, continuous
# slip-slip then starts up in at most ~2e14 periods, still exact to the period; at
# mu_0 / mu_d = 1e12 p_q no longer fitted an int64 and came out negative
MAX_FRICTION_RATIO = 100.0

Mass = Annotated[
    Measured,
    Quantity(
        "mass", minimum=0.0, maximum=MAX_MASS, rule="a mass must be positive, at most 1000 kg"
    ),
]
# Below a picometre no inertia motor moves, and at a subnormal stroke (5e-324 m) the
# formulas divide by zero.
MIN_LENGTH = 1e-12  # m
LENGTH_RULE = "must be at least 1 pm (1e-12 m), at most 1 m"  # in the file and --amplitude
Length = Annotated[
    Measured,
    Quantity(
        "length", minimum=MIN_LENGTH, exclusive=False, maximum=MAX_LENGTH, rule=LENGTH_RULE
    ),
]  # fmt: skip
Velocity = Annotated[Measured, Quantity("velocity", minimum=0.0, rule="must be positive")]
Time = Annotated[Measured, Quantity("time", minimum=0.0, rule="must be positive")]
Frequency = Annotated[Measured, Quantity("frequency", minimum=0.0, rule="must be positive")]
Acceleration = Annotated[Measured, Quantity("acceleration", minimum=0.0, rule="must be positive")]
AdditionalForce = Annotated[
    Measured,
    Quantity(
        "force", minimum=0.0, exclusive=False, maximum=MAX_FORCE,
        rule="F_M must not be negative (0 N only for a slider resting on the rod), at most 1 MN",
    ),
]  # fmt: skip
Gravity = Annotated[
    Measured,
    Quantity(
        "acceleration",
        minimum=0.0,
        exclusive=False,
        maximum=MAX_GRAVITY,
        rule="g must not be negative, at most 1e6 m/s^2",
    ),
]
Orientation = Annotated[
    Measured,
    Quantity(
        "angle", minimum=-math.pi, exclusive=False, maximum=math.pi,
        rule="the rod angle gamma lies within -180 deg .. 180 deg",
    ),
]  # fmt: skip
Coefficient = Annotated[
    float, Number("a friction coefficient", "0.16", POSITIVE, "must be positive")
]
StickSlipKappa = Annotated[
    float,
    Number(
        "kappa",
        "1.0",
        STICK_SLIP_KAPPA_INPUT,
        f"stick-slip modes need {STICK_SLIP_KAPPA_INPUT.describe()}",
    ),
]
SlipSlipKappa = Annotated[
    float,
    Number(
        "kappa",
        "2.0",
        SLIP_SLIP_KAPPA_INPUT,
        f"slip-slip modes need {SLIP_SLIP_KAPPA_INPUT.describe()}",
    ),
]
Smoothness = Annotated[float, Number("a smoothness", "1.0", POSITIVE, "must be positive")]
# The most harmonics of a Fourier signal (100 take about 2 s and 80 MB to simulate; the
# cost grows faster than their number), and the largest two-sine amplitude ratio (far
# beyond, A_1 is lost in the rounding of A_2).
MAX_HARMONICS, MAX_RATIO = 100, 1e6
HARMONICS_RULE = f"the Fourier series needs at least 1 harmonic, and at most {MAX_HARMONICS}"
Harmonics = Annotated[
    int,
    Number(
        "the number of harmonics",
        "5",
        Interval(0.0, MAX_HARMONICS, high_inclusive=True),
        HARMONICS_RULE,
        integer=True,
    ),
]
_RATIO_RULE = "must be positive, at most 1e6"


def ratio_broken(ratio: float) -> str | None:
    """The rule that an amplitude ratio A_2/A_1 breaks, for a message; None where
    0 < ratio <= MAX_RATIO."""
    return None if 0.0 < ratio <= MAX_RATIO else _RATIO_RULE


AmplitudeRatio = Annotated[
    float,
    Number(
        "the amplitude ratio A_2/A_1",
        "0.5",
        Interval(0.0, MAX_RATIO, high_inclusive=True),
        _RATIO_RULE,
    ),
]
# Whole turns are taken off as the phase is read, exactly: 1e20 deg is -80 deg.
Phase = Annotated[Measured, Quantity("angle"), AfterValidator(within_a_turn)]
# What the simulator resolves of a two-sine fundamental (at 1e100 Hz it ran out of memory).
MIN_SIGNAL_FREQUENCY, MAX_SIGNAL_FREQUENCY = 1e-6, 1e9  # Hz
SIGNAL_FREQUENCY_RULE = (
    f"the two-sine signal is simulated from {short_number(MIN_SIGNAL_FREQUENCY)} Hz to "
    f"{short_number(MAX_SIGNAL_FREQUENCY)} Hz"
)  # in the file and for --frequency (calc.study.signal_spec)
SignalFrequency = Annotated[
    Measured,
    Quantity(
        "frequency", minimum=MIN_SIGNAL_FREQUENCY, exclusive=False, maximum=MAX_SIGNAL_FREQUENCY,
        rule=SIGNAL_FREQUENCY_RULE,
    ),
]  # fmt: skip


@dataclass(frozen=True)
class Source:
    """Where a motor came from: the name messages give the file, its hash, its positions."""

    file: str
    sha256: str
    document: YamlDocument


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Friction(_Model):
    """Coulomb friction between rod and slider."""

    dynamic: Coefficient = Field(
        description="Coefficient of sliding friction mu_d.", examples=[0.16]
    )
    static: Coefficient = Field(
        description="Coefficient of static friction, mu_d <= mu_0 <= 100 mu_d.", examples=[0.176]
    )

    @model_validator(mode="after")
    def _stiction_not_below_sliding(self) -> Friction:
        # with the digits that tell them apart: not 'mu_0 = 0.16 is below mu_d = 0.16'
        static, dynamic = exact_number(self.static), exact_number(self.dynamic)
        if self.static < self.dynamic:
            raise _fail(
                f"mu_0 = {static} is below mu_d = {dynamic}; static friction "
                f"is at least the sliding friction (mu_0 >= mu_d)",
                field="static",
            )
        # by the ratio the message writes: not refused as "100 times" where the product rounds
        quotient = self.static / self.dynamic  # inf beyond 1.8e308 (mu_d = 1e-310)
        if quotient > MAX_FRICTION_RATIO and not _within_ratio_as_written(static, dynamic):
            ratio = (
                on_its_side(quotient, MAX_FRICTION_RATIO, digits=3)
                if math.isfinite(quotient)
                else "more than 1e308"
            )
            raise _fail(
                f"mu_0 = {static} is {ratio} times mu_d = "
                f"{dynamic}; this tool takes static friction of at most "
                f"{short_number(MAX_FRICTION_RATIO)} times the sliding friction (real "
                "contacts: 1 to about 2), beyond which start-up times lose their digits",
                field="static",
            )
        return self


def _within_ratio_as_written(static: str, dynamic: str) -> bool:
    """Whether mu_0 <= 100 mu_d as the numbers are written (their shortest decimals), where
    the quotient of the floats may round above: 36.21 and 0.3621, 100 times in decimal,
    make 100.00000000000001 in double precision, which refused 15 % of the mu_d of four
    decimals with mu_0 = 100 mu_d, a limit the README and the schema say is taken."""
    with localcontext() as context:
        context.prec = 60  # 2 x 17 digits and more: the product is exact
        return Decimal(static) <= Decimal(MAX_FRICTION_RATIO) * Decimal(dynamic)


SignalType = Literal["ideal", "pullback", "fourier", "two-sine"]
SIGNAL_TYPES: tuple[SignalType, ...] = ("ideal", "pullback", "fourier", "two-sine")
# The keys each type of drive signal takes, and those it needs.
SIGNAL_KEYS: dict[str, tuple[str, ...]] = {
    "ideal": (),
    "pullback": ("pullback_time",),
    "fourier": ("harmonics",),
    "two-sine": ("ratio", "phase", "frequency", "amplitude"),
}
SIGNAL_NEEDS: dict[str, tuple[str, ...]] = {
    "pullback": ("pullback_time",),
    "fourier": ("harmonics",),
}


def _signal_keys_schema(schema: dict[str, Any]) -> None:
    """The JSON Schema of the keys each type of signal takes and needs, as
    :meth:`Signal._keys_of_the_type` checks them: a key of another type is null (written
    with nothing, it is not set), and a key the type needs is written and not null."""
    keys = [key for keys in SIGNAL_KEYS.values() for key in keys]
    schema["allOf"] = []
    for kind, own in SIGNAL_KEYS.items():
        needs = SIGNAL_NEEDS.get(kind, ())
        then: dict[str, Any] = {
            "properties": {
                **{key: {"type": "null"} for key in keys if key not in own},
                **{key: {"not": {"type": "null"}} for key in needs},
            }
        }
        if needs:
            then["required"] = list(needs)
        schema["allOf"].append(
            {"if": {"properties": {"type": {"const": kind}}, "required": ["type"]}, "then": then}
        )


class Signal(_Model):
    """The drive signal `inertia simulate` uses: the mode's ideal signal or a real one."""

    model_config = ConfigDict(json_schema_extra=_signal_keys_schema)

    type: SignalType = Field(
        description="ideal (section 4 of the paper), pullback (the same with a finite "
        "pull-back), fourier (its Fourier series) or two-sine.",
        examples=["fourier"],
    )
    harmonics: Harmonics | None = Field(
        None, description=f"fourier: the number of harmonics N, 1 to {MAX_HARMONICS}.", examples=[5]
    )
    pullback_time: Time | None = Field(
        None, description="pullback: the duration of the pull-back.", examples=["20 us"]
    )
    ratio: AmplitudeRatio | None = Field(
        None,
        description="two-sine: A_2/A_1, above 0 and at most 1e6 (default 0.5).",
        examples=[0.5],
    )
    phase: Phase | None = Field(
        None,
        description="two-sine: the phase phi of the second harmonic (default 180 deg).",
        examples=["180 deg"],
    )
    frequency: SignalFrequency | None = Field(
        None,
        description="two-sine: the fundamental frequency (default: the mode's 1/T).",
        examples=["2 kHz"],
    )
    amplitude: Length | None = Field(
        None,
        description="two-sine: A_1 (default: the largest that fits the stroke).",
        examples=["10 um"],
    )

    @model_validator(mode="after")
    def _keys_of_the_type(self) -> Signal:
        for key in Signal.model_fields:
            if (
                key != "type"
                and getattr(self, key) is not None
                and key not in SIGNAL_KEYS[self.type]
            ):
                owner = next(t for t, keys in SIGNAL_KEYS.items() if key in keys)
                raise _fail(f"applies to the {owner} signal, not to {self.type}", field=key)
        for key in SIGNAL_NEEDS.get(self.type, ()):
            if getattr(self, key) is None:
                example = Signal.model_fields[key].examples or [""]
                raise _fail(
                    f"the {self.type} signal needs {key}; add e.g. '{key}: {example[0]}'",
                    field="type",
                )
        return self


class Drive(_Model):
    """Operating points: the rod acceleration factor kappa = a_R / a_0^+ of each family."""

    stick_slip_kappa: StickSlipKappa = Field(
        1.0, description="kappa of the stick-slip modes, 1e-12 < kappa <= 1."
    )
    slip_slip_kappa: SlipSlipKappa = Field(
        2.0, description="kappa of the slip-slip modes, 1 < kappa <= 1e12."
    )
    signal: Signal | None = Field(
        None, description="The drive signal of `inertia simulate`; default: ideal."
    )

    def kappa(self, mode: Mode) -> float:
        """The operating point of ``mode``."""
        return self.slip_slip_kappa if mode.slip_slip else self.stick_slip_kappa


class Actuator(_Model):
    """Limits of the actuator, reported against the operating points."""

    max_frequency: Frequency | None = Field(None, description="Highest drive frequency.")
    max_acceleration: Acceleration | None = Field(
        None,
        description="Highest rod acceleration a_R in the acceleration phase.",
        examples=["3000 m/s^2"],  # an actuator's, not the acceleration's '9.81 m/s^2'
    )


class Requirements(_Model):
    """What the motor must achieve; checked by `inertia check`."""

    min_velocity: Velocity | None = Field(None, description="Lowest steady-state velocity.")
    max_startup_time: Time | None = Field(None, description="Longest start-up time T p_q.")
    min_smoothness: Smoothness | None = Field(None, description="Lowest smoothness.")
    max_frequency: Frequency | None = Field(None, description="Highest drive frequency.")
    min_step: Length | None = Field(
        None, description="Smallest step per period.", examples=["10 um"]
    )
    max_step: Length | None = Field(
        None, description="Largest step per period.", examples=["60 um"]
    )
    mode: Mode | None = Field(
        None, description="The mode that must meet them; default: any one mode."
    )
    direction: Literal["positive", "negative", "both"] = Field(
        "positive", description="Direction(s) of travel that must meet them."
    )

    @model_validator(mode="after")
    def _step_bounds_in_order(self) -> Requirements:
        if (
            self.min_step is not None
            and self.max_step is not None
            and self.min_step > self.max_step
        ):
            raise _fail(
                f"min_step '{self.min_step}' exceeds max_step '{self.max_step}', so that no step "
                "meets both; make max_step at least min_step (or swap them)",
                field="max_step",
            )
        return self


def _defaults_if_empty(value: object) -> object:
    """A section written with nothing under it (``drive:``) holds its defaults, as an
    empty ``actuator:`` or ``requirements:`` holds none."""
    return {} if value is None else value


_NOT_IN_NAMES = r"\x00-\x1f\x7f-\x9f\u2028\u2029" + BIDI_CONTROLS
UNSEEN = "".join(f"\\u{ord(char):04x}" for char in ZERO_WIDTH + "\u00ad\u200c\u200d")
"""The characters that are not blank but cannot be seen on their own, as escapes of a
character class: those that cannot be seen at all (:data:`calc.yamlfile.ZERO_WIDTH`), a
soft hyphen and the joiners. A name of them alone printed blank."""
Name = Annotated[
    str,
    Field(
        min_length=1,
        max_length=200,
        # one line of printable text, not blank: no control characters (C0, DEL, NEL),
        # no Unicode line or paragraph separator and no bidirectional embedding, override
        # or isolate (which would reorder what is printed after the name) anywhere,
        # something not blank and to be seen once
        pattern=rf"^[^{_NOT_IN_NAMES}]*[^\s{_NOT_IN_NAMES}{UNSEEN}][^{_NOT_IN_NAMES}]*$",
    ),
]


CHANGED_IN_PYTHON = "its value was changed in Python (Motor.replace)"
"""What a problem about a field :meth:`Motor.replace` changed says, in place of the line
of the file, which holds another value."""


class Motor(_Model):
    """An inertia motor of the fixed-actuator type (table 1 of the paper), in SI units."""

    name: Name = Field(
        description="Name of the motor, shown on its datasheet.", examples=["My motor"]
    )
    description: str | None = Field(None, max_length=2000, description="Free text.")
    rod_mass: Mass = Field(
        description="Rod mass m_R (does not enter the ideal modes).", examples=["2.6 g"]
    )
    slider_mass: Mass = Field(description="Slider mass m_S.", examples=["1.4 g"])
    stroke: Length = Field(description="Maximum rod displacement x_R,max.", examples=["25 um"])
    contact_force: AdditionalForce = Field(
        description="Additional contact force F_M pressing the slider on the rod.",
        examples=["1 N"],
    )
    friction: Friction
    orientation: Orientation = Field(
        Measured(0.0, "deg", math.pi / 180, "0"),
        description="Angle of rod orientation gamma; 0 deg is horizontal.",
    )
    gravity: Gravity = Field(
        Measured(9.81, "m/s^2", 1.0, "9.81"), description="Gravitational acceleration g."
    )
    drive: Annotated[
        Drive, BeforeValidator(_defaults_if_empty, json_schema_input_type=Drive | None)
    ] = Field(
        default_factory=Drive,
        description="Operating points (optional): kappa of each family of modes, and the "
        "drive signal of `inertia simulate`.",
    )
    actuator: Actuator | None = Field(
        None,
        description="Limits of the actuator (optional), which the operating points are reported "
        "against.",
    )
    requirements: Requirements | None = Field(
        None, description="What the motor must achieve (optional); checked by `inertia check`."
    )
    _source: Source | None = PrivateAttr(None)
    _varied: tuple[str, ...] = PrivateAttr(())
    _read: dict[str, Any] = PrivateAttr(default_factory=dict)
    """The values the fields of :attr:`varied` had as the motor was read or built."""

    def model_copy(self, *, update: Mapping[str, Any] | None = None, deep: bool = False) -> Self:
        """A copy; with ``update``, the validated one of :meth:`replace` (pydantic's own
        takes the new values as they are: a stroke of 'abc' or of -1)."""
        if update:
            return self.replace(**update)  # type: ignore[return-value]
        return super().model_copy(deep=deep)

    @property
    def source(self) -> Source | None:
        """The file the motor was read from (set by the loader), or None."""
        return self._source

    @property
    def varied(self) -> tuple[str, ...]:
        """The fields :meth:`replace` changed since the motor was read or built, in the
        order given: ``("gravity",)``. A field whose value is the one read again, given
        again or changed back, in any unit ('0.025 mm' for '25 um': the same SI value,
        exactly), is none."""
        return self._varied

    @property
    def actuator_limits(self) -> tuple[Measured | None, Measured | None]:
        """The actuator's highest drive frequency [Hz] and rod acceleration [m/s^2], with
        the units they are written in; each None where the file states none."""
        if self.actuator is None:
            return None, None
        return self.actuator.max_frequency, self.actuator.max_acceleration

    @property
    def normal_force(self) -> float:
        """Normal contact force F_C = F_M - m_S g cos(gamma) [N]."""
        return float(
            contact_force(self.contact_force, self.slider_mass, self.gravity, self.orientation)
        )

    def accelerations(self, direction: Direction = "positive") -> Accelerations:
        """a0+, a0-, ad+, ad- [m/s^2] for travel in ``direction``.

        The negative direction is the mirror image of the positive one: gamma -> -gamma,
        so every formula of the paper applies unchanged in the mirrored frame.
        """
        gamma = self.orientation if direction == "positive" else -self.orientation
        return characteristic_accelerations(
            self.slider_mass, self.normal_force, self.friction.static, self.friction.dynamic,
            self.gravity, gamma,
        )  # fmt: skip

    @property
    def symmetric(self) -> bool:
        """True where travel in the negative direction mirrors the positive one: g
        sin(gamma) is zero (exactly at 0 and 180 deg: :func:`calc.accelerations.incline`),
        or too small to tell the accelerations of the two directions apart."""
        pairs = zip(self.accelerations("positive"), self.accelerations("negative"), strict=True)
        return all(math.isclose(p, n, rel_tol=1e-12, abs_tol=0.0) for p, n in pairs)

    def replace(self, **changes: Any) -> Motor:
        """A validated copy with some fields changed (quantities as text, Measured or a
        pint Quantity, which is read as its text: '50 micrometer', as is a Measured of
        another kind or not finite); plain numbers as int,
        float, a numpy number, Decimal or Fraction; :class:`~calc.errors.InputError` for a
        change that is not valid.

        The copy keeps the source of the original: it describes the same file, and
        :attr:`varied` names the fields changed since (a datasheet's provenance says
        them). A field neither changed nor given to the original keeps its default as
        one (the datasheet marks it so).
        """
        from calc.motorfile import validated_variant

        given = {name: getattr(self, name) for name in self.model_fields_set}
        copy = validated_variant({**given, **changes})
        copy._source = self._source
        read = {**{name: getattr(self, name) for name in changes}, **self._read}
        names = dict.fromkeys((*self._varied, *changes))
        copy._varied = tuple(name for name in names if getattr(copy, name) != read[name])
        copy._read = {name: read[name] for name in copy._varied}
        return copy

    def varies(self, field: str) -> bool:
        """Whether the value at ``field`` ('stroke', 'drive.signal.pullback_time') is not
        the one read or built: :meth:`replace` changed it, so that the file's place of
        it, if any, holds another value (or none)."""
        head, *rest = field.split(".")
        if head not in self._read:
            return False
        read, value = self._read[head], getattr(self, head)
        for part in rest:
            read, value = getattr(read, part, None), getattr(value, part, None)
        return bool(read != value)

    @model_validator(mode="after")
    def _physically_possible(self) -> Motor:
        sin, cos = (float(x) for x in incline(self.orientation))
        weight = self.slider_mass * self.gravity * cos
        pressed = float(self.contact_force)
        rounding = 1e-12 * max(abs(weight), pressed, self.slider_mass * self.gravity)
        if abs(self.normal_force) <= rounding:  # F_c = 0 but for rounding, of either sign
            balanced = 0.0 if abs(weight) <= rounding else weight  # a weight of rounding
            raise _fail(
                f"the slider does not press on the rod: F_M = {pressed:.6g} N balances "
                f"m_S g cos(gamma) = {short_number(balanced)} N, so F_c = 0; F_M must be larger",
                field="contact_force",
            )
        if self.normal_force <= 0.0:
            least = numbers_apart(pressed, weight)[1]
            raise _fail(
                f"the slider lifts off the rod: F_c = F_M - m_S g cos(gamma) = "
                f"{short_number(self.normal_force, 4)} N; F_M must exceed {least} N",
                field="contact_force",
            )
        along = self.gravity * sin
        hold = self.friction.static * self.normal_force / self.slider_mass
        drive = self.friction.dynamic * self.normal_force / self.slider_mass
        where = "orientation"
        up, down = ("positive", "negative") if along > 0 else ("negative", "positive")
        if hold > MAX_SPECIFIC_FRICTION:
            raise _fail(
                f"mu_0 F_c / m_S = {short_number(hold, 4)} m/s^2 is beyond the accelerations "
                f"this tool computes with (at most {short_number(MAX_SPECIFIC_FRICTION)} "
                "m/s^2); check the units of contact_force and slider_mass",
                field="contact_force",
            )
        if drive < MIN_SPECIFIC_FRICTION:
            raise _fail(
                f"mu_d F_c / m_S = {short_number(drive, 4)} m/s^2 is below the accelerations "
                f"this tool computes with (at least {short_number(MIN_SPECIFIC_FRICTION)} "
                "m/s^2); check contact_force, slider_mass and friction.dynamic",
                field="contact_force",
            )
        if hold <= abs(along):
            held, pull = numbers_apart(hold, abs(along))
            raise _fail(
                f"stiction cannot hold the slider: mu_0 F_c / m_S = {held} m/s^2 does not "
                f"exceed the gravity along the rod, |g sin(gamma)| = {pull} m/s^2, so "
                f"it slides off in the {down} direction; raise F_M or mu_0, or tilt the rod less",
                field=where,
            )
        if drive <= abs(along):
            driven, pull = numbers_apart(drive, abs(along))
            raise _fail(
                f"sliding friction cannot drive the slider in the {up} direction, nor hold it "
                f"back in the {down} one: mu_d F_c / m_S = {driven} m/s^2 does not exceed "
                f"|g sin(gamma)| = {pull} m/s^2 (a_d+ and a_d- have the same sign); raise F_M "
                f"or mu_d, or tilt the rod less",
                field=where,
            )
        return self

    @model_validator(mode="after")
    def _signal_fits_the_stroke(self) -> Motor:
        """A two-sine signal with its own A_1 must fit the stroke, whatever the mode."""
        signal = self.drive.signal
        if signal is not None and signal.type == "two-sine" and signal.amplitude is not None:
            from calc.signals import two_sine_misfit

            misfit = two_sine_misfit(
                float(self.stroke), float(signal.amplitude), signal.ratio, signal.phase
            )
            if misfit is not None:
                raise _fail(misfit, field="drive.signal.amplitude")
        return self


def check_motor(motor: object) -> Motor:
    """``motor`` itself where it is a :class:`Motor`; a TypeError that says how to get
    one otherwise (a path or a file's text for ``motor`` would fail at its first
    attribute read, an AttributeError that names neither)."""
    if isinstance(motor, Motor):
        return motor
    if isinstance(motor, (str, os.PathLike)):
        hint = f"read the file with calc.load_motor({shortened(repr(str(motor)))})"
        if isinstance(motor, str) and "\n" in motor:
            hint = "read a motor file's YAML text with calc.parse_motor(text)"
    elif isinstance(motor, Mapping):
        hint = (
            "read a motor file's YAML text with calc.parse_motor(text), or vary a motor's "
            "fields with Motor.replace(...)"
        )
    else:
        hint = "such as calc.load_motor('motors/x.yaml') gives"
    raise TypeError(f"motor: expected a calc.Motor, not {given_instead(motor)}; {hint}")


def given_instead(value: object) -> str:
    """'the str ...', 'a dict', 'None': what was given instead of the object a function
    takes (a Motor, a SignalSpec), for its TypeError."""
    if value is None:
        return "None"
    if isinstance(value, str):
        return f"the str {shortened(repr(value))}"
    if isinstance(value, os.PathLike):
        return f"the path {shortened(repr(str(value)))}"
    name = type(value).__name__
    return f"{'an' if name[:1].lower() in 'aeiou' else 'a'} {name}"
