"""Text renderings of evaluations and sweeps: terminal table, Markdown, CSV.

Tables show engineering units (us, um, mm/s); CSV keeps the SI base units and full
precision of the JSON output, with the same column names.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any

from calc.evaluation import Evaluation, ModeResult, Sweep
from calc.modes import exact_number, kappa_text
from calc.ranking import HIGHER_IS_BETTER, RANK_BY, RankBy
from calc.templating import significant as _significant

if TYPE_CHECKING:
    from calc.motor import Motor

SI_COLUMNS = (
    "mode", "kappa", "rod_acceleration", "period", "frequency", "step", "velocity",
    "startup_periods", "startup_time", "smoothness",
)  # fmt: skip


def _columns(evaluation: Evaluation) -> list[tuple[str, Callable[[ModeResult], str]]]:
    """The columns of the table and the Markdown: a drive frequency or rod acceleration
    beyond the actuator's limit reads beyond it, not as the limit rounded (a frequency
    of 1574.7236 Hz over a limit of 1574.72 Hz is 1574.724, where 'no: f' says it fails)."""
    q = evaluation.q
    max_f, max_a = evaluation.motor.actuator_limits
    return [
        ("mode", lambda r: str(r.mode)),
        ("κ", lambda r: kappa_text(r.kappa)),
        ("a_R [m/s²]", lambda r: _significant(r.rod_acceleration, limit=max_a)),
        ("T [µs]", lambda r: _significant(r.period * 1e6)),
        ("f [Hz]", lambda r: _significant(r.frequency, limit=max_f)),
        ("x̄∞ [µm]", lambda r: _significant(r.step * 1e6)),
        ("v̄∞ [mm/s]", lambda r: _significant(r.velocity * 1e3)),
        (f"p_{exact_number(q)}", lambda r: str(r.startup_periods)),
        (f"T·p_{exact_number(q)} [µs]", lambda r: _significant(r.startup_time * 1e6)),
        ("ς∞", lambda r: _significant(r.smoothness, trim=True)),
    ]


def _limited(evaluation: Evaluation) -> bool:
    """Whether the motor file sets actuator limits to hold the modes to: an actuator
    section that sets none (``actuator: {}``) holds them to nothing, as `inertia check`
    says of it."""
    actuator = evaluation.motor.actuator
    return actuator is not None and (
        actuator.max_frequency is not None or actuator.max_acceleration is not None
    )


def _within(result: ModeResult) -> bool:
    """Whether the mode's operating point is within the actuator limits (or there are none)."""
    return result.limits is None or result.limits.ok


def _limits_cell(result: ModeResult) -> str:
    """'yes', or which limits the mode's operating point exceeds: 'no: f, a_R'."""
    if _within(result):
        return "yes"
    limits = result.limits
    assert limits is not None  # not within: there are limits, and one is exceeded
    beyond = [
        name
        for name, ok in (("f", limits.frequency_ok), ("a_R", limits.acceleration_ok))
        if ok is False
    ]
    return "no: " + ", ".join(beyond)


def _limits_line(evaluation: Evaluation, quote: Callable[[str], str] = str) -> str:
    """'actuator limits: f <= 4 kHz, a_R <= 1000 m/s^2 ...', as the file writes them (each
    as ``quote`` gives it: in Markdown, escaped)."""
    actuator = evaluation.motor.actuator
    assert actuator is not None
    limits = [
        f"{symbol} ≤ {quote(str(value))}"
        for symbol, value in (("f", actuator.max_frequency), ("a_R", actuator.max_acceleration))
        if value is not None
    ]
    phase = " (a_R: of the acceleration phase)" if actuator.max_acceleration is not None else ""
    return f"actuator limits: {', '.join(limits)}{phase}"


def _ordered(evaluation: Evaluation, rank_by: RankBy) -> list[ModeResult]:
    return [evaluation.mode(mode) for mode in evaluation.ranking.order[rank_by]]


def _rank_cells(evaluation: Evaluation, result: ModeResult) -> list[str]:
    return [str(evaluation.ranking.ranks[c][result.mode]) for c in RANK_BY]


