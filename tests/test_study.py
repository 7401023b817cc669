"""calc.study: the drive signal from file and options, the simulate report and its JSON,
and the comparison of band-limited signals under a frequency limit."""

from __future__ import annotations

import copy
import dataclasses
import itertools
import json
import math
import pickle
import re
from decimal import Decimal

import numpy as np
import pytest
from conftest import PAPER_MOTOR

from calc.errors import InputError
from calc.evaluation import evaluate
from calc.modes import Mode, indicators, kappa_text
from calc.motor import Motor
from calc.motorfile import load_motor, parse_motor
from calc.signals import ideal_signal, shortest_pullback, two_sine_signal
from calc.simulation import periodic_motion
from calc.study import (
    PRECISE_KAPPA,
    ROUNDING_NOTE,
    TWO_SINE_RATIO_RANGE,
    Candidate,
    SignalSpec,
    _startup_cells,
    best,
    best_two_sine,
    render_simulation_table,
    render_study_csv,
    render_study_table,
    signal_spec,
    simulate_drive,
    study,
)
from calc.templating import significant
from calc.units import Measured

PAPER_TEXT = PAPER_MOTOR.read_text(encoding="utf-8")


def _with_signal(text: str) -> str:
    """The paper's motor with a drive.signal section, on the line after 'drive:'."""
    assert "\ndrive:\n" in PAPER_TEXT
    return PAPER_TEXT.replace("\ndrive:\n", f"\ndrive:\n  signal: {text}\n", 1)


def test_the_file_signal_is_used_and_options_override_it() -> None:
    motor = parse_motor(_with_signal("{type: fourier, harmonics: 5}"), "m.yaml")
    assert signal_spec(motor) == SignalSpec("fourier", harmonics=5)
    assert signal_spec(motor, harmonics=7).harmonics == 7
    assert signal_spec(motor, "ideal") == SignalSpec("ideal")
    # the file's parameters belong to its type only
    assert signal_spec(motor, "two-sine", ratio=0.3) == SignalSpec("two-sine", ratio=0.3)
    assert signal_spec(load_motor(PAPER_MOTOR)) == SignalSpec("ideal")


