"""`inertia simulate` and `inertia study`: the motor driven by a prescribed rod motion,
simulated exactly (calc.simulation), and the drive signals compared under a frequency
limit (calc.study)."""

from __future__ import annotations

import io
import os
import re
import sys
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer

from calc import __version__, interrupts
from calc.cli.app import PROGRAM, app, choice, emit, print_json
from calc.cli.query import (
    Broken,
    CriterionChoice,
    CriterionOption,
    DirectionChoice,
    DirectionOption,
    MotorArgument,
    Q,
    number_within,
    plain_number,
    quantity_option,
    whole_number_within,
)
from calc.errors import INSTALL_A_FONT, InputError, characters, describe, listed, shortened
from calc.files import (
    CREATOR,
    check_writable,
    figure_settings,
    file_in_the_way,
    is_folder,
    matplotlib_folder,
)

if TYPE_CHECKING:
    from calc.modes import Mode

MAX_PERIODS = 100_000  # calc.simulation.MAX_PERIODS, without importing numpy for --help
MAX_HARMONICS, MAX_RATIO = 100, "1e6"  # calc.motor's, without importing pydantic for --help
MAX_SAMPLES = 10_000  # per period of --format csv
DEFAULT_SAMPLES = 200
MAX_ROWS = 10_000_000  # of --format csv, about 1 GB


class ModeChoice(StrEnum):  # the values of calc.modes.Mode, without importing numpy here
    discrete_stick_slip = "discrete-stick-slip"
    continuous_stick_slip = "continuous-stick-slip"
    discrete_slip_slip = "discrete-slip-slip"
    continuous_slip_slip = "continuous-slip-slip"


class SignalChoice(StrEnum):
    ideal = "ideal"
    pullback = "pullback"
    fourier = "fourier"
    two_sine = "two-sine"


class SimulateFormat(StrEnum):
    table = "table"
    json = "json"
    csv = "csv"


PLOT_FORMATS = (".svg", ".png", ".pdf")
PlotOption = typer.Option(
    None,
    "--plot",
    metavar="FILE.svg|png|pdf",
    help="Also draw the result into this file; a file of that name is replaced only if "
    "inertia-calc drew it, or with --force.",
)
PlotForce = typer.Option(
    False,
    "--force",
    help="Replace the --plot file even if inertia-calc did not draw it (a link is "
    "replaced, not the file it points to); refused without --plot.",
)
FormatOption = choice(SimulateFormat.table, "--format", help="Output format.")
ModeOption = choice(  # the choices in the help, which wraps between them (a column of
    # "<discrete-stick-slip | ...>" broke them within a word at 80 columns), spaced as there
    ...,
    "--mode",
    help="The mode of operation whose signal drives the rod: " + " | ".join(ModeChoice),
    metavar="MODE",
    show_default=False,
)
SignalOption = choice(
    None, "--signal", help="Drive signal (default: the file's drive.signal, else ideal)."
)

SIMULATE_EPILOG = """Examples:

  inertia simulate motors/hunstig2013.yaml --mode continuous-slip-slip \\
    --kappa 4

  inertia simulate motors/hunstig2013.yaml --mode discrete-stick-slip \\
    --signal pullback --pullback-time 20us --plot steps.png

  inertia simulate motors/hunstig2013.yaml --mode continuous-slip-slip \\
    --signal fourier --harmonics 5 --format json

  inertia simulate motors/hunstig2013.yaml --mode continuous-slip-slip \\
    --signal two-sine --frequency 2.5kHz --ratio 0.25 --phase -175deg \\
    --format csv > motion.csv

Signals: 'ideal' is the mode's signal of section 4 (parabola, instantaneous pull-back, \
the discrete modes' rest) and is compared with table 2; 'pullback' returns the rod in \
--pullback-time with a bounded acceleration (the discrete modes rest until the slider \
stops); 'fourier' is the series of the ideal signal cut after --harmonics terms, scaled \
into the stroke; 'two-sine' is A_1 sin(wt) + A_2 sin(2wt + phi) with A_2/A_1 = --ratio \
(default 0.5), phi = --phase (default 180 deg), at --frequency (default: the mode's 1/T), \
with A_1 = --amplitude (default: the largest that fits the stroke). Options override the \
motor file's drive.signal. The simulation is exact (no time step); v̄∞ is the mean \
velocity of the periodic motion the slider converges to. JSON and CSV are in SI units."""


