"""`inertia modes` and `inertia sweep`: the table-2 indicators from the command line."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from decimal import Decimal, localcontext
from enum import StrEnum
from fractions import Fraction
from itertools import pairwise
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from calc.cli.app import app, choice, emit, print_json
from calc.errors import InputError, beyond_range, describe, shortened

if TYPE_CHECKING:
    from calc.units import Measured


class DirectionChoice(StrEnum):
    positive = "positive"
    negative = "negative"


class CriterionChoice(StrEnum):
    paper = "paper"
    exact = "exact"


class RankChoice(StrEnum):
    velocity = "velocity"
    startup = "startup"
    smoothness = "smoothness"


class ModesFormat(StrEnum):
    table = "table"
    json = "json"
    csv = "csv"
    markdown = "markdown"


class SweepFormat(StrEnum):
    json = "json"
    csv = "csv"


class Spacing(StrEnum):
    linear = "linear"
    log = "log"


_NOT_FINITE = re.compile(r"[-+]?(?:inf|infinity|nan)", re.IGNORECASE)


Broken = Callable[[float], str | None]
"""The rule an option's number breaks, for a message; None where it is in range."""


def plain_number(text: str, broken: Broken | None = None, example: str = "0.99") -> float:
    """An option's plain number ('0.99', '2e3'), read as a motor file reads one: ``1_0``
    and digits other than 0-9 are refused, where Python's float takes them; a number
    that double precision cannot hold is refused, rather than taken as the 0 or inf it
    rounds to ('1e-1000'). inf and nan are read, to be refused by the option's range.
    A refusal that tells the number meant (0,99: write 0.99) tells too where that is
    beyond the option's range, as ``broken`` has it; ``example`` is a number the option
    takes, for the message.

    Examples
    --------
    >>> plain_number("0.99"), plain_number(" 2e3 "), plain_number("-inf")
    (0.99, 2000.0, -inf)
    """
    if isinstance(text, float):  # typer converts a default, and may convert again
        return text
    from calc.motor import YAML_NUMBER

    written = text.strip()
    if _NOT_FINITE.fullmatch(written):
        return float(written)
    if not YAML_NUMBER.fullmatch(written):
        joined = written.replace("_", "")
        if "_" in written and YAML_NUMBER.fullmatch(joined):
            raise typer.BadParameter(
                f"{describe(text)} is not a number; write {shortened(joined)} (a number has no "
                f"underscores){_beyond([joined], broken)}"
            )
        from calc.motor import meant_fix

        fix = meant_fix(written, lambda numbers: _beyond(numbers, broken))  # as a file's
        raise typer.BadParameter(
            f"expected a number in decimal, such as {example}, not {describe(text)}{fix}"
        )
    value = float(written)
    if math.isinf(value):
        raise typer.BadParameter(f"{describe(text)} is too large to compute with (it is inf)")
    if value == 0.0 and Decimal(written) != 0:
        raise typer.BadParameter(f"{describe(text)} is too small to compute with (it is 0)")
    if broken is not None:
        _refuse_rounded_out(written, value, broken)
    return value


def _refuse_rounded_out(written: str, value: float, broken: Broken) -> None:
    """Raise where ``written`` is beyond a border of the range that its float, rounded onto
    the border, is not (1.00000000000000001 is 1, no kappa > 1): said so, with the nearest
    number taken, not as '1 is out of range'."""
    rule = broken(value)
    if rule is None:
        return
    from calc.modes import nearest_taken, rounded_onto, rounded_out

    nearest = nearest_taken(value, lambda x: broken(x) is None)
    if nearest is not None and rounded_out(written, value, nearest):
        raise typer.BadParameter(f"{shortened(written)} {rounded_onto(value, rule, nearest)}")


def _beyond(numbers: list[str], broken: Broken | None) -> str:
    """', though 5 is out of range: RULE' where a hint would write only ``numbers`` that
    ``broken`` refuses; else ''."""
    if broken is None:
        return ""
    rules = [rule for rule in (broken(float(number)) for number in numbers) if rule is not None]
    return beyond_range(numbers, lambda x: broken(x) is None, rules[0]) if rules else ""