@pytest.mark.parametrize(
    ("kind", "options", "message"),
    [
        (
            "two-sine",
            {"harmonics": 3},
            "--harmonics: applies to the fourier signal, not to two-sine",
        ),
        ("fourier", {}, "--harmonics: the fourier signal needs the number of harmonics"),
        ("pullback", {}, "--pullback-time: the pullback signal needs the pull-back time"),
        ("fourier", {"harmonics": 0}, "--harmonics: 0 is out of range"),
        ("ideal", {"ratio": 0.5}, "--ratio: applies to the two-sine signal, not to ideal"),
    ],
)
def test_options_that_do_not_fit_the_signal(kind: str, options: dict, message: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(InputError) as caught:
        signal_spec(load_motor(PAPER_MOTOR), kind, **options)
    assert message in str(caught.value)


def test_a_two_sine_leaving_the_stroke_is_an_error_where_its_amplitude_is() -> None:
    """Refused as the file is read (its span does not depend on the mode or the
    frequency, so `inertia check` refuses it too), and where --amplitude gives it."""
    with pytest.raises(InputError) as caught:
        parse_motor(_with_signal("{type: two-sine, amplitude: 12 um}"), "m.yaml")
    (problem,) = caught.value.problems
    assert str(problem).startswith("m.yaml:")
    assert problem.field == "drive.signal.amplitude"
    assert problem.line == PAPER_TEXT.splitlines().index("drive:") + 2
    assert "leaves the stroke: it spans 31.1769 µm peak to peak with A_1 = 12 µm" in problem.message
    assert "the largest A_1 that fits is 9.6225 µm" in problem.message
    motor = parse_motor(_with_signal("{type: two-sine, amplitude: 9.6 um}"), "m.yaml")
    spec = signal_spec(motor, amplitude=14e-6)
    with pytest.raises(InputError, match=r"--amplitude: the two-sine signal leaves the stroke"):
        simulate_drive(motor, "continuous-slip-slip", signal=spec)


@pytest.mark.parametrize(
    ("given", "told"),
    [
        (
            "fourier",
            r"not the str 'fourier'; make one with calc\.study\.signal_spec\(motor, 'fourier'",
        ),
        (
            {"kind": "fourier", "harmonics": 5},
            r"not a dict; make one with calc\.study\.signal_spec\(motor, ",
        ),
    ],
)
def test_a_signal_that_is_no_spec_says_how_to_make_one(
    paper_motor: Motor, given: object, told: str
) -> None:
    """simulate_drive(motor, mode, signal="fourier") was "'str' object has no attribute
    'kind'", an AttributeError from deep inside that named neither the argument nor what
    it takes."""
    with pytest.raises(TypeError, match=r"^signal: expected a calc\.study\.SignalSpec, " + told):
        simulate_drive(paper_motor, "discrete-stick-slip", signal=given)  # type: ignore[arg-type]


@pytest.mark.parametrize("mode", list(Mode))
def test_the_ideal_report_carries_table_2(paper_motor, mode: Mode) -> None:  # type: ignore[no-untyped-def]
    kappa = 3.0 if mode.slip_slip else 0.6
    report = simulate_drive(paper_motor, mode, kappa=kappa, direction="negative", q=0.9)
    expected = evaluate(
        paper_motor,
        direction="negative",
        q=0.9,
        modes=[mode],
        **{"slip_slip_kappa" if mode.slip_slip else "stick_slip_kappa": kappa},
    ).mode(mode)
    data = json.loads(json.dumps(report.to_dict()))
    assert data["closed_form"] == json.loads(json.dumps(expected.to_dict()))
    assert data["velocity"] == pytest.approx(expected.velocity, rel=1e-9)
    assert data["startup_periods"] == expected.startup_periods
    assert data["smoothness"] == pytest.approx(expected.smoothness, rel=1e-9)
    assert data["startup_time"] == pytest.approx(expected.startup_time, rel=1e-9)
    assert data["mode"] == str(mode)
    assert data["observed_mode"] == str(mode)
    assert data["direction"] == "negative"
    assert data["signal"]["type"] == "ideal"
    assert data["signal"]["period"] == pytest.approx(expected.period, rel=1e-12)
    assert data["signal"]["highest_frequency"] is None
    assert data["motor"] == {"name": paper_motor.name, "file": str(PAPER_MOTOR)}
    first = data["periods"][0]
    assert set(first) == {"index", "mean_velocity", "v_min", "v_max", "stick_fraction"}
    assert [p["index"] for p in data["periods"]] == list(range(1, len(data["periods"]) + 1))
    assert data["startup"]["paper"]["periods"] == data["startup_periods"]


def test_the_report_of_a_real_signal_has_no_closed_form(paper_motor) -> None:  # type: ignore[no-untyped-def]
    spec = signal_spec(paper_motor, "fourier", harmonics=3)
    report = simulate_drive(paper_motor, "continuous-slip-slip", signal=spec, periods=5)
    data = report.to_dict()
    assert data["closed_form"] is None
    assert len(data["periods"]) == 5
    assert data["signal"]["harmonics"] == 3
    assert data["signal"]["highest_frequency"] == pytest.approx(3 / data["period"])
    # a band-limited signal cannot reach the ideal one it derives from, at kappa = 2
    ideal = evaluate(paper_motor).mode("continuous-slip-slip")
    assert 0 < data["velocity"] < ideal.velocity


def test_a_two_sine_at_the_modes_period_by_default(paper_motor) -> None:  # type: ignore[no-untyped-def]
    spec = signal_spec(paper_motor, "two-sine")
    report = simulate_drive(paper_motor, "discrete-stick-slip", signal=spec)
    period = evaluate(paper_motor).mode("discrete-stick-slip").period
    assert report.simulation.period == pytest.approx(period, rel=1e-12)
    assert report.signal.parameters["ratio"] == 0.5
    assert report.signal.parameters["phase"] == pytest.approx(math.pi)


@pytest.fixture(scope="module")
def paper_study():  # type: ignore[no-untyped-def]
    return study(load_motor(PAPER_MOTOR), 5000.0, max_harmonics=8)


def test_each_fourier_candidate_derives_from_an_ideal_signal_of_period_n_over_f(
    paper_study,
) -> None:  # type: ignore[no-untyped-def]
    motor = paper_study.motor
    acc = motor.accelerations()
    for c in paper_study.fourier:
        assert c.frequency == pytest.approx(5000.0 / c.harmonics, rel=1e-12)
        assert bool(c.mode.slip_slip) == (c.kappa > 1)  # the mode's own kappa range
        a_r = c.kappa * float(acc.a0_plus)
        table = indicators(c.mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus)
        assert float(table.period) == pytest.approx(c.harmonics / 5000.0, rel=1e-9)
        assert c.ideal_velocity == pytest.approx(float(table.velocity), rel=1e-12)
    # each N is covered by one continuous and at least one discrete mode
    for n in range(1, 9):
        continuous = [c for c in paper_study.fourier if c.harmonics == n and c.mode.continuous]
        assert len(continuous) == 1


def test_the_candidates_of_a_mode_by_its_name(paper_study) -> None:  # type: ignore[no-untyped-def]
    """Study.of("continuous-slip-slip"), the mode as the JSON names it, found no
    candidate: it compared the name with the Mode by identity."""
    by_mode = paper_study.of(Mode.CONTINUOUS_SLIP_SLIP)
    assert by_mode
    assert paper_study.of("continuous-slip-slip") == by_mode
    with pytest.raises(ValueError, match="continuous-slipslip"):
        paper_study.of("continuous-slipslip")


def test_progress_names_each_candidate_before_it_is_simulated(paper_study) -> None:  # type: ignore[no-untyped-def]
    told: list[str] = []
    again = study(paper_study.motor, 5000.0, max_harmonics=8, progress=told.append)
    expected = [f"{c.mode.label}, {c.harmonics} of 8 harmonics" for c in paper_study.fourier]
    assert told == [*expected, "the two-sine search"]
    assert again.to_dict() == paper_study.to_dict()


def test_a_study_point_is_what_simulate_gives(paper_study) -> None:  # type: ignore[no-untyped-def]
    point = next(
        c for c in paper_study.fourier if c.mode is Mode.CONTINUOUS_SLIP_SLIP and c.harmonics == 2
    )
    spec = signal_spec(paper_study.motor, "fourier", harmonics=2)
    report = simulate_drive(paper_study.motor, point.mode, kappa=point.kappa, signal=spec)
    assert report.simulation.velocity == pytest.approx(point.velocity, rel=1e-12)
    assert report.simulation.startup_periods() == point.startup_periods


def test_the_part_ii_findings_for_the_paper_motor(paper_study) -> None:  # type: ignore[no-untyped-def]
    """Part II of the paper reports that band-limited signals reach high velocity in
    slip-slip operation, and that two superposed sinusoids were fastest."""
    fastest = paper_study.best("velocity")
    assert fastest is paper_study.two_sine
    fourier = best(paper_study.fourier, "velocity")
    assert fourier is not None
    assert fourier.observed_mode.slip_slip
    # a pure sine (N = 1) is symmetric: no headway on a level rod
    assert all(c.velocity == 0.0 for c in paper_study.fourier if c.harmonics == 1)


def test_a_pure_sine_on_a_level_rod_gets_nowhere_at_any_limit(paper_motor) -> None:  # type: ignore[no-untyped-def]
    """Both N = 1 candidates are the same sine, which on a level rod makes no headway by
    symmetry (the mirrored motion, half a period on, is as much a solution). At 70 kHz
    the one of discrete slip-slip came out at 1.4e-12 m/s, rounding beside the rod's
    5.5 m/s, with a start-up of 1 period and a mode observed; the study named it the
    fastest of the two and, in the whole study, the quickest start-up."""
    result = study(paper_motor, 70e3, max_harmonics=1, two_sine=False)
    assert [c.mode for c in result.fourier] == [Mode.DISCRETE_SLIP_SLIP, Mode.CONTINUOUS_SLIP_SLIP]
    for c in result.fourier:
        assert (c.velocity, c.smoothness, c.observed_mode) == (0.0, 0.0, None)
        assert (c.startup_periods, c.startup_time) == (None, None)
    assert all(result.best(criterion) is None for criterion in ("velocity", "startup"))
    rows = [line for line in render_study_table(result).splitlines() if line.startswith("1 ")]
    assert len(rows) == 2
    assert all(row.endswith("none: it gets nowhere") for row in rows)


def test_signals_that_all_drive_the_slider_down_the_rod_are_not_said_to_drive_none() -> None:
    """A vertical rod whose sliding friction barely exceeds the slider's weight (a_d+ =
    0.001 m/s² up): the sine at F drives the slider down at 157 mm/s, so no signal
    climbs and none is best. The summary said 'none drives the slider' of signals
    that drive it fast, the wrong way."""
    lift = parse_motor(
        "name: barely climbs\nrod_mass: 2 g\nslider_mass: 5 g\nstroke: 25 um\n"
        "contact_force: 0.245275 N\nfriction: {dynamic: 0.2, static: 0.3}\n"
        "orientation: 90 deg\n"
    )
    result = study(lift, 2000.0, max_harmonics=1, two_sine=False)
    assert result.fourier
    assert all(c.velocity < -0.1 for c in result.fourier)
    table = render_study_table(result)
    for title in ("fastest:", "quickest start-up:", "smoothest:"):
        assert f"{title:<19}none drives the slider forward" in table.splitlines()


def test_no_candidate_reports_a_harmonic_above_the_limit() -> None:
    # 2 kHz / 5 as 1 / (5 / 2 kHz) is 400.00000000000006 Hz, and its fifth harmonic
    # 2000.0000000000002 Hz, above the limit the study was asked to keep
    motor = load_motor(PAPER_MOTOR.parent / "vertical-lift.yaml")
    result = study(motor, 2000.0, direction="negative", max_harmonics=10, two_sine=False)
    assert result.fourier
    for entry in result.to_dict()["candidates"]:
        assert entry["highest_frequency"] == 2000.0
        assert entry["frequency"] == 2000.0 / entry["harmonics"]
    rows = render_study_csv(result).splitlines()[1:]
    assert all(row.split(",")[4] == "2000.0" for row in rows)


def _holds_the_rounding_note(table: str) -> bool:
    """The rounding note's lines, in order, each within 80 columns."""
    lines = table.splitlines()
    at = lines.index(ROUNDING_NOTE[0]) if ROUNDING_NOTE[0] in lines else -1
    return (
        at >= 0
        and lines[at : at + len(ROUNDING_NOTE)] == list(ROUNDING_NOTE)
        and all(len(line) <= 80 for line in ROUNDING_NOTE)
    )


def test_the_study_table_says_where_kappa_is_past_what_rounding_allows(paper_study) -> None:  # type: ignore[no-untyped-def]
    # at 1 MHz the pure sine's kappa is 1.6e6, where simulate says rounding grows
    fast = study(load_motor(PAPER_MOTOR), 1e6, max_harmonics=1, two_sine=False)
    assert max(c.kappa for c in fast.fourier if c.kappa is not None) > PRECISE_KAPPA
    assert _holds_the_rounding_note(render_study_table(fast))
    assert ROUNDING_NOTE[0] not in render_study_table(paper_study)


def test_the_study_table_says_so_where_the_two_sine_alone_is_past_it() -> None:
    # a slider barely pressed (a0+ = 0.0083 m/s²): at 1 GHz every Fourier candidate's
    # kappa is beyond the 1e12 the tool takes, and the two-sine's peak rod acceleration
    # is 3e16 times a0+, where its v̄∞ is rounding (the search's own value was 1.8 times
    # the one shown); the table said nothing of it
    motor = parse_motor(PAPER_TEXT.replace("contact_force: 1 N", "contact_force: 0.0138 N"))
    fast = study(motor, 1e9, max_harmonics=1)
    assert not fast.fourier
    assert fast.two_sine is not None
    assert _holds_the_rounding_note(render_study_table(fast))


def test_simulate_says_so_where_a_two_sine_of_its_own_frequency_is_past_it(
    paper_motor: Motor,
) -> None:
    """A two-sine of a frequency of its own has no kappa, and simulate's table left the
    note out however fast the rod: at 500 kHz (ratio 1e6) its peak rod acceleration is
    4e6 times a0+, and at 1 GHz, 8.4e12, where v̄∞ was 2.6e-5 from the median of the
    rod's velocity it must equal (a_d+ = -a_d-, and the slider's swing of a_d+ T is
    1e-12 of the rod's). As the study does, the two-sine's kappa is its peak rod
    acceleration over a0+; a slower one has no note."""
    a0_plus = float(paper_motor.accelerations().a0_plus)
    for frequency, past in ((5e5, True), (2500.0, False)):
        spec = signal_spec(paper_motor, "two-sine", ratio=1e6, frequency=frequency)
        report = simulate_drive(paper_motor, Mode.CONTINUOUS_SLIP_SLIP, signal=spec)
        assert (report.signal.peak_acceleration() > PRECISE_KAPPA * a0_plus) is past
        assert _holds_the_rounding_note(render_simulation_table(report)) is past


def test_the_two_sine_found_is_a_local_optimum(paper_motor) -> None:  # type: ignore[no-untyped-def]
    acc = paper_motor.accelerations()
    ratio, phase, speed = best_two_sine(25e-6, 2500.0, acc)
    # 16 directions, not only along the axes: v̄∞ has diagonal ridges in ratio and phase,
    # on which a search moving along the axes stalls 0.2 % short (88.92 for 89.07 mm/s)
    for k in range(16):
        turn = 2.0 * math.pi * k / 16
        for reach in (1e-3, 1e-2):
            near = (ratio * (1 + reach * math.cos(turn)), phase + reach * math.sin(turn))
            neighbour = periodic_motion(two_sine_signal(25e-6, 2500.0, *near), acc)
            # 1e-10: the search stops where v̄∞ varies by 1e-12 relative over its simplex
            assert neighbour.velocity <= speed * (1 + 1e-10), (k, reach)


@pytest.mark.parametrize(
    ("motor_name", "limit", "ratios", "phases"),
    [
        # the paper's motor at 5 kHz, the README's example: v̄∞ 89.07 mm/s
        ("hunstig2013.yaml", 5000.0, (0.24, 0.26), (-176.0, -171.0)),
        # an inclined motor, where a search along the axes fell 2 % short (18.05 for 18.42 mm/s)
        ("vertical-lift.yaml", 1651.0, (0.33, 0.38), (-163.0, -156.0)),
    ],
)
def test_the_two_sine_search_beats_a_dense_grid_around_its_optimum(
    motor_name: str, limit: float, ratios: tuple[float, float], phases: tuple[float, float]
) -> None:
    # an independent computation: every signal of a 21 x 21 grid over the region of the
    # optimum (found by a dense search over ratios 0.05..100 and all phases,
    # benchmarks/two_sine_search.py) is simulated; none may be faster than what was found
    motor = load_motor(PAPER_MOTOR.parent / motor_name)
    acc, stroke = motor.accelerations(), float(motor.stroke)
    ratio, phase, speed = best_two_sine(stroke, 0.5 * limit, acc)
    dense = max(
        periodic_motion(two_sine_signal(stroke, 0.5 * limit, r, math.radians(p)), acc).velocity
        for r in np.linspace(*ratios, 21)
        for p in np.linspace(*phases, 21)
    )
    assert ratios[0] < ratio < ratios[1]
    assert phases[0] < math.degrees(phase) < phases[1]
    assert dense <= speed * (1 + 1e-10)  # as above: what the search's tolerance allows
    # the ridge is narrow: the grid's crest lies below it by 0.15 % (paper's motor), 0.09 %
    assert speed <= dense * (1 + 1e-2)


def test_the_two_sine_search_keeps_its_ratios_where_a_plain_sine_is_fastest() -> None:
    # downhill, a sine at F beats every two-sine; the ratio rises towards it up to the
    # search's bound of 100, where the search ended (it once walked to A_2/A_1 = 251 and
    # on, for minutes)
    motor = load_motor(PAPER_MOTOR.parent / "vertical-lift.yaml")
    found = study(motor, 569.0, direction="negative", max_harmonics=1)
    pair = found.two_sine
    assert pair is not None
    assert pair.ratio == pytest.approx(TWO_SINE_RATIO_RANGE[1], rel=1e-12)
    # within the range itself, not above it by rounding (tan(atan(100)) is 100.000000000001)
    assert TWO_SINE_RATIO_RANGE[0] <= pair.ratio <= TWO_SINE_RATIO_RANGE[1]
    sine = max(c.velocity for c in found.fourier if c.harmonics == 1)
    # the fundamental at 1 % of the second harmonic's amplitude costs 0.6 % of v̄∞
    assert 0.99 * sine < pair.velocity < sine
    assert found.best() is not pair


def _candidate(velocity: float, startup: float | None, smoothness: float) -> Candidate:
    return Candidate(
        "fourier",
        Mode.CONTINUOUS_SLIP_SLIP,
        2,
        1000.0,
        2.0,
        velocity,
        None if startup is None else 1,
        startup,
        smoothness,
        0.0,
        Mode.CONTINUOUS_SLIP_SLIP,
        1.0,
    )


def test_best_breaks_ties_by_the_next_criteria() -> None:
    a, b, c = (
        _candidate(1.0, 3e-3, 2.0),
        _candidate(1.0 + 1e-12, 2e-3, 1.0),
        _candidate(0.5, 1e-3, 9.0),
    )
    assert best([a, b, c], "velocity") is b  # a tie on velocity: the quicker start-up
    assert best([a, b, c], "startup") is c
    assert best([a, b, c], "smoothness") is c
    assert best([_candidate(0.0, None, 0.0)], "velocity") is None  # no headway, no winner


@pytest.mark.parametrize(
    ("criterion", "offer"),
    [
        ("speed", ""),
        ("Velocity", "; did you mean 'velocity'\\?"),  # offered the criterion it means
        ("start-up", "; did you mean 'startup'\\?"),
        ("smooth", "; did you mean 'smoothness'\\?"),
        ("", ""),
    ],
)
def test_best_refuses_a_criterion_it_does_not_know(paper_study, criterion: str, offer: str) -> None:  # type: ignore[no-untyped-def]
    """A misspelt criterion fell through to the start-up time: best("speed") named the
    quickest start-up (continuous stick-slip, N = 6), not the fastest (the two-sine)."""
    with pytest.raises(
        InputError, match=rf"^criterion: '.*' is not one of velocity, startup, smoothness{offer}$"
    ):
        paper_study.best(criterion)
    with pytest.raises(InputError, match="is not one of velocity, startup, smoothness"):
        best(paper_study.candidates, criterion)


def test_study_json_csv_and_table(paper_study) -> None:  # type: ignore[no-untyped-def]
    data = json.loads(json.dumps(paper_study.to_dict()))
    assert data["max_frequency"] == 5000.0
    assert data["candidates"][data["best"]["velocity"]]["signal"] == "two-sine"
    assert len(data["candidates"]) == len(paper_study.candidates)
    csv_lines = render_study_csv(paper_study).splitlines()
    assert csv_lines[0].startswith("signal,mode,harmonics,frequency")
    assert len(csv_lines) == 1 + len(paper_study.candidates)
    table = render_study_table(paper_study)
    assert "Fourier series of the continuous slip-slip signal:" in table
    assert "fastest:           two-sine at 2500 Hz" in table
    # the column 'ideal' has no room for a unit in its header: the line that explains it
    # gives it, as the header of v̄∞ does
    assert "ideal: v̄∞ [mm/s] of the ideal signal of the same period" in table
    # 80 columns, but for the first line, which names the file by its path
    assert max(len(line) for line in table.splitlines()[1:]) <= 80


def test_the_header_says_the_paper_start_up_is_against_its_own_steady_value(  # type: ignore[no-untyped-def]
    paper_study,
) -> None:
    # continuous slip-slip, N = 2: its steady (v_max + v_min)/2 is 0.85 % above v̄∞, so a
    # period's reaches 0.99·v̄∞ at period 15 but 0.99 of that steady value at 17, which
    # the table shows; the header said "start-up to 0.99·v̄∞ by (v_max + v_min)/2"
    (c,) = [c for c in paper_study.of("continuous-slip-slip") if c.harmonics == 2]
    spec = signal_spec(paper_study.motor, "fourier", harmonics=2)
    sim = simulate_drive(
        paper_study.motor, "continuous-slip-slip", kappa=c.kappa, signal=spec
    ).simulation
    by_velocity = int(np.argmax(sim.paper_mean_velocity >= 0.99 * sim.velocity)) + 1
    assert (by_velocity, c.startup_periods) == (15, 17)
    header = render_study_table(paper_study).split("\n\n")[0]
    assert "0.99·v̄∞ by (v_max + v_min)/2" not in header
    assert "start-up to 0.99 times the steady (v_max + v_min)/2" in header
    exact = dataclasses.replace(paper_study, startup_criterion="exact")
    assert "start-up to 0.99·v̄∞ by displacement / T;" in render_study_table(exact)


def test_the_table_says_how_many_signals_do_not_drive_the_slider_forward(  # type: ignore[no-untyped-def]
    paper_study,
) -> None:
    """The best leave out the signals of v̄∞ <= 0, as simulate says of one, but the table
    said nothing of it: a pure sine that gets nowhere (0) and, on the vertical lift, the
    slip-slip signals of N = 1 that run it down at 57 mm/s beside a 'smoothest' of ς 0.93
    where theirs is 4.755."""
    still = [c for c in paper_study.candidates if c.velocity <= 0.0]
    assert len(still) == 2  # the pure sines, N = 1, of both slip-slip modes
    table = render_study_table(paper_study)
    note = (
        "v̄∞ ≤ 0: 2 of the signals above do not drive the slider in the positive\n"
        "direction; the best below are of those that do\n\nfastest:"
    )
    assert note in table
    moving = dataclasses.replace(paper_study, fourier=paper_study.fourier[1:2])
    assert "v̄∞ ≤ 0" not in render_study_table(moving)
    # where none does, not that the best are of those that do, above three 'none drives'
    none = dataclasses.replace(paper_study, fourier=tuple(still), two_sine=None)
    assert (
        "v̄∞ ≤ 0: none of the signals above drives the slider in the positive\n"
        "direction\n\nfastest:           none drives the slider forward\n"
    ) in render_study_table(none)


def _kappa_velocity(c: Candidate) -> list[str]:
    """The table's κ and v̄∞ cells of a candidate."""
    return ["-" if c.kappa is None else kappa_text(c.kappa, 4), significant(c.velocity * 1e3)]


def test_a_start_up_longer_than_the_periods_simulated_is_said_so(  # type: ignore[no-untyped-def]
    paper_motor, paper_study, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Simulated for 8 periods only, the candidates whose start-up takes longer show
    '> 8' periods and '> 8 T' in the table (they showed '-', as a slider that does not
    move does), and null in JSON; the rest show what the whole study does."""
    from calc import simulation

    def brief(*args, **kwargs):  # type: ignore[no-untyped-def]
        return simulation.simulate_startup(*args, **kwargs, max_periods=8)

    monkeypatch.setattr("calc.study.simulate_startup", brief)
    short = study(paper_motor, 5000.0, max_harmonics=6)
    whole = {(c.signal, c.mode, c.harmonics): c for c in paper_study.candidates}
    table = render_study_table(short).splitlines()
    longer = 0
    for c in short.candidates:
        full = whole[(c.signal, c.mode, c.harmonics)]
        assert c.velocity == full.velocity  # the steady state needs no start-up
        if full.startup_periods is None:
            expected = ("-", "-")
        elif full.startup_periods > 8:
            assert c.to_dict()["startup_periods"] is None
            expected = ("> 8", f"> {significant(8e6 / c.frequency)}")
            longer += 1
        else:
            expected = (str(full.startup_periods), significant(full.startup_time * 1e6))
        assert _startup_cells(c) == expected
        cells = [re.split(r"\s{2,}", line.strip()) for line in table]  # two spaces apart
        shown = [r[4:6] for r in cells if r[:3] == [str(c.harmonics), *_kappa_velocity(c)]]
        assert shown == [list(expected)]
    assert longer >= 3


def test_bad_study_arguments(paper_motor) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InputError, match="must be positive"):
        study(paper_motor, -1.0)
    with pytest.raises(InputError, match="at least 1"):
        study(paper_motor, 5000.0, max_harmonics=0)


def test_the_mode_signal_follows_the_direction(paper_motor) -> None:  # type: ignore[no-untyped-def]
    tilted = paper_motor.replace(orientation="30 deg")
    report = simulate_drive(tilted, "continuous-stick-slip", direction="negative")
    acc = tilted.accelerations("negative")
    expected = ideal_signal(
        Mode.CONTINUOUS_STICK_SLIP,
        25e-6,
        float(acc.a0_plus),
        float(acc.ad_plus),
        float(acc.ad_minus),
    )
    assert report.simulation.period == pytest.approx(expected.period, rel=1e-12)


MOTOR_FILES = sorted(PAPER_MOTOR.parent.glob("*.yaml"))
SHORTEST_CASES = [
    (path, mode, kappa)
    for path in MOTOR_FILES
    for mode in Mode
    for kappa in ((0.01, 1.0) if not mode.slip_slip else (1.5, 1e3, 1e6))
]


@pytest.mark.parametrize(("path", "mode", "kappa"), SHORTEST_CASES)
def test_the_shortest_pullback_is_resolved(path, mode: Mode, kappa: float) -> None:  # type: ignore[no-untyped-def]
    """At the shortest pull-back the motion is still resolved: the signal has no jumps
    (rounding taken for a pull-back made 50 ps one 'infinite'), a discrete mode's slider
    comes to rest (at 4 ps it did not: a traceback), and v̄∞ is near table 2's, which
    the pull-back approaches as it shortens: by 1e-4 at most (measured up to 6.7e-5
    over these cases, the difference of a braking at 1e9 a_R from an instantaneous
    one). Shorter is refused."""
    motor = load_motor(path)
    acc = motor.accelerations("positive")
    shortest = shortest_pullback(float(motor.stroke), kappa * float(acc.a0_plus))
    spec = signal_spec(motor, "pullback", pullback_time=shortest)
    report = simulate_drive(motor, mode, kappa=kappa, signal=spec)
    assert len(report.signal.jumps()) == 0
    assert "(pull-back: infinite)" not in render_simulation_table(report)
    a_r = kappa * float(acc.a0_plus)
    table = indicators(mode, float(motor.stroke), a_r, float(acc.ad_plus), float(acc.ad_minus))
    assert report.simulation.velocity == pytest.approx(float(table.velocity), rel=1e-4)
    too_short = signal_spec(motor, "pullback", pullback_time=shortest * (1 - 1e-9))
    with pytest.raises(InputError, match=r"is too short for .* give at least"):
        simulate_drive(motor, mode, kappa=kappa, signal=too_short)


def test_a_slider_that_does_not_come_to_rest_is_a_clear_error(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Far beyond PRECISE_KAPPA (kappa 1e9), the dwell of a discrete mode was seen not to
    end in a few cases; that is said, not raised as a RuntimeError."""
    import calc.study

    def no_rest(*args: object) -> float:
        raise RuntimeError("the slider does not come to rest after the pull-back")

    monkeypatch.setattr(calc.study, "discrete_dwell", no_rest)
    motor = load_motor(PAPER_MOTOR)
    spec = signal_spec(motor, "pullback", pullback_time=20e-6)
    with pytest.raises(InputError, match="does not come to rest at kappa = 2, where double"):
        simulate_drive(motor, Mode.DISCRETE_SLIP_SLIP, kappa=2.0, signal=spec)


@pytest.mark.parametrize("amplitude", [30e-6, 1e300])
def test_an_amplitude_above_the_stroke_leaves_it(amplitude: float) -> None:
    """A_1 above the stroke cannot fit (a signal within 0..x_R,max has a fundamental of
    at most 2/pi x_R,max); at 1e300 m sampling the signal overflowed and took all the
    memory."""
    motor = load_motor(PAPER_MOTOR)
    with pytest.raises(
        InputError,
        match=r"leaves the stroke: A_1 = .* µm is more than the stroke of 25 µm; the largest "
        r"A_1 that fits is 9\.6225 µm$",
    ):
        signal_spec(motor, "two-sine", amplitude=amplitude)
    # the same largest A_1 as for an amplitude below the stroke that leaves it
    with pytest.raises(InputError, match=r"the largest A_1 that fits is 9\.6225 µm$"):
        simulate_drive(
            motor, Mode.CONTINUOUS_SLIP_SLIP, signal=signal_spec(motor, "two-sine", amplitude=20e-6)
        )


@pytest.mark.parametrize(
    ("periods", "flaw"),
    [(0, "0 is out of range"), (-1, "-1 is out of range"), (10**9, "1000000000 is out of range"),
     (2.5, "2.5 is not a whole number"), ("3", "'3' is not a whole number")],
)  # fmt: skip
def test_periods_shown_out_of_range_are_an_input_error(paper_motor, periods, flaw: str) -> None:  # type: ignore[no-untyped-def]
    """periods=0 showed no period, -1 all but the last (and its trajectory was a numpy
    ValueError), 2.5 a TypeError from a slice, 10**9 claimed more than were simulated."""
    with pytest.raises(
        InputError, match=f"^periods: {flaw}; at least 1 and at most 100,000 periods$"
    ):
        simulate_drive(paper_motor, "continuous-slip-slip", periods=periods)
    assert (
        len(simulate_drive(paper_motor, "continuous-slip-slip", periods=3).to_dict()["periods"])
        == 3
    )


def test_study_arguments_as_simulate_takes_them(paper_motor) -> None:  # type: ignore[no-untyped-def]
    """max_harmonics had no upper bound in Python (1000 ran for minutes, where the README
    and --max-harmonics say at most 100) and 2.5 was a TypeError from range(); a float32
    limit was computed in float32, 0.0904 m/s for the two-sine signal instead of 0.0889."""
    with pytest.raises(
        InputError,
        match=r"^max_harmonics: 101 is out of range; at least 1 and at most 100 harmonics$",
    ):
        study(paper_motor, 5000.0, max_harmonics=101)
    with pytest.raises(InputError, match=r"^max_harmonics: 2\.5 is not a whole number"):
        study(paper_motor, 5000.0, max_harmonics=2.5)
    with pytest.raises(InputError, match=r"^max_frequency: '5 kHz' is not a number"):
        study(paper_motor, "5 kHz")
    with pytest.raises(InputError, match=r"^max_frequency: inf Hz: must be finite$"):
        study(paper_motor, math.inf)
    single = study(paper_motor, np.float32(5000.0), max_harmonics=2)
    double = study(paper_motor, 5000.0, max_harmonics=2)
    assert single.to_dict() == double.to_dict()
    assert type(single.best("velocity").frequency) is float


def test_a_frequency_limit_of_any_real_type_is_taken(paper_motor) -> None:  # type: ignore[no-untyped-def]
    """max_frequency refused a Decimal and a 0-d array as 'not a number', where kappa and
    q take them, and an int beyond double precision was an OverflowError."""
    from decimal import Decimal

    with pytest.raises(InputError, match=r"^max_frequency: inf Hz: must be finite$"):
        study(paper_motor, 10**400)  # type: ignore[arg-type]
    for limit in (Decimal("5000"), np.array(5000.0)):
        found = study(paper_motor, limit, max_harmonics=1, two_sine=False)  # type: ignore[arg-type]
        assert type(found.max_frequency) is float
        assert found.max_frequency == 5000.0


@pytest.mark.parametrize("phase", [-math.pi, -math.pi + 1e-9, math.pi])
def test_the_phase_of_a_half_turn_reads_180_degrees(paper_study, phase: float) -> None:  # type: ignore[no-untyped-def]
    """-180° and 180° are one phase; the search's result fell on either by its last bits
    (math.remainder gives both), and the table showed -180° for one version of the code
    and 180° for the next."""
    pair = dataclasses.replace(paper_study.two_sine, phase=phase)
    table = render_study_table(dataclasses.replace(paper_study, two_sine=pair))
    assert "φ = 180°, the fastest found:" in table


@pytest.mark.parametrize(
    ("phase", "shown"), [(-math.pi, "180"), (math.radians(-0.04539), "-0.04539"), (-0.0, "0")]
)
def test_the_figure_gives_the_two_sine_as_the_table_does(
    paper_study, phase: float, shown: str
) -> None:  # type: ignore[no-untyped-def]
    """The figure's legend rounded φ to whole degrees on its own: -180° for the half turn
    the table gives as 180°, and -0° for the -0.045° of a steep rod's two-sine."""
    from calc.simulation_plots import study_figure

    pair = dataclasses.replace(paper_study.two_sine, phase=phase)
    result = dataclasses.replace(paper_study, two_sine=pair)
    table = render_study_table(result)
    labels = study_figure(result).axes[0].get_legend_handles_labels()[1]
    said = f"A₂/A₁ = {pair.ratio:.4g}, φ = {shown}°"
    assert f"two-sine, {said}" in labels
    assert f"A_2/A_1 = {pair.ratio:.4g}, φ = {shown}°, the fastest found:" in table


def test_the_figure_shows_the_ideal_value_of_a_mode_of_one_n() -> None:
    """The ideal signals were dashed lines with no marker: of a mode with one N (the
    focus drive's continuous slip-slip at 4 kHz, N = 1 only, ideal 42.2 mm/s) the figure
    drew nothing, though it set the axis to hold the value."""
    from calc.simulation_plots import study_figure

    result = study(load_motor(PAPER_MOTOR.parent / "focus-drive.yaml"), 4000.0, max_harmonics=1)
    alone = [c for c in result.fourier if c.mode is Mode.CONTINUOUS_SLIP_SLIP]
    assert len(alone) == 1
    ideal = alone[0].ideal_velocity * 1e3
    drawn = [
        line
        for line in study_figure(result).axes[0].get_lines()
        if list(line.get_xdata()) == [1] and list(line.get_ydata()) == [ideal]
    ]
    assert len(drawn) == 1
    assert drawn[0].get_marker() not in ("None", None, "", " ")


def test_the_figure_labels_many_harmonics_legibly(paper_study) -> None:  # type: ignore[no-untyped-def]
    """--max-harmonics takes up to 100, and the figure put a tick at every N: at 40 already
    their labels ran together on the 8-inch axis ("10111213…")."""
    from calc.simulation_plots import study_figure

    last = max(paper_study.fourier, key=lambda c: c.harmonics)
    more = tuple(dataclasses.replace(last, harmonics=n) for n in range(9, 101))
    many = dataclasses.replace(paper_study, fourier=paper_study.fourier + more)
    figure = study_figure(many)
    figure.canvas.draw()
    axes = figure.axes[0]
    shown = [t for t in axes.get_xticks() if axes.get_xlim()[0] <= t <= axes.get_xlim()[1]]
    assert 5 <= len(shown) <= 21  # 100 before
    assert all(float(t).is_integer() for t in shown)
    assert min(shown) >= 1  # no N = 0 on the axis, which starts at N = 1
    few = study_figure(paper_study).axes[0]
    assert list(few.get_xticks()) == list(range(1, 9))  # up to 20: every N


@pytest.mark.parametrize(
    ("slider_mass", "contact_force", "frequency", "unit"),
    [("1e-9 kg", "1 N", 5e6, "m/s"),  # v̄∞ up to 78.5 m/s, which read 78500 mm/s
     ("6 g", "0.0589 N", 20.0, "µm/s")],  # 513 µm/s at most, which read 0.513 mm/s
)  # fmt: skip
def test_the_figure_gives_velocities_in_the_unit_they_read_1_to_999_in(
    slider_mass: str, contact_force: str, frequency: float, unit: str
) -> None:
    """The velocity axis was in mm/s whatever the motor: a 1e-9 kg slider's ticks read 0
    to 120000, where the simulation's figure of the same motor reads m/s."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from calc.simulation_plots import study_figure

    text = PAPER_TEXT.replace("slider_mass: 1.4 g", f"slider_mass: {slider_mass}")
    motor = parse_motor(text.replace("contact_force: 1 N", f"contact_force: {contact_force}"))
    figure = study_figure(study(motor, frequency, max_harmonics=2, two_sine=False))
    FigureCanvasAgg(figure).draw()
    axes = figure.axes[0]
    assert axes.get_ylabel() == f"v̄∞ [{unit}]"
    low, high = axes.get_ylim()
    ticks = [t for t in axes.get_yticks() if low <= t <= high]
    assert 1.0 <= max(abs(t) for t in ticks) < 1000.0


def test_large_smoothness_is_written_as_kappa_is(paper_study) -> None:  # type: ignore[no-untyped-def]
    """ς∞ of 2e4 (slip-slip far above the motor's frequencies) reads 2.102e4 like the κ
    beside it, not 2.102e+04: two columns fewer in a table that grows past 80 at 1 MHz."""
    pair = dataclasses.replace(paper_study.two_sine, smoothness=21020.3)
    table = render_study_table(dataclasses.replace(paper_study, two_sine=pair))
    assert "2.102e4" in table.split()
    assert "e+" not in table


def test_a_signal_option_of_no_signal_is_a_type_error(paper_motor: Motor) -> None:
    """A misspelt option (harmonic=3) ended in a bare StopIteration, with no message: the
    search for the signal the option belongs to found none."""
    with pytest.raises(TypeError, match=r"argument 'harmonic'; did you mean 'harmonics'\?"):
        signal_spec(paper_motor, "fourier", harmonic=3)


@pytest.mark.parametrize(
    ("options", "message"),
    [({"harmonics": 3.0}, "--harmonics: 3.0 is not a whole number; the Fourier series needs"),
     ({"harmonics": "3"}, "--harmonics: '3' is not a whole number"),
     ({"harmonics": True}, "--harmonics: True is not a whole number"),
     ({"harmonics": 3, "ratio": "x"}, "--ratio: 'x' is not a number")],
)  # fmt: skip
def test_a_signal_option_that_is_no_number_is_an_input_error(
    paper_motor: Motor, options: dict[str, object], message: str
) -> None:
    """harmonics=3.0 was taken, to fail in the simulation with numpy's TypeError ('expected
    a sequence of integers'), and harmonics='3' failed with '<=' not supported."""
    with pytest.raises(InputError, match=f"^{re.escape(message)}"):
        signal_spec(paper_motor, "fourier", **options)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kind", "options", "message"),
    [("pullback", {"pullback_time": math.nan}, "--pullback-time: nan is not a finite number; give"),
     ("two-sine", {"phase": math.inf}, "--phase: inf is not a finite number; give one in radians"),
     ("two-sine", {"phase": np.float64(math.nan)}, "--phase: nan is not a finite number"),
     ("two-sine", {"amplitude": math.nan}, "--amplitude: nan is not a finite number"),
     ("two-sine", {"frequency": -math.inf}, "--frequency: -inf is not a finite number"),
     ("two-sine", {"ratio": Decimal("NaN")}, "--ratio: nan is not a finite number")],
)  # fmt: skip
def test_a_signal_option_that_is_not_finite_is_an_input_error(
    paper_motor: Motor, kind: str, options: dict[str, object], message: str
) -> None:
    """A nan pull-back time was taken and ended the simulation in an IndexError, and a
    nan or infinite phase or a nan amplitude sampled the signal until memory ran out."""
    with pytest.raises(InputError, match=f"^{re.escape(message)}"):
        signal_spec(paper_motor, kind, **options)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kind", "options", "message"),
    [("pullback", {"pullback_time": Measured(5e3, "kHz", 1e3, "5")},
      "--pullback-time: '5 kHz' is a frequency; expected a time such as '2 ms'"),
     ("two-sine", {"amplitude": Measured(0.01, "g", 1e-3, "10")},
      "--amplitude: '10 g' is a mass; expected a length such as '25 um'"),
     ("two-sine", {"phase": Measured(0.09, "mm", 1e-3, "90")},
      "--phase: '90 mm' is not an angle; expected an angle such as '0 deg'"),
     ("two-sine", {"ratio": Measured(2.5e-4, "mm", 1e-3, "0.25")},
      "--ratio: '0.25 mm' has a unit; give A_2/A_1, such as 0.5")],
)  # fmt: skip
def test_a_signal_option_of_another_kind_is_an_input_error(
    paper_motor: Motor, kind: str, options: dict[str, object], message: str
) -> None:
    """A calc.units.Measured is a float, so one of another kind was taken at its SI value:
    a pull-back time of '5 kHz' as 5000 s, an amplitude of '10 g' as 10 m."""
    with pytest.raises(InputError, match=f"^{re.escape(message)}$"):
        signal_spec(paper_motor, kind, **options)  # type: ignore[arg-type]
    phase = signal_spec(
        paper_motor, "two-sine", ratio=0.25, phase=Measured(math.pi / 2, "deg", math.pi / 180, "90")
    )
    assert phase.phase == math.pi / 2  # one of its kind, at its SI value


def test_a_frequency_limit_of_another_kind_is_an_input_error(paper_motor: Motor) -> None:
    """study(motor, motor.actuator.max_acceleration) simulated for a limit of 3000 Hz."""
    acceleration = Measured(3000.0, "m/s^2", 1.0, "3000")
    message = "max_frequency: '3000 m/s^2' is an acceleration; expected a frequency such as '5 kHz'"
    with pytest.raises(InputError, match=f"^{re.escape(message)}$"):
        study(paper_motor, acceleration)


def test_a_signal_option_of_numpy_or_decimal_is_taken(paper_motor: Motor) -> None:
    from decimal import Decimal

    spec = signal_spec(paper_motor, "two-sine", ratio=Decimal("0.25"), phase=np.float64(3.0))
    assert (spec.ratio, spec.phase) == (0.25, 3.0)
    assert signal_spec(paper_motor, "fourier", harmonics=np.int64(3)).harmonics == 3


def test_a_limit_of_megahertz_is_written_as_the_table_writes_numbers() -> None:
    """'1e9 Hz', not Python's '1e+09 Hz': the figure's title and axis, and the table's
    line of the fastest two-sine ('two-sine at 5e+08 Hz')."""
    from calc.simulation_plots import study_figure

    motor = parse_motor(PAPER_TEXT.replace("contact_force: 1 N", "contact_force: 0.0138 N"))
    fast = study(motor, 1e9, max_harmonics=1)
    figure = study_figure(fast)
    texts = [figure.get_suptitle(), figure.axes[0].get_xlabel()]
    assert "above 1e9 Hz" in texts[0]
    assert "F = 1e9 Hz" in texts[1]
    assert "two-sine at 5e8 Hz" in render_study_table(fast)
    assert not any("e+" in text for text in [*texts, render_study_table(fast)])


def test_a_two_sine_that_moves_nothing_is_not_called_the_fastest() -> None:
    """The vertical lift upward at 300 Hz: no two-sine searched lifts the slider (v̄∞ = 0
    at every ratio and phase), and the table's header still said "the fastest found"
    above a row that gets nowhere."""
    result = study(load_motor(PAPER_MOTOR.parent / "vertical-lift.yaml"), 300.0, max_harmonics=1)
    assert result.two_sine is not None
    assert result.two_sine.velocity <= 0.0
    table = render_study_table(result)
    assert "the fastest found" not in table
    assert "°; none found drives the slider forward:\n2 " in table


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        (SignalSpec("fourier"), "--harmonics: the fourier signal needs the number of harmonics"),
        (SignalSpec("fourier", harmonics=0), "--harmonics: 0 is out of range"),
        (SignalSpec("fourier", harmonics=101), "--harmonics: 101 is out of range"),
        (SignalSpec("pullback"), "--pullback-time: the pullback signal needs the pull-back"),
        (SignalSpec("two-sine", ratio=-1.0), "--ratio: -1 is out of range"),
        (SignalSpec("two-sine", phase=math.nan), "--phase: nan is not a finite number"),
        (SignalSpec("ideal", harmonics=5), "--harmonics: applies to the fourier signal"),
        (SignalSpec("square"), "--signal: 'square' is not one of ideal, pullback"),  # type: ignore[arg-type]
        # named as given: not the text '5', nor 'x'y' quoted about its own quote
        (SignalSpec(5), "--signal: 5 is not one of ideal, pullback"),  # type: ignore[arg-type]
        (SignalSpec("x'y"), '--signal: "x\'y" is not one of ideal, pullback'),  # type: ignore[arg-type]
        # offered the type near it, as `inertia simulate --signal two_sine` is
        (
            SignalSpec("two_sine"),  # type: ignore[arg-type]
            "--signal: 'two_sine' is not one of ideal, pullback, fourier, two-sine; did you mean "
            "'two-sine'?",
        ),
    ],
    ids=[
        "no-harmonics",
        "0-harmonics",
        "101-harmonics",
        "no-pullback",
        "negative-ratio",
        "nan-phase",
        "harmonics-of-ideal",
        "unknown-type",
        "number-type",
        "quoted-type",
        "misspelt-type",
    ],
)
def test_a_signal_built_by_hand_is_checked_as_signal_spec_checks_one(
    spec: SignalSpec, message: str
) -> None:
    """simulate_drive takes a SignalSpec built by hand; one that signal_spec refuses is
    refused with its message (it failed on an assertion, simulated 101 harmonics or a
    negative ratio, and took an unknown type for the two-sine signal)."""
    motor = load_motor(PAPER_MOTOR)
    with pytest.raises(InputError) as raised:
        simulate_drive(motor, "discrete-stick-slip", signal=spec, periods=1)
    assert str(raised.value).startswith(message)