def _si(value: float | None) -> float | None:
    """A quantity option in SI units, as a plain float."""
    return None if value is None else float(value)


def _check_count(value: int | None, option: str, broken: Broken) -> None:
    """InputError unless value is None or ``broken`` admits it."""
    rule = None if value is None else broken(value)
    if rule is not None:
        raise InputError.single(f"{shortened(str(value))} is out of range; {rule}", field=option)


def _count_broken(count: float, least: tuple[int, str], most: tuple[int, str]) -> str | None:
    """``least[1]`` where ``count < least[0]``, ``most[1]`` where ``count > most[0]``."""
    if count < least[0]:
        return least[1]
    return most[1] if count > most[0] else None


def _harmonics_broken(count: float) -> str | None:
    too_many = (MAX_HARMONICS, f"at most {MAX_HARMONICS} harmonics")
    return _count_broken(count, (1, "at least 1 harmonic"), too_many)


def _fourier_harmonics_broken(count: float) -> str | None:
    from calc.motor import HARMONICS_RULE

    return None if 1 <= count <= MAX_HARMONICS else HARMONICS_RULE


def _ratio_broken(ratio: float) -> str | None:
    from calc.motor import ratio_broken

    return ratio_broken(ratio)


def _periods_broken(count: float) -> str | None:
    too_many = (MAX_PERIODS, f"at most {MAX_PERIODS} periods are simulated")
    return _count_broken(count, (1, "at least 1 period"), too_many)


def _samples_broken(count: float) -> str | None:
    too_many = (MAX_SAMPLES, f"at most {MAX_SAMPLES} samples per period")
    return _count_broken(count, (2, "at least 2 samples per period"), too_many)


def _kappa_option(text: str, mode: Mode) -> float:
    """--kappa, read once --mode is known, so that its hints know the mode's range
    (--kappa 1,5 for a stick-slip mode: 1.5 is out of range)."""
    from calc.evaluation import check_kappa, kappa_broken

    try:
        example = "2.0" if mode.slip_slip else "1.0"  # as a motor file's kappas
        value = plain_number(text, lambda k: kappa_broken(mode, k), example)
    except typer.BadParameter as exc:
        raise InputError.single(exc.message, field="--kappa") from None
    return check_kappa(mode, value, "--kappa")


def _check_rows(
    samples: int, periods: int | None, *, samples_given: bool, periods_given: bool
) -> None:
    """InputError where --format csv would write more than MAX_ROWS rows, told of the
    option the user gave (`--periods 60000` alone was told of --samples, not given)."""
    if periods is None or samples * periods <= MAX_ROWS:
        return
    field = "--periods" if periods_given and not samples_given else "--samples"
    default = "" if samples_given else " (the default)"
    shown = "" if periods_given else " (those simulated to converge)"
    raise InputError.single(
        f"{samples} samples per period{default} for {periods} periods{shown} is more than "
        f"{MAX_ROWS:,} rows of CSV (about 1 GB); give fewer --samples or --periods",
        field=field,
    )