def number_within(broken: Broken, example: str) -> Callable[[str], float]:
    """The parser of a plain-number option whose range ``broken`` tells, and which takes
    ``example``."""

    def parse(text: str) -> float:
        return plain_number(text, broken, example)

    return parse


_WHOLE_NUMBER = re.compile(r"[-+]?[0-9]+")


def whole_number_within(broken: Broken, example: str) -> Callable[[str], int]:
    """The parser of a whole-number option whose range ``broken`` tells, and which takes
    ``example``."""

    def parse(text: str) -> int:
        return whole_number(text, broken, example)

    return parse


def whole_number(text: str, broken: Broken | None = None, example: str = "200") -> int:
    """An option's whole number ('200'), read as a motor file reads one: ``1_0``, ``2.0``
    and digits other than 0-9 are refused with the number to write, where Python's int
    and typer take them (as 10 and 2); that number, where ``broken`` refuses it, with
    the rule it breaks; ``example`` is a number the option takes, for the message.

    Examples
    --------
    >>> whole_number("200"), whole_number(" +3 ")
    (200, 3)
    """
    if isinstance(text, int):  # typer converts a default, and may convert again
        return text
    written = text.strip()
    if _WHOLE_NUMBER.fullmatch(written):
        try:
            return int(written)
        except ValueError:  # int() refuses more than 4300 digits
            raise typer.BadParameter(
                "a whole number of thousands of digits is out of range"
            ) from None
    meant = whole_number_meant(written, broken)
    raise typer.BadParameter(
        f"expected a whole number in decimal, such as {example}, not {describe(text)}"
        + (_beyond_as_written(written, broken) if meant is None else f"; write {meant}")
    )


def _beyond_as_written(written: str, broken: Broken | None) -> str:
    """', and 1e20 is out of range: RULE' for a whole number of 20 digits or more written
    with an exponent, which no hint writes out, where ``broken`` refuses it; else ''."""
    from calc.motor import YAML_NUMBER

    if broken is None or not YAML_NUMBER.fullmatch(written):
        return ""
    value = Decimal(written)
    if not value.is_finite() or value != value.to_integral_value():
        return ""
    rule = broken(float(value))
    return "" if rule is None else f", and {shortened(written)} is out of range: {rule}"


def whole_number_meant(written: str, broken: Broken | None = None) -> str | None:
    """The whole number that ``written`` (no whole number in decimal) means, if any, and
    the rule it breaks where ``broken`` refuses it: '4_0' -> '40 (a number has no
    underscores)', '2.0' -> '2', '1e3' -> '1000'."""
    from calc.motor import YAML_NUMBER
    from calc.units import number_meant, whole_written

    joined = written.replace("_", "")
    if "_" in written and _WHOLE_NUMBER.fullmatch(joined):
        number = str(Decimal(joined))
        return f"{shortened(number)} (a number has no underscores){_beyond([number], broken)}"
    meant = number_meant(written, whole=True)
    if meant is not None:  # 1,000 and ５
        fix = " or ".join(map(shortened, meant[0]))
        return f"{fix} ({meant[1]}){_beyond(meant[0], broken)}"
    whole = whole_written(written) if YAML_NUMBER.fullmatch(written) else None
    return None if whole is None else f"{whole}{_beyond([whole], broken)}"


def _q_broken(q: float) -> str | None:
    from calc.evaluation import q_broken

    return q_broken(q)


def _stick_kappa_broken(kappa: float) -> str | None:
    from calc.evaluation import kappa_broken
    from calc.modes import Mode

    return kappa_broken(Mode.DISCRETE_STICK_SLIP, kappa)


def _slip_kappa_broken(kappa: float) -> str | None:
    from calc.evaluation import kappa_broken
    from calc.modes import Mode

    return kappa_broken(Mode.DISCRETE_SLIP_SLIP, kappa)