CRITERION_TEXT: dict[str, str] = {
    "paper": "(v_max + v_min)/2, eq. (60)",
    "exact": "displacement / T",
}


def other_direction(motor: Motor, direction: str, quote: Callable[[str], str] = str) -> list[str]:
    """For a motor whose directions differ (an inclined rod), the line that says so and
    how to see the other one, the angle as the file writes it and ``quote`` gives it (in
    Markdown, escaped); else none."""
    if motor.symmetric:
        return []
    other = "negative" if direction == "positive" else "positive"
    angle = quote(str(motor.orientation))
    return [f"inclined at {angle}: the {other} direction differs (--direction {other})"]


def _header_lines(evaluation: Evaluation, quote: Callable[[str], str] = str) -> list[str]:
    """The lines above the table; the values the file writes as ``quote`` gives them."""
    acc = evaluation.accelerations
    source = evaluation.motor.source
    lines = [f"{evaluation.motor.name}" + (f" ({source.file})" if source else "")]
    # 6 digits, trailing zeros kept, as the rows and the datasheet write them: at kappa = 1
    # a0+ is the a_R below it, 50.1900, not 50.19
    a0_plus, a0_minus, ad_plus, ad_minus = (_significant(float(a)) for a in acc)
    lines.append(
        f"F_c = {_significant(evaluation.contact_force)} N   "
        f"a0± = {a0_plus} / {a0_minus} m/s²   ad± = {ad_plus} / {ad_minus} m/s²"
    )
    lines.append(
        f"{evaluation.direction} direction; start-up to {exact_number(evaluation.q)}·v̄∞ by "
        f"{CRITERION_TEXT[evaluation.startup_criterion]}"
    )
    lines += other_direction(evaluation.motor, evaluation.direction, quote)
    if _limited(evaluation):
        lines.append(_limits_line(evaluation, quote))
    return lines


def _ranking_lines(evaluation: Evaluation) -> list[str]:
    """'start-up (shortest first): 1. discrete-slip-slip, 2. ...': each ranking of the
    Markdown, the modes with their ranks (tied modes share one). A '>' between them read
    as 'longer than' in the ranking of start-up times, shortest first."""
    lines = []
    names = {"velocity": "velocity", "startup": "start-up", "smoothness": "smoothness"}
    for criterion in RANK_BY:
        ranks = evaluation.ranking.ranks[criterion]
        text = ", ".join(f"{ranks[m]}. {m}" for m in evaluation.ranking.order[criterion])
        best = "highest" if HIGHER_IS_BETTER[criterion] else "shortest"
        lines.append(f"{names[criterion]} ({best} first): {text}")
    return lines


def render_table(evaluation: Evaluation, rank_by: RankBy = "velocity") -> str:
    """The terminal table of `inertia modes`: indicators as rows, modes as columns (as in
    table 2 of the paper), the modes ordered by ``rank_by``. Nothing is ever cut short.
    """
    from rich import box
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    ordered = _ordered(evaluation, rank_by)
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False)
    table.add_column(Text(""), no_wrap=True)
    for result in ordered:
        motion, propulsion = result.mode.label.split(" ")
        table.add_column(Text(f"{motion}\n{propulsion}"), justify="right", no_wrap=True)
    for title, cell in _columns(evaluation)[1:]:
        table.add_row(Text(title), *(Text(cell(r)) for r in ordered))
    if _limited(evaluation):
        table.add_row(Text("within limits"), *(Text(_limits_cell(r)) for r in ordered))
    ranks = evaluation.ranking.ranks
    for criterion, title in _RANK_TITLES.items():
        table.add_row(Text(title), *(Text(str(ranks[criterion][r.mode])) for r in ordered))
    buffer = io.StringIO()
    Console(file=buffer, width=200, color_system=None, legacy_windows=False).print(table)
    body = "\n".join(line.rstrip() for line in buffer.getvalue().splitlines())
    return "\n".join([*_header_lines(evaluation), body, *_best_lines(evaluation)]) + "\n"