def _check_plot(written: str | None, motor: Path, force: bool) -> Path | None:
    """The ``--plot`` file; InputError where it names a file that cannot or must not be
    replaced, or where ``--force`` comes without a plot to replace."""
    if written is None:
        if force:  # as --samples without --format csv: an option that would do nothing
            raise InputError.single(
                "applies to the --plot file, and no --plot is given; add --plot FILE or "
                "leave --force out",
                field="--force",
            )
        return None
    plot = Path(written)
    if written.endswith(("/", os.sep)):  # a Path drops the '/' the user wrote
        meant = plot if plot.suffix.lower() in PLOT_FORMATS else plot / "plot.svg"
        raise InputError.single(
            f"{describe(written)} ends in '/', as a folder does; give the plot a file name, "
            f"such as {describe(str(meant))}",
            field="--plot",
        )
    if os.path.exists(plot) and os.path.exists(motor) and os.path.samefile(plot, motor):
        raise InputError.single(
            f"{describe(plot)} is the motor file; give the plot another name", field="--plot"
        )
    if plot.name.lower() in PLOT_FORMATS:  # '.png' is a name of its own, with no suffix
        raise InputError.single(
            f"{describe(plot)} is a file type with no name; give the plot a name, such as "
            f"{describe(plot.with_name('plot' + plot.name))}",
            field="--plot",
        )
    if plot.suffix.lower() not in PLOT_FORMATS:
        raise InputError.single(
            f"{describe(plot)}: the file name must end in .svg, .png or .pdf", field="--plot"
        )
    try:
        folder = is_folder(plot.parent)
    except OSError as exc:  # a folder on the way one may not enter, a name too long
        raise _cannot_write(plot, exc) from None
    if not folder:
        blocking = file_in_the_way(plot.parent)
        why = (
            f"{blocking}; give the plot a path in a folder"
            if blocking is not None
            else f"no folder {describe(plot.parent)}; create it first, or give the plot a "
            "path in a folder that exists"
        )
        raise InputError.single(f"cannot write {describe(plot)}: {why}", field="--plot")
    if os.path.isdir(plot):
        raise InputError.single(
            f"cannot write {describe(plot)}: it is a folder; give the plot another name",
            field="--plot",
        )
    try:  # found now, not after a long run
        check_writable(plot.parent)
    except OSError as exc:
        raise _cannot_write(plot, exc) from None
    if not force and os.path.lexists(plot) and not _drawn_here(plot):
        raise _not_drawn_here(plot)
    matplotlib_folder()  # a matplotlib that could not start is said before the run too
    return plot


def _not_drawn_here(plot: Path) -> InputError:
    return InputError.single(
        f"{describe(plot)} exists and is not marked as drawn by inertia-calc; not "
        "replaced (move it away, give the plot another name, or give --force to "
        "replace it)",
        field="--plot",
    )


def _cannot_write(plot: Path, exc: OSError) -> InputError:
    return InputError.single(f"cannot write {describe(plot)}: {exc.strerror}", field="--plot")


def _drawn_here(plot: Path) -> bool:
    """Whether ``plot`` is a figure inertia-calc drew, or a link to one."""
    from calc.files import made_here

    return made_here(os.path.realpath(plot))


# what the figures say of their maker, which the next run reads (calc.files.made_here);
# no date, so that the same result draws the same file
PLOT_METADATA: dict[str, dict[str, str | None]] = {
    "svg": {"Creator": f"{CREATOR} {__version__}", "Date": None},
    "pdf": {"Creator": f"{CREATOR} {__version__}", "CreationDate": None},
    "png": {"Software": f"{CREATOR} {__version__}"},
}


@contextmanager
def _status_line() -> Iterator[Callable[[str], None] | None]:
    """On a terminal, a function that shows a line on stderr of how far a long run has
    come (rich; the line goes when the run ends). Elsewhere None: nothing is shown."""
    if not sys.stderr.isatty():
        yield None
        return
    from rich.console import Console

    with Console(stderr=True, highlight=False).status("") as status:
        yield status.update


def _told(
    say: Callable[[str], None] | None, words: Callable[..., str]
) -> Callable[..., None] | None:
    """A ``progress`` function that says ``words(*what it is called with)`` with
    ``say``; None where nothing is shown."""
    if say is None:
        return None
    return lambda *progress: say("simulating: " + words(*progress))


def _periods_done(done: int, velocity: float) -> str:
    """The progress of a simulation, in words."""
    return f"{done:,} periods, the last one at {velocity * 1e3:.6g} mm/s"


@contextmanager
def _figure_settings(command: str) -> Iterator[None]:
    """matplotlib's own defaults while the figure is drawn and written, not those of a
    ``matplotlibrc``, and a fixed salt for the ids of an SVG, which were new in every
    run (:func:`calc.files.figure_settings`): a figure is the same bytes each time."""
    import matplotlib

    settings: Any = figure_settings(command)
    with matplotlib.rc_context(settings):
        yield