# readable=False: a file that cannot be read is reported by the loader, as FILE: cannot
# read: why, like any other bad file (click's own check stops at the first).
MotorArgument = typer.Argument(
    ..., help="Motor file (YAML).", show_default=False, metavar="MOTOR.yaml", readable=False
)
StickKappa = typer.Option(
    None,
    "--stick-kappa",
    parser=number_within(_stick_kappa_broken, "1.0"),
    metavar="K",
    help="kappa of the stick-slip modes, 1e-12 < K <= 1 (default: the file's).",
)
SlipKappa = typer.Option(
    None,
    "--slip-kappa",
    parser=number_within(_slip_kappa_broken, "2.0"),
    metavar="K",
    help="kappa of the slip-slip modes, 1 < K <= 1e12 (default: the file's).",
)
Q = typer.Option(
    0.99,
    "--q",
    parser=number_within(_q_broken, "0.99"),
    metavar="Q",
    help="Start-up threshold, 0 < Q < 1: p_q is the first period reaching q times the steady "
    "velocity (v̄∞ of an ideal signal; see --startup-criterion).",
)
DirectionOption = choice(
    DirectionChoice.positive, "--direction", help="Direction of travel (negative: gamma -> -gamma)."
)
CriterionOption = choice(
    CriterionChoice.paper,
    "--startup-criterion",
    help="Mean velocity of a period for p_q: 'paper' (v_max+v_min)/2 as eq. (60), "
    "'exact' displacement/T.",
)

RankByOption = choice(
    RankChoice.velocity,
    "--rank-by",
    help="Criterion that orders the modes of the table, the Markdown and the CSV (JSON keeps "
    "the paper's order and gives every ranking).",
)
ModesFormatOption = choice(ModesFormat.table, "--format", help="Output format.")
SweepFormatOption = choice(SweepFormat.csv, "--format", help="Output format.")
SpacingOption = choice(
    Spacing.linear,
    "--spacing",
    help="linear: kappas evenly spaced; log: evenly spaced in log(kappa), each a fixed "
    "multiple of the one before, for a sweep over decades.",
)

MODES_EPILOG = """Examples:

  inertia modes motors/hunstig2013.yaml

  inertia modes motors/hunstig2013.yaml --slip-kappa 4 --rank-by startup

  inertia modes motors/hunstig2013.yaml --format json \\
    | jq '.modes[0].velocity'

Tables are in µs, µm and mm/s; JSON and CSV in SI base units. Ranks are shared by \
modes whose values agree to 1e-9 (relative)."""


@app.command(
    help="The four ideal modes of a motor (table 2 of the paper), ranked.", epilog=MODES_EPILOG
)
def modes(
    motor: Path = MotorArgument,
    stick_kappa: float | None = StickKappa,
    slip_kappa: float | None = SlipKappa,
    q: float = Q,
    direction: DirectionChoice = DirectionOption,
    startup_criterion: CriterionChoice = CriterionOption,
    rank_by: RankChoice = RankByOption,
    output_format: ModesFormat = ModesFormatOption,
) -> None:
    from calc.evaluation import check_kappa, check_q, evaluate
    from calc.modes import Mode
    from calc.motorfile import load_motor

    check_q(q, "--q")
    if stick_kappa is not None:
        check_kappa(Mode.DISCRETE_STICK_SLIP, stick_kappa, "--stick-kappa")
    if slip_kappa is not None:
        check_kappa(Mode.DISCRETE_SLIP_SLIP, slip_kappa, "--slip-kappa")
    result = evaluate(
        load_motor(motor),
        direction=direction.value,
        q=q,
        startup_criterion=startup_criterion.value,
        stick_slip_kappa=stick_kappa,
        slip_slip_kappa=slip_kappa,
    )
    if output_format is ModesFormat.json:
        print_json(result.to_dict())
        return
    from calc.tables import render_csv, render_markdown, render_table

    render = {
        ModesFormat.table: render_table,
        ModesFormat.csv: render_csv,
        ModesFormat.markdown: render_markdown,
    }[output_format]
    emit(render(result, rank_by.value))