def test_a_signal_spec_is_simulated_as_it_was_made() -> None:
    """A spec of signal_spec, or the same built by hand, is simulated as given."""
    motor = load_motor(PAPER_MOTOR)
    made = signal_spec(motor, "fourier", harmonics=np.int64(3))
    for spec in (made, SignalSpec("fourier", harmonics=3)):
        report = simulate_drive(motor, "discrete-stick-slip", signal=spec)
        assert report.spec == made
        assert (
            report.simulation.signal.describe()
            == simulate_drive(
                motor, "discrete-stick-slip", signal=made
            ).simulation.signal.describe()
        )


def test_a_signal_value_changed_in_python_is_not_told_at_the_files_line() -> None:
    """A pull-back time changed by Motor.replace was told at the line of the file's own
    value (10 ns), which the variant does not have, or, where the file has no signal, at
    its drive section; it is now told as changed in Python, without a line, while a
    value of the file the variant keeps is still told at its line."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "  slip_slip_kappa: 2.0",
        "  slip_slip_kappa: 2.0\n  signal: {type: pullback, pullback_time: 10 ns}",
    )
    motor = parse_motor(text, "lab.yaml")
    line = next(n for n, row in enumerate(text.splitlines(), 1) if "pullback_time" in row)
    column = text.splitlines()[line - 1].index("10 ns") + 1
    kept = f"lab.yaml:{line}:{column}: drive.signal.pullback_time: 1e-8 s is too short for "
    for variant in (motor, motor.replace(rod_mass="3 g")):  # the file's 10 ns, at its place
        with pytest.raises(InputError) as raised:
            simulate_drive(variant, Mode.CONTINUOUS_SLIP_SLIP, kappa=4.0)
        assert str(raised.value).startswith(kept)
    drive = {"signal": {"type": "pullback", "pullback_time": "1 ns"}}
    no_signal = parse_motor(PAPER_MOTOR.read_text(encoding="utf-8"), "lab.yaml")
    for variant in (motor.replace(drive=drive), no_signal.replace(drive=drive)):
        with pytest.raises(InputError) as raised:
            simulate_drive(variant, Mode.CONTINUOUS_SLIP_SLIP, kappa=4.0)
        message = str(raised.value)
        assert message.startswith("drive.signal.pullback_time: 1e-9 s is too short for "), message
        assert message.endswith("; its value was changed in Python (Motor.replace)")


def test_a_slider_that_slips_is_not_shown_stuck_for_100_percent() -> None:
    """A pull-back of 0.4 s in discrete slip-slip (T = 0.9 ms ideal): the slider slips in
    the first 2.7 µs only and sticks for 99.9993 % of the period, which four digits showed
    as '100' beside the mode observed, stick-slip; it is shown with the digits that tell it
    from 100, in the steady line and each period's."""
    motor = load_motor(PAPER_MOTOR)
    spec = signal_spec(motor, "pullback", pullback_time=0.4)
    report = simulate_drive(motor, Mode.DISCRETE_SLIP_SLIP, signal=spec, periods=3)
    stuck = report.simulation.steady.stick_fraction
    assert 0.99999 < stuck < 0.999995
    table = render_simulation_table(report)
    assert re.search(r"stuck \[% of T\] +99\.999\n", table)
    assert re.search(r"\n 1 .* 99\.999\n", table)
    assert " 100\n" not in table