def _save(draw: Callable[[], Any], plot: Path, force: bool, command: str) -> None:
    """Draw the figure ``draw`` makes into memory, in matplotlib's own settings
    (:func:`_figure_settings`), then write the file atomically: it is replaced whole or
    not at all. A link to a figure inertia-calc drew is followed, one to anything else
    (which only --force lets through) is replaced itself. Without --force, a file made
    there while the command ran (the look at its start was seconds or hours before) is
    not replaced either, unless inertia-calc drew it. Characters that no installed font
    has (neither the figure's, DejaVu Sans, nor one it falls back on) are said in one
    line once it is written, not in matplotlib's two lines of warning for each. Ctrl-C
    while it draws is an interrupt, not the ValueError matplotlib's C code would make of
    it (see :func:`calc.interrupts.not_swallowed`)."""
    from calc.files import write_atomic, write_new

    kind = plot.suffix.lower().lstrip(".")
    buffer = io.BytesIO()
    with interrupts.not_swallowed(), _figure_settings(command), _missing_glyphs() as missing:
        draw().savefig(buffer, format=kind, metadata=PLOT_METADATA[kind])
    drawn_here = _drawn_here(plot)
    target = os.path.realpath(plot) if drawn_here else plot
    try:
        if force or drawn_here:
            write_atomic(target, buffer.getvalue())
        else:
            write_new(target, buffer.getvalue())
    except FileExistsError:
        raise _not_drawn_here(plot) from None
    except OSError as exc:
        raise _cannot_write(plot, exc) from None
    if missing:
        print(f"{PROGRAM} {command}: --plot: '{plot}': {_boxes(missing)}", file=sys.stderr)


def _boxes(missing: list[tuple[str, str]]) -> str:
    """What is said of the characters that were drawn as boxes, each with the fonts it
    was looked for in (as matplotlib names them, joined by commas): those fonts, the
    figure's first, and that no other installed font has them either."""
    from calc.fallback_fonts import figure_font, fontconfig

    tried = dict.fromkeys(name for _, fonts in missing for name in fonts.split(", "))
    first = figure_font()
    names = sorted(tried, key=lambda name: (name != first, name))
    chars = characters([char for char, _ in missing])
    lacking = f"{listed(names)} {'have' if len(names) > 1 else 'has'} no {chars}"
    if fontconfig() is None:
        return (
            f"{lacking}, drawn as boxes (other installed fonts are found through "
            "fontconfig, which could not be loaded)"
        )
    return (
        f"{lacking}, nor has any other installed font that matplotlib draws: drawn as "
        f"boxes; {INSTALL_A_FONT} and draw it again"
    )


# matplotlib's warning for each character its font lacks (matplotlib/_text_helpers.py)
MISSING_GLYPH = re.compile(r"Glyph (\d+) \(.*\) missing from font\(s\) (.+)\.")


@contextmanager
def _missing_glyphs() -> Iterator[list[tuple[str, str]]]:
    """The characters, each once with the names of the fonts it was looked for in (as
    matplotlib joins them: 'WenQuanYi Micro Hei, DejaVu Sans'), that matplotlib warns it
    has no glyph for while it draws in the block; its other warnings are warned on."""
    found: list[tuple[str, str]] = []
    caught: list[warnings.WarningMessage] = []
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            yield found
    finally:  # also where drawing failed: its other warnings are not lost
        for warning in caught:
            matched = MISSING_GLYPH.fullmatch(str(warning.message))
            if matched is None:
                warnings.warn_explicit(
                    warning.message, warning.category, warning.filename, warning.lineno
                )
            elif (char := chr(int(matched[1]))) not in (seen[0] for seen in found):
                found.append((char, matched[2]))