SWEEP_EPILOG = """Examples:

  inertia sweep motors/hunstig2013.yaml --kappa 0.05:4:80 > sweep.csv

  inertia sweep motors/hunstig2013.yaml --kappa 1:10:10 --format json

  inertia sweep motors/hunstig2013.yaml --kappa 1e-3:1e3:7 --spacing log

Each kappa gives a row for every mode valid at it: the stick-slip modes for \
0 < kappa <= 1, the slip-slip modes for kappa > 1 (the data of figures 10-12)."""


# The most kappas `inertia sweep` takes: 10^5 take about 250 MB and 5 s as CSV, 10^6
# took 1.7 GB and 47 s, 3·10^6 as JSON 17 GB.
MAX_SWEEP_KAPPAS = 100_000


def quantity_option(
    text: str | None, kind: str, option: str, positive: bool = True
) -> Measured | None:
    """An option written as a quantity ('20us', '2.5 kHz'), as read; InputError if bad.
    An angle comes less whole turns (:func:`calc.units.within_a_turn`). A plain number
    that is not positive, where a positive quantity is asked for, is said to be out of
    range rather than to lack a unit: '0 s' would be refused next; one positive as written
    ('1e-400', 0 as a float) lacks a unit, as '5' does."""
    if text is None:
        return None
    from calc.units import KINDS, parse_quantity, within_a_turn

    try:
        measured = parse_quantity(text, kind)
    except ValueError as exc:
        try:
            plain = float(text)
        except ValueError:
            plain = math.nan
        if positive and math.isfinite(plain) and plain <= 0.0 and not _written_positive(text):
            raise InputError.single(
                f"{describe(text)} is out of range: must be positive, with a unit, such as "
                f"'{KINDS[kind].example}'",
                field=option,
            ) from None
        raise InputError.single(str(exc), field=option) from None
    if positive and not measured > 0.0:
        if measured == 0.0 and _written_positive(measured.number):  # '1e-400 Hz'
            reason = "is too small to compute with (it is 0 in SI units)"
        else:
            reason = "is out of range: must be positive"
        raise InputError.single(f"{describe(text)} {reason}", field=option)
    return within_a_turn(measured) if kind == "angle" else measured


def _written_positive(number: str) -> bool:
    """Whether a quantity's number as written ('1e-400') is above 0."""
    try:
        return Decimal(number) > 0
    except ArithmeticError:  # decimal.InvalidOperation: not a decimal number
        return False


def _swept_kappa_broken(kappa: float) -> str | None:
    """The rule a kappa of a sweep breaks, for a message: 1.00000000000000001e-12, which
    double precision reads as 1e-12, is said to be so, not that it is not above 1e-12."""
    from calc.modes import MAX_KAPPA, MIN_KAPPA, Interval

    swept = Interval(MIN_KAPPA, MAX_KAPPA, high_inclusive=True)
    return None if swept.contains(kappa) else f"a swept kappa needs {swept.describe()}"


def _swept_kappa_rule(kappa: float) -> str | None:
    """What a swept kappa out of range must be, and why, for a message; None where it is
    in range."""
    from calc.modes import (
        BELOW_MIN_KAPPA,
        BEYOND_MAX_KAPPA,
        MAX_KAPPA,
        MIN_KAPPA,
        SLIP_SLIP_KAPPA_INPUT,
        STICK_SLIP_KAPPA_INPUT,
        short_number,
    )

    if kappa > MAX_KAPPA:
        return f"kappa must be at most {short_number(MAX_KAPPA)} ({BEYOND_MAX_KAPPA})"
    if kappa <= 0:
        return (
            f"kappa must be positive (stick-slip {STICK_SLIP_KAPPA_INPUT.describe()}, "
            f"slip-slip {SLIP_SLIP_KAPPA_INPUT.describe()})"
        )
    if kappa <= MIN_KAPPA:
        return f"kappa must be more than {short_number(MIN_KAPPA)} ({BELOW_MIN_KAPPA})"
    return None