_RANK_TITLES: dict[RankBy, str] = {
    "velocity": "rank: velocity",
    "startup": "rank: start-up",
    "smoothness": "rank: smoothness",
}
_BEST = {"velocity": "fastest:", "startup": "quickest start-up:", "smoothness": "smoothest:"}


def _best_lines(evaluation: Evaluation) -> list[str]:
    """'fastest: continuous slip-slip', with every mode tied for first."""
    lines = []
    for criterion in RANK_BY:
        ranks = evaluation.ranking.ranks[criterion]
        best = [m.label for m in evaluation.ranking.order[criterion] if ranks[m] == 1]
        tied = " (tied)" if len(best) > 1 else ""
        lines.append(f"{_BEST[criterion]:<19}{', '.join(best)}{tied}")
    return lines + _fastest_within_limits(evaluation)


def _fastest_within_limits(evaluation: Evaluation, by_id: bool = False) -> list[str]:
    """Where the file sets actuator limits and the fastest mode is beyond them, the line
    that names the fastest mode within them (or says there is none); else none. The mode
    by its label, or ``by_id`` as the Markdown's rows and ranking name it."""
    if not _limited(evaluation):
        return []
    order = evaluation.ranking.order["velocity"]
    within = [m for m in order if _within(evaluation.mode(m))]
    if not within:
        return ["no mode is within the actuator limits"]
    if within[0] is not order[0]:
        named = str(within[0]) if by_id else within[0].label
        return [f"fastest within the actuator limits: {named}"]
    return []


def render_markdown(evaluation: Evaluation, rank_by: RankBy = "velocity") -> str:
    """A GitHub-flavoured Markdown table of `inertia modes` (templates/modes.md.j2)."""
    from calc.templating import markdown_text, render

    columns = _columns(evaluation)
    if _limited(evaluation):
        columns.append(("within limits", _limits_cell))
    rows = [
        [cell(result) for _, cell in columns] + ["/".join(_rank_cells(evaluation, result))]
        for result in _ordered(evaluation, rank_by)
    ]
    return render(
        "modes.md.j2",
        name=evaluation.motor.name,
        header=_header_lines(evaluation, markdown_text)[1:],
        titles=[title for title, _ in columns] + ["rank v/t/ς"],
        rows=rows,
        ranking=_ranking_lines(evaluation),
        limits=_fastest_within_limits(evaluation, by_id=True),
    )


def _csv(rows: Iterable[dict[str, Any]], columns: tuple[str, ...]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(
        {k: repr(v) if isinstance(v, float) else v for k, v in row.items()} for row in rows
    )
    return buffer.getvalue()


LIMIT_COLUMNS = ("within_max_frequency", "within_max_acceleration")
_CSV_TRUTH = {True: "true", False: "false", None: ""}  # as JSON writes them; None: no limit


def render_csv(evaluation: Evaluation, rank_by: RankBy = "velocity") -> str:
    """CSV of `inertia modes` in SI base units, with each mode's ranks and whether it is
    within each actuator limit (true or false, as in the JSON; empty where the file sets
    no such limit)."""
    rows = []
    for result in _ordered(evaluation, rank_by):
        row = result.to_dict()
        row.update({f"rank_{c}": evaluation.ranking.ranks[c][result.mode] for c in RANK_BY})
        limits = result.limits
        if limits is not None:  # without an actuator section both columns stay empty
            row["within_max_frequency"] = _CSV_TRUTH[limits.frequency_ok]
            row["within_max_acceleration"] = _CSV_TRUTH[limits.acceleration_ok]
        rows.append(row)
    return _csv(rows, SI_COLUMNS + tuple(f"rank_{c}" for c in RANK_BY) + LIMIT_COLUMNS)


def render_sweep_csv(result: Sweep) -> str:
    """CSV of `inertia sweep`: one row per kappa and valid mode, SI base units."""
    return _csv(result.points(), ("kappa", *SI_COLUMNS[:1], *SI_COLUMNS[2:]))