@app.command(
    help="Simulate the motor driven by a mode's signal, ideal or real, exactly.",
    epilog=SIMULATE_EPILOG,
)
def simulate(
    motor: Path = MotorArgument,
    mode: ModeChoice = ModeOption,
    kappa: str | None = typer.Option(
        None,
        "--kappa",
        metavar="K",
        help="a_R/a_0^+ of the mode's ideal signal (default: the file's).",
        show_default=False,
    ),
    signal: SignalChoice | None = SignalOption,
    harmonics: int | None = typer.Option(
        None,
        "--harmonics",
        parser=whole_number_within(_fourier_harmonics_broken, "5"),
        metavar="N",
        help=f"fourier: N terms, 1 <= N <= {MAX_HARMONICS}.",
    ),
    pullback_time: str | None = typer.Option(
        None, "--pullback-time", metavar="TIME", help="pullback: its duration, e.g. 20us."
    ),
    ratio: float | None = typer.Option(
        None,
        "--ratio",
        parser=number_within(_ratio_broken, "0.5"),
        metavar="RATIO",
        help=f"two-sine: 0 < A_2/A_1 <= {MAX_RATIO}.",
    ),
    phase: str | None = typer.Option(
        None, "--phase", metavar="ANGLE", help="two-sine: phi, e.g. 180deg."
    ),
    frequency: str | None = typer.Option(
        None, "--frequency", metavar="FREQUENCY", help="two-sine: fundamental, e.g. 2.5kHz."
    ),
    amplitude: str | None = typer.Option(
        None, "--amplitude", metavar="LENGTH", help="two-sine: A_1, e.g. 10um."
    ),
    periods: int | None = typer.Option(
        None,
        "--periods",
        parser=whole_number_within(_periods_broken, "20"),
        metavar="N",
        help=f"Periods to show, at most {MAX_PERIODS} (default: until converged, at least 3; "
        "all simulated if they do not converge).",
    ),
    samples: int | None = typer.Option(
        None,
        "--samples",
        parser=whole_number_within(_samples_broken, str(DEFAULT_SAMPLES)),
        metavar="N",
        help=f"Samples per period of --format csv (default: {DEFAULT_SAMPLES}).",
        show_default=False,
    ),
    q: float = Q,
    direction: DirectionChoice = DirectionOption,
    startup_criterion: CriterionChoice = CriterionOption,
    output_format: SimulateFormat = FormatOption,
    plot: str | None = PlotOption,
    force: bool = PlotForce,
) -> None:
    from calc.evaluation import check_q
    from calc.modes import Mode
    from calc.motorfile import load_motor
    from calc.study import (
        check_kappa_applies,
        render_simulation_table,
        render_timeseries_csv,
        signal_spec,
    )
    from calc.study import simulate_drive as run

    chosen = Mode(mode.value)
    check_q(q, "--q")
    stated = None if kappa is None else _kappa_option(kappa, chosen)
    _check_count(harmonics, "--harmonics", _fourier_harmonics_broken)
    _check_count(periods, "--periods", _periods_broken)
    _check_count(samples, "--samples", _samples_broken)
    if samples is not None and output_format is not SimulateFormat.csv:
        raise InputError.single(
            f"applies to --format csv, the time series, not to {output_format.value}; add "
            "--format csv",
            field="--samples",
        )
    samples_given = samples is not None
    if samples is None:
        samples = DEFAULT_SAMPLES
    if output_format is SimulateFormat.csv:
        _check_rows(samples, periods, samples_given=samples_given, periods_given=True)
    plot_file = _check_plot(plot, motor, force)
    values = {
        "harmonics": harmonics,
        "pullback_time": _si(quantity_option(pullback_time, "time", "--pullback-time")),
        "ratio": ratio,
        "phase": _si(quantity_option(phase, "angle", "--phase", positive=False)),
        "frequency": _si(quantity_option(frequency, "frequency", "--frequency")),
        "amplitude": _si(quantity_option(amplitude, "length", "--amplitude")),
    }
    loaded = load_motor(motor)
    spec = signal_spec(loaded, signal.value if signal else None, **values)
    if stated is not None:
        check_kappa_applies(spec, "--kappa")
    with _status_line() as say:
        report = run(
            loaded,
            chosen,
            kappa=stated,
            signal=spec,
            direction=direction.value,
            q=q,
            startup_criterion=startup_criterion.value,
            periods=periods,
            progress=_told(say, _periods_done),
        )
    if output_format is SimulateFormat.csv:  # the periods it writes, before any file
        shown = report.simulation.shown_periods
        _check_rows(samples, shown, samples_given=samples_given, periods_given=periods is not None)
    if plot_file is not None:
        from calc.simulation_plots import simulation_figure

        _save(lambda: simulation_figure(report), plot_file, force, "simulate")
    if output_format is SimulateFormat.json:
        print_json(report.to_dict())
    elif output_format is SimulateFormat.csv:
        emit(render_timeseries_csv(report, samples))
    else:
        emit(render_simulation_table(report))