def _count_broken(start: float, stop: float) -> Broken:
    """The rule an N of START:STOP:N breaks, for the hint that writes the N meant ('1e6':
    write 1000000, though it is out of range), as the checks below refuse it."""

    def broken(count: float) -> str | None:
        if count < 1:
            return "N is at least 1"
        if count == 1 and start != stop:
            return "one kappa cannot span START to STOP, so N is at least 2"
        if count > 1 and start == stop:
            return "START and STOP are one kappa, so N is 1"
        if count > MAX_SWEEP_KAPPAS:
            return f"N is at most {MAX_SWEEP_KAPPAS}"
        return None

    return broken


def parse_kappa_range(text: str) -> tuple[float, float, int]:
    """'0.1:4:200' -> (0.1, 4.0, 200). START and STOP are read as :func:`plain_number`
    reads a number, N as a whole number in decimal: '1_0' and digits other than 0-9 are
    refused, where Python's float and int take them."""
    parts = text.split(":")
    given = describe(text)
    if len(parts) != 3 or not all(part.strip() for part in parts):
        raise InputError.single(
            f"{given} is not START:STOP:N; write e.g. 0.1:4:200", field="--kappa"
        )
    try:
        start, stop = (plain_number(part, _swept_kappa_broken, "0.1") for part in parts[:2])
    except typer.BadParameter as exc:
        raise InputError.single(f"{given}: {exc.message}", field="--kappa") from None
    written = parts[2].strip()
    if not _WHOLE_NUMBER.fullmatch(written):
        meant = whole_number_meant(written, _count_broken(start, stop))
        hint = "" if meant is None else f"; write {meant}"
        raise InputError.single(
            f"{given}: N is a whole number in decimal, such as 200, not {describe(parts[2])}{hint}",
            field="--kappa",
        )
    count = Decimal(written)  # int() refuses more than 4300 digits
    for name, part, value in (("START", parts[0], start), ("STOP", parts[1], stop)):
        if not math.isfinite(value):
            raise InputError.single(
                f"{given}: {name} {describe(part.strip())} is not a finite number; "
                "kappas are finite, e.g. 0.1:4:200",
                field="--kappa",
            )
    if count < 1:
        raise InputError.single(
            f"{given}: N is at least 1 (kappas swept from START to STOP), not {written}",
            field="--kappa",
        )
    if count == 1 and start != stop:  # it would be START alone
        raise InputError.single(
            f"{given}: one kappa cannot span START to STOP; give N >= 2, or "
            f"{parts[0].strip()}:{parts[0].strip()}:1 for START alone",
            field="--kappa",
        )
    if count > MAX_SWEEP_KAPPAS:
        raise InputError.single(
            f"{given}: N is at most {MAX_SWEEP_KAPPAS} (about 250 MB and 5 s as CSV); "
            "sweep a narrower range, or call calc.sweep from Python",
            field="--kappa",
        )
    for name, part, value in (("START", parts[0], start), ("STOP", parts[1], stop)):
        rule = _swept_kappa_rule(value)
        if rule is not None:
            raise InputError.single(
                f"{given}: {name} {describe(part.strip())} is out of range; {rule}",
                field="--kappa",
            )
    from calc.modes import exact_number

    if count > 1 and start == stop:  # every kappa would be START, its rows repeated
        rounded = "" if Decimal(parts[0]) == Decimal(parts[1]) else " in double precision"
        one = exact_number(start)
        raise InputError.single(
            f"{given}: START and STOP are both {one}{rounded}, so all {count} kappas would be "
            f"{one}, each row given {count} times; give {parts[0].strip()}:{parts[0].strip()}:1 "
            "for START alone, or a STOP other than START",
            field="--kappa",
        )
    return start, stop, int(count)