@pytest.mark.parametrize(
    ("mode", "options"),
    [
        ("continuous-slip-slip", {}),
        ("discrete-stick-slip", {"kind": "fourier", "harmonics": 5}),
        ("continuous-stick-slip", {"kind": "pullback", "pullback_time": 2e-5}),
    ],
)
def test_a_simulation_compares_by_value_and_stays_frozen_when_copied(
    paper_motor: Motor,
    mode: str,
    options: dict,  # type: ignore[type-arg]
) -> None:
    """A report equalled itself alone: two runs of one drive, and one unpickled (from a
    process pool) or deep-copied, were unequal, as its signal compared by identity; and
    its arrays took writes, which changed what its to_dict() said to every holder."""
    spec = signal_spec(paper_motor, **options) if options else None
    report = simulate_drive(paper_motor, mode, signal=spec)
    again = simulate_drive(paper_motor, mode, signal=spec)
    assert again == report
    assert hash(again.signal) == hash(report.signal)
    for copied in (pickle.loads(pickle.dumps(report)), copy.deepcopy(report)):
        assert copied == report
        assert copied.to_dict() == report.to_dict()
        sim = copied.simulation
        for array in (*sim.stats, *sim.segments):
            with pytest.raises(ValueError, match="read-only"):
                array[0] = 0
        # and so is the signal it simulated, whose edit changed ==, but not the pieces run
        signal = copied.signal
        defined = [getattr(signal, f.name) for f in dataclasses.fields(signal) if f.init]
        for array in (value for value in defined if isinstance(value, np.ndarray)):
            with pytest.raises(ValueError, match="read-only"):
                array[0] = 0
        with pytest.raises(TypeError):
            signal.parameters["kappa"] = 0  # type: ignore[index]
    other = simulate_drive(paper_motor, mode, signal=spec, q=0.9)
    assert other != report  # the same run but for q, which is part of the simulation
    assert dataclasses.replace(report.simulation, q=0.9) != report.simulation