STUDY_EPILOG = """Examples:

  inertia study motors/hunstig2013.yaml --max-frequency 5kHz

  inertia study motors/hunstig2013.yaml --max-frequency 5kHz \\
    --plot study.svg --format json

With a limit F on the highest harmonic, a signal of N harmonics has its fundamental at \
F/N. For each mode and N the Fourier series of the mode's ideal signal of period N/F \
is simulated (a mode has such a signal where the kappa of that period lies in its range, \
so each mode covers a range of N), and the two-sine signal at F/2 is searched for its \
fastest ratio (0.001 to 100) and phase, a local search from the best point of a grid. \
Best: the highest v̄∞ (ties, within 1e-9: the shorter start-up, then the smoother); \
likewise the quickest start-up and the smoothest. Default F: \
actuator.max_frequency of the motor file."""


@app.command(
    help="Compare band-limited drive signals for a drive-frequency limit (Part II's question).",
    epilog=STUDY_EPILOG,
)
def study(
    motor: Path = MotorArgument,
    max_frequency: str | None = typer.Option(
        None,
        "--max-frequency",
        metavar="FREQUENCY",
        help="Highest harmonic allowed, e.g. 5kHz (default: the file's actuator.max_frequency).",
    ),
    max_harmonics: int = typer.Option(
        10,
        "--max-harmonics",
        parser=whole_number_within(_harmonics_broken, "10"),
        metavar="N",
        help=f"The Fourier signals tried have 1 to N harmonics, N <= {MAX_HARMONICS}; the "
        "two-sine signal at F/2 is searched whatever N.",
    ),
    q: float = Q,
    direction: DirectionChoice = DirectionOption,
    startup_criterion: CriterionChoice = CriterionOption,
    output_format: SimulateFormat = FormatOption,
    plot: str | None = PlotOption,
    force: bool = PlotForce,
) -> None:
    from calc.evaluation import check_q
    from calc.motorfile import load_motor
    from calc.study import check_max_frequency, render_study_csv, render_study_table
    from calc.study import study as run

    check_q(q, "--q")
    _check_count(max_harmonics, "--max-harmonics", _harmonics_broken)
    plot_file = _check_plot(plot, motor, force)
    limit = _si(quantity_option(max_frequency, "frequency", "--max-frequency"))
    loaded = load_motor(motor)
    if limit is None:
        if loaded.actuator is None or loaded.actuator.max_frequency is None:
            raise InputError.single(
                "give the drive-frequency limit, e.g. --max-frequency 5kHz, or set "
                "actuator.max_frequency in the motor file",
                field="--max-frequency",
            )
        limit = float(loaded.actuator.max_frequency)
        try:
            check_max_frequency(limit, "actuator.max_frequency")
        except InputError as exc:  # said where the file writes it
            at = ("actuator", "max_frequency")
            document = loaded.source.document if loaded.source else None
            if document is None:
                raise
            raise InputError([document.problem(at, exc.problems[0].message)]) from None
    else:
        check_max_frequency(limit, "--max-frequency")
    with _status_line() as say:
        result = run(
            loaded,
            limit,
            direction=direction.value,
            q=q,
            startup_criterion=startup_criterion.value,
            max_harmonics=max_harmonics,
            progress=_told(say, str),
        )
    if plot_file is not None:
        from calc.simulation_plots import study_figure

        _save(lambda: study_figure(result), plot_file, force, "study")
    if output_format is SimulateFormat.json:
        print_json(result.to_dict())
    elif output_format is SimulateFormat.csv:
        emit(render_study_csv(result))
    else:
        emit(render_study_table(result))