def evenly_spaced(start: str, stop: str, count: int) -> list[float]:
    """``count`` kappas evenly spaced from ``start`` to ``stop`` as written (numbers as
    :func:`parse_kappa_range` takes them), each the double nearest to its exact value:
    numpy's linspace, in floating point from the doubles of START and STOP, swept
    0.2:1.1:10 through 1.0000000000000002 where 1 is meant, a kappa of the slip-slip
    modes, and the stick-slip modes lacked their kappa = 1.

    Examples
    --------
    >>> evenly_spaced("0.2", "1.1", 10)[7:]
    [0.9, 1.0, 1.1]
    """
    # exact, in integers: (first (steps - i) + last i) / steps, rounded once by Python's
    # true division; decimals rounded to 60 digits first fell on the midpoint between two
    # doubles where the exact step was just past it (1 + 2**-53 and 3e-70 beyond it)
    first, last = Fraction(Decimal(start)), Fraction(Decimal(stop))
    if count == 1:
        return [float(first)]
    steps = count - 1
    low = first.numerator * last.denominator
    high = last.numerator * first.denominator
    below = first.denominator * last.denominator * steps
    inner = [(low * (steps - i) + high * i) / below for i in range(1, steps)]
    return [float(first), *inner, float(last)]


def log_spaced(start: str, stop: str, count: int) -> list[float]:
    """``count`` kappas from ``start`` to ``stop`` as written, evenly spaced in log kappa:
    START^(1 - i/(N - 1)) STOP^(i/(N - 1)), in 60 digits and then rounded to the double
    nearest, so that the powers of ten of a sweep over decades are those powers exactly.

    Examples
    --------
    >>> log_spaced("1e-3", "1e3", 7)
    [0.001, 0.01, 0.1, 1.0, 10.0, 100.0, 1000.0]
    >>> log_spaced("1", "4", 3)
    [1.0, 2.0, 4.0]
    """
    first, last = Decimal(start), Decimal(stop)
    if count == 1:
        return [float(first)]
    steps = count - 1
    with localcontext(prec=60):
        inner = [
            first ** (1 - Decimal(i) / steps) * last ** (Decimal(i) / steps)
            for i in range(1, steps)
        ]
    return [float(first), *map(float, inner), float(last)]


def swept_kappas(text: str, spacing: Spacing = Spacing.linear) -> list[float]:
    """The kappas of ``--kappa START:STOP:N``, as :func:`parse_kappa_range` checks it,
    from START and STOP as written (:func:`evenly_spaced`, or :func:`log_spaced`).

    Examples
    --------
    >>> swept_kappas(" 0.2 : 1.1 : 10")[7:]
    [0.9, 1.0, 1.1]
    >>> swept_kappas("0.01:100:5", Spacing.log)
    [0.01, 0.1, 1.0, 10.0, 100.0]
    """
    _, _, count = parse_kappa_range(text)
    start, stop = (part.strip() for part in text.split(":")[:2])
    spaced = log_spaced if spacing is Spacing.log else evenly_spaced
    kappas = spaced(start, stop, count)
    twice = next((a for a, b in pairwise(kappas) if a == b), None)
    if twice is not None:  # steps finer than the doubles there: its rows would repeat
        from calc.modes import exact_number

        raise InputError.single(
            f"{describe(text)}: the {count} kappas from START to STOP are closer together than "
            f"double precision tells apart, so kappa = {exact_number(twice)} would come twice, "
            "and its rows with it; give a smaller N",
            field="--kappa",
        )
    return kappas


@app.command(help="The indicators of every mode over a range of kappa.", epilog=SWEEP_EPILOG)
def sweep(
    motor: Path = MotorArgument,
    kappa: str = typer.Option(
        ...,
        "--kappa",
        metavar="START:STOP:N",
        help="N kappas from START to STOP (spaced as --spacing says); rows in ascending kappa.",
        show_default=False,
    ),
    q: float = Q,
    direction: DirectionChoice = DirectionOption,
    startup_criterion: CriterionChoice = CriterionOption,
    output_format: SweepFormat = SweepFormatOption,
    spacing: Spacing = SpacingOption,
) -> None:
    import numpy as np

    from calc.evaluation import check_q
    from calc.evaluation import sweep as run_sweep
    from calc.motorfile import load_motor
    from calc.tables import render_sweep_csv

    kappas = swept_kappas(kappa, spacing)
    check_q(q, "--q")
    result = run_sweep(
        load_motor(motor),
        np.asarray(kappas),
        direction=direction.value,
        q=q,
        startup_criterion=startup_criterion.value,
    )
    if output_format is SweepFormat.json:
        print_json(result.to_dict())
    else:
        emit(render_sweep_csv(result))