def test_the_figure_s_legend_hides_no_curve_and_fits_the_figure() -> None:
    """A 200 g slider on a vertical rod (F = 2 kHz): the legend, in the upper right inside
    the axes, hid the ideal values of continuous stick-slip at N = 8 to 9 and of
    continuous slip-slip at N = 7. It stands above the axes now, whole within the
    figure. Each line is checked at 50 points a segment, in display pixels."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from calc.simulation_plots import study_figure

    lift = """name: Heavy vertical lift
rod_mass: 15 g
slider_mass: 200 g
stroke: 0.2 mm
contact_force: 30 N
friction: {dynamic: 0.2, static: 0.25}
orientation: 90 deg
"""
    result = study(parse_motor(lift, "lift.yaml"), 2000.0, max_harmonics=10)
    figure = study_figure(result)
    FigureCanvasAgg(figure).draw()
    axes = figure.axes[0]
    legend = axes.get_legend().get_window_extent()
    assert figure.bbox.x0 <= legend.x0
    assert legend.x1 <= figure.bbox.x1
    assert figure.bbox.y0 <= legend.y0
    assert legend.y1 <= figure.bbox.y1
    hidden = []
    for line in axes.get_lines():
        xy = np.column_stack([line.get_xdata(), line.get_ydata()]).astype(float)
        xy = xy[np.isfinite(xy).all(axis=1)]
        steps = np.linspace(0.0, 1.0, 50)[:, None]
        segments = [a + (b - a) * steps for a, b in itertools.pairwise(xy)]
        points = np.concatenate([xy[:1], *segments])
        shown = axes.transData.transform(points)
        inside = (
            (legend.x0 < shown[:, 0])
            & (shown[:, 0] < legend.x1)
            & (legend.y0 < shown[:, 1])
            & (shown[:, 1] < legend.y1)
        )
        if inside.any():
            hidden.append((line.get_label(), points[inside][0].round(2).tolist()))
    assert hidden == []


@pytest.mark.parametrize("given", ["no", "false", 0, None])
def test_a_two_sine_that_is_no_truth_value_is_refused(paper_motor: Motor, given: object) -> None:
    """two_sine="no" is true to Python: the two-sine search the caller meant to leave out
    was run, and its signal ranked with the others, with no word said."""
    with pytest.raises(InputError, match=r"^two_sine: .* is not a truth value; give True or"):
        study(paper_motor, 5000.0, max_harmonics=1, two_sine=given)  # type: ignore[arg-type]
