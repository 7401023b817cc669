"""calc.evaluation: the JSON contract, the mirror image, limits, the sweep."""

from __future__ import annotations

import copy
import json
import math
import pickle
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from strategies import motors

from calc.errors import InputError
from calc.evaluation import evaluate, sweep
from calc.modes import Mode
from calc.motor import Motor
from calc.motorfile import parse_motor
from calc.units import Measured

MODE_KEYS = [
    "mode",
    "kappa",
    "rod_acceleration",
    "period",
    "frequency",
    "step",
    "velocity",
    "startup_periods",
    "startup_time",
    "smoothness",
]


def test_the_json_of_a_variant_names_what_was_changed(paper_motor: Motor) -> None:
    """A variant's "file" holds other values for the fields Motor.replace changed: its
    entry names them, as the datasheet's provenance does; in every JSON output."""
    from calc.design import Targets, size
    from calc.study import study

    variant = paper_motor.replace(stroke="30 um", gravity="1.62 m/s^2")
    outputs = [
        evaluate(variant).to_dict(),
        sweep(variant, [0.5, 2.0]).to_dict(),
        size(variant, Targets(velocity=0.01)).to_dict(),
        study(variant, 5000.0, max_harmonics=1, two_sine=False).to_dict(),
    ]
    for data in outputs:
        assert data["motor"] == {"name": "Hunstig 2013 test motor",
                                 "file": str(paper_motor.source.file),  # type: ignore[union-attr]
                                 "varied": ["stroke", "gravity"]}  # fmt: skip
    changed_back = variant.replace(stroke="25 um", gravity="9.81 m/s^2")
    assert "varied" not in evaluate(changed_back).to_dict()["motor"]


def test_json_contract(paper_motor: Motor) -> None:
    data = json.loads(json.dumps(evaluate(paper_motor).to_dict()))
    assert data["motor"] == {
        "name": "Hunstig 2013 test motor",
        "file": str(paper_motor.source.file),
    }  # type: ignore[union-attr]
    assert data["direction"] == "positive"
    assert data["q"] == 0.99
    assert data["contact_force"] == pytest.approx(0.986266, rel=1e-12)
    assert list(data["accelerations"]) == ["a0_plus", "a0_minus", "ad_plus", "ad_minus"]
    assert [m["mode"] for m in data["modes"]] == [m.value for m in Mode]
    for entry in data["modes"]:
        assert list(entry)[: len(MODE_KEYS)] == MODE_KEYS
        assert entry["frequency"] == pytest.approx(1 / entry["period"], rel=1e-15)
    assert data["ranking"]["velocity"][0] == "continuous-slip-slip"
    assert data["ranking"]["startup"][0] == "discrete-slip-slip"
    assert sorted(data["ranking"]) == ["smoothness", "startup", "velocity"]


def test_operating_points_from_file_and_overrides(paper_motor: Motor) -> None:
    result = evaluate(paper_motor, stick_slip_kappa=0.5, slip_slip_kappa=4.0)
    assert result.mode("discrete-stick-slip").kappa == 0.5
    assert result.mode(Mode.CONTINUOUS_SLIP_SLIP).startup_periods == 11
    with pytest.raises(InputError, match=r"stick_slip_kappa: 1\.5 is out of range"):
        evaluate(paper_motor, stick_slip_kappa=1.5)
    with pytest.raises(InputError, match="slip_slip_kappa: 1 is out of range; slip-slip"):
        evaluate(paper_motor, slip_slip_kappa=1.0)
    for q, shown in ((0.0, "0"), (-0.0, "-0"), (1.0, "1"), (-1.0, "-1"), (float("nan"), "nan")):
        with pytest.raises(InputError, match=f"^q: {shown} is out of range; .* 0 < q < 1"):
            evaluate(paper_motor, q=q)
    with pytest.raises(InputError, match=r"^q: '0\.9' is not a number; .* 0 < q < 1"):
        evaluate(paper_motor, q="0.9")  # type: ignore[arg-type]


@settings(max_examples=50, deadline=None)
@given(motor=motors())
def test_negative_direction_is_the_mirror_image(motor: Motor) -> None:
    mirrored = motor.replace(orientation=Measured(-float(motor.orientation), "rad", 1.0))
    backward = evaluate(motor, direction="negative").to_dict()
    forward = evaluate(mirrored, direction="positive").to_dict()
    for a, b in zip(backward["modes"], forward["modes"], strict=True):
        for key in MODE_KEYS[1:]:
            assert a[key] == pytest.approx(b[key], rel=1e-12)


def test_an_incline_slows_the_climb(paper_motor: Motor) -> None:
    tilted = paper_motor.replace(orientation="30 deg")
    up = evaluate(tilted, direction="positive").mode("continuous-slip-slip").velocity
    down = evaluate(tilted, direction="negative").mode("continuous-slip-slip").velocity
    level = evaluate(paper_motor).mode("continuous-slip-slip").velocity
    assert up < level < down


def test_actuator_limits() -> None:
    motor = parse_motor(
        "name: limited\nrod_mass: 2.6 g\nslider_mass: 1.4 g\nstroke: 25 um\n"
        "contact_force: 1 N\nfriction: {dynamic: 0.16, static: 0.176}\n"
        "actuator: {max_frequency: 2 kHz, max_acceleration: 200 m/s^2}\n"
    )
    data = evaluate(motor).to_dict()
    limits = {m["mode"]: m["within_limits"] for m in data["modes"]}
    assert limits["discrete-stick-slip"] == {"frequency": True, "acceleration": True}
    assert limits["continuous-slip-slip"] == {"frequency": False, "acceleration": False}
    assert "within_limits" not in evaluate(motor.replace(actuator=None)).to_dict()["modes"][0]


def test_sweep_matches_evaluate(paper_motor: Motor) -> None:
    kappas = np.array([0.25, 0.5, 1.0, 1.5, 2.0, 4.0])
    result = sweep(paper_motor, kappas)
    points = list(result.points())
    assert [(p["kappa"], p["mode"]) for p in points[:2]] == [
        (0.25, "discrete-stick-slip"),
        (0.25, "continuous-stick-slip"),
    ]
    assert len(points) == 2 * len(kappas)
    single = evaluate(paper_motor, slip_slip_kappa=4.0).mode("continuous-slip-slip").to_dict()
    swept = next(p for p in points if p["kappa"] == 4.0 and p["mode"] == "continuous-slip-slip")
    assert swept == {**single, "kappa": 4.0}
    assert result.curve("discrete-slip-slip").kappa.tolist() == [1.5, 2.0, 4.0]
    assert list(result.to_dict()) == ["motor", "direction", "q", "startup_criterion", "points"]


def test_a_mode_not_evaluated_is_a_key_error(paper_motor: Motor) -> None:
    # a bare StopIteration before, which a generator calling mode() turns into RuntimeError
    some = evaluate(paper_motor, modes=[Mode.DISCRETE_STICK_SLIP, Mode.CONTINUOUS_SLIP_SLIP])
    assert some.mode("continuous-slip-slip").kappa == 2.0
    with pytest.raises(KeyError, match="no result for discrete-slip-slip; there are: "
                       "discrete-stick-slip, continuous-slip-slip"):  # fmt: skip
        some.mode("discrete-slip-slip")
    with pytest.raises(ValueError, match="slip"):
        some.mode("slip")
    curves = sweep(paper_motor, [0.5], modes=[Mode.DISCRETE_STICK_SLIP])
    with pytest.raises(KeyError, match="no result for continuous-slip-slip"):
        curves.curve("continuous-slip-slip")


def test_a_sweep_past_the_largest_kappa_is_an_input_error(paper_motor: Motor) -> None:
    """Beyond 1e12 (the bound of files, options and `inertia sweep`) calc.sweep gave
    continuous slip-slip p_q of -9223372036854775808 and negative start-up times from
    kappa ~ 3.6e18 on, and nan steps at 1.7e308, with numpy warnings only."""
    with pytest.raises(InputError, match=r"^kappas: 1e19 is out of range; kappa is at most 1e12 "):
        sweep(paper_motor, [2.0, 1e19, 1e13])
    at_most = sweep(paper_motor, [0.0, 1e12, np.inf, np.nan])  # those valid for no mode: left out
    assert at_most.curve("continuous-slip-slip").indicators.startup_periods.tolist() == [
        2532843602294
    ]


def test_a_sweep_below_the_smallest_kappa_is_an_input_error(paper_motor: Motor) -> None:
    """At or below 1e-12 (the bound of files, options and `inertia sweep`) calc.sweep gave
    an infinite period at a subnormal kappa, and JSON with Infinity in it."""
    with pytest.raises(InputError, match=r"^kappas: 1e-300 is out of range; a positive kappa "):
        sweep(paper_motor, [0.5, 1e-13, 1e-300])
    (period,) = sweep(paper_motor, [2e-12]).curve("discrete-stick-slip").indicators.period
    assert math.isfinite(period)


def test_modes_are_taken_by_their_ids_too(paper_motor: Motor) -> None:
    """evaluate(modes=["continuous-slip-slip"]) was an AttributeError ('str' object has no
    attribute 'slip_slip') from deep inside, as were sweep and size, where mode() and
    simulate_drive take ids."""
    from calc.design import Targets, size

    by_id = evaluate(paper_motor, modes=["continuous-slip-slip", "discrete-stick-slip"])
    assert by_id == evaluate(
        paper_motor, modes=[Mode.CONTINUOUS_SLIP_SLIP, Mode.DISCRETE_STICK_SLIP]
    )
    assert (
        sweep(paper_motor, [0.5, 2.0], modes=["discrete-slip-slip"]).to_dict()
        == sweep(paper_motor, [0.5, 2.0], modes=[Mode.DISCRETE_SLIP_SLIP]).to_dict()
    )
    sized = size(paper_motor, Targets(velocity=0.05), modes=["continuous-stick-slip"])
    assert sized.answer("continuous-stick-slip").sizing.value == pytest.approx(0.7611888, rel=1e-6)
    with pytest.raises(ValueError, match="'fast' is not a valid Mode"):
        evaluate(paper_motor, modes=["fast"])


@pytest.mark.parametrize(
    ("options", "message"),
    [({"slip_slip_kappa": "abc"}, "slip_slip_kappa: 'abc' is not a number; slip-slip modes"),
     ({"slip_slip_kappa": "4"}, "slip_slip_kappa: '4' is not a number; slip-slip modes"),
     ({"slip_slip_kappa": [4.0]}, r"slip_slip_kappa: \[4.0\] is not a number; slip-slip"),
     ({"slip_slip_kappa": 4 + 0j}, r"slip_slip_kappa: \(4\+0j\) is not a number; slip-slip"),
     ({"slip_slip_kappa": 10**400}, r"slip_slip_kappa: 10+…0+ \(401 digits\) is out "),
     # a Fraction beyond double precision: float() raised OverflowError
     ({"slip_slip_kappa": Fraction(10**400)}, r"slip_slip_kappa: 10+…0+ \(401 dig"),
     ({"q": Fraction(-(10**400), 3)}, r"q: -10+…0+/3 \(404 characters\) is out of"),
     ({"q": 10**400}, r"q: 10+…0+ \(401 digits\) is out of range; the start-up"),
     ({"q": math.inf}, "q: inf is out of range; the start-up threshold"),  # an inf, as given
     ({"q": np.int64(1)}, "q: 1 is out of range; the start-up threshold")],
)  # fmt: skip
def test_a_kappa_or_q_that_is_no_real_number_is_an_input_error(
    paper_motor: Motor, options: dict[str, object], message: str
) -> None:
    """A kappa of 'abc' was a ValueError from numpy, [4.0] and 4+0j TypeErrors, while '4'
    was read as 4; an int beyond double precision was an OverflowError, then said to be
    inf, which the caller did not write (as a sweep says it)."""
    with pytest.raises(InputError, match=f"^{message}"):
        evaluate(paper_motor, **options)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("options", "message"),
    [({"direction": None}, "direction: None is not one of positive, negative$"),
     ({"direction": True}, "direction: True is not one of"),
     ({"startup_criterion": 1}, "startup_criterion: 1 is not one of paper, exact$"),
     ({"direction": "up"}, "direction: 'up' is not one of positive, negative$"),
     # offered the choices near it, as `inertia modes --direction neg` is
     ({"direction": "neg"}, "direction: 'neg' is not one of positive, negative; did you mean "
      "'negative'\\?$"),
     ({"startup_criterion": "Exact"}, "startup_criterion: 'Exact' is not one of paper, exact; "
      "did you mean 'exact'\\?$")],
)  # fmt: skip
def test_a_direction_or_criterion_that_is_no_text_is_named_as_given(
    paper_motor: Motor, options: dict[str, object], message: str
) -> None:
    """direction=None was "'None' is not one of positive, negative", quoted as the text
    'None', which the caller did not write (q=None is "None is not a number")."""
    with pytest.raises(InputError, match=f"^{message}"):
        evaluate(paper_motor, **options)  # type: ignore[arg-type]


def test_a_kappa_or_q_with_a_unit_is_an_input_error(paper_motor: Motor) -> None:
    """A motor's value where a plain number belongs, a Measured and so a float, was taken
    at its SI value: q=motor.stroke as q = 2.5e-05, and a kappa of '1.4 g' as 0.0014, where
    Motor.replace refuses a kappa with a unit and size a smoothness target with one."""
    import calc

    motor, has = paper_motor, r"'25 um' has a unit; "
    calls = [
        ("q", lambda: evaluate(motor, q=motor.stroke), "the start-up threshold q is a plain"),
        ("stick_slip_kappa", lambda: evaluate(motor, stick_slip_kappa=motor.stroke), "kappa"),
        ("kappas", lambda: sweep(motor, [[0.5, motor.stroke]]), "kappa is a plain number"),
        ("kappas", lambda: sweep(motor, iter([motor.stroke])), "kappa is a plain number"),
        ("kappas", lambda: sweep(motor, (2.0, (3.0, motor.stroke))), "kappa is a plain"),
        ("kappa", lambda: calc.simulate_drive(motor, "discrete-stick-slip", kappa=motor.stroke),
         "kappa"),
        ("q", lambda: calc.check_requirements(motor, q=motor.stroke), "the start-up"),
    ]  # fmt: skip
    for field, call, rule in calls:
        with pytest.raises(InputError, match=f"^{field}: {has}{rule}"):
            call()
    unitless = Measured(0.5, "", 1.0, "0.5")  # a plain number, as a file's kappa is read
    assert evaluate(motor, q=unitless, stick_slip_kappa=unitless).q == 0.5
    assert sweep(motor, [unitless, 2.0]) == sweep(motor, [0.5, 2.0])


@pytest.mark.parametrize("kappa", [10**400, Fraction(10**400), Decimal("1e400")])
def test_a_swept_kappa_beyond_double_precision_is_out_of_range(
    paper_motor: Motor, kappa: object
) -> None:
    """10**400, finite as given, became inf and was left out in silence, as an inf is;
    the docstring says a finite kappa above 1e12 is an InputError, and a Fraction of it
    raised OverflowError."""
    with pytest.raises(
        InputError, match=r"^kappas: 1\d*(e\+?400)?\.*.* is out of range; kappa is at most 1e12"
    ):
        sweep(paper_motor, [kappa, 2.0])
    left_out = sweep(paper_motor, [math.inf, -(10**400), 2.0])  # as before
    assert [len(c.kappa) for c in left_out.curves] == [0, 0, 1, 1]


def test_a_q_of_any_real_type_is_taken(paper_motor: Motor) -> None:
    """q as numpy.float32, a 0-d array or a Fraction was refused as 'not a number', where a
    kappa of those types was taken."""
    from fractions import Fraction

    for q in (np.float32(0.9), np.array(0.9), Fraction(9, 10), np.float64(0.9)):
        result = evaluate(paper_motor, q=q)  # type: ignore[arg-type]
        assert type(result.q) is float
        assert result.q == pytest.approx(0.9)


@pytest.mark.parametrize(
    ("options", "message"),
    [({"stick_slip_kappa": True}, "stick_slip_kappa: True is not a number; stick-slip"),
     ({"stick_slip_kappa": np.array(True)}, r"stick_slip_kappa: array\(True\) is not a number"),
     ({"stick_slip_kappa": np.True_}, r"stick_slip_kappa: np.True_ is not a number"),
     ({"q": Decimal("sNaN")}, "q: nan is out of range; the start-up threshold")],
)  # fmt: skip
def test_a_truth_value_is_no_kappa(
    paper_motor: Motor, options: dict[str, object], message: str
) -> None:
    """True was read as kappa = 1 (and a 0-d array of True too) where numpy.True_ was 'not
    a number', as study and simulate_drive say of a bool; a signalling NaN, which float()
    refuses, was a ValueError."""
    with pytest.raises(InputError, match=f"^{message}"):
        evaluate(paper_motor, **options)  # type: ignore[arg-type]


def test_a_mode_given_twice_is_refused(paper_motor: Motor) -> None:
    """A mode given twice was evaluated twice and ranked against itself, so that the
    other modes were ranked one lower than they are (discrete stick-slip 3rd of two)."""
    twice = ["continuous-slip-slip", Mode.CONTINUOUS_SLIP_SLIP, "discrete-stick-slip"]
    message = r"^modes names continuous-slip-slip twice; give each mode once$"
    with pytest.raises(ValueError, match=message):
        evaluate(paper_motor, modes=twice)
    with pytest.raises(ValueError, match=message):
        sweep(paper_motor, [0.5, 2.0], modes=twice)


@pytest.mark.parametrize(
    ("kappas", "shown"),
    [(["0.5", "2"], "'0.5'"), (["abc"], "'abc'"), ([1 + 1j], r"\(1\+1j\)"), (None, "None"),
     (np.array([True, False]), "True"), (np.array([2.0, None], dtype=object), "None")],
)  # fmt: skip
def test_a_sweep_kappa_that_is_no_number_is_an_input_error(
    paper_motor: Motor, kappas: object, shown: str
) -> None:
    """numpy read the text '0.5' as 0.5 where evaluate refuses it, None as nan, left out in
    silence (an empty sweep), and failed on 'abc' and 1+1j with ValueError and TypeError."""
    with pytest.raises(InputError, match=f"^kappas: {shown} is not a number; a kappa is a real"):
        sweep(paper_motor, kappas)  # type: ignore[arg-type]


def test_a_sweep_reads_a_generator_of_kappas(paper_motor: Motor) -> None:
    """numpy took a generator for one object: "kappas: <generator object ...> is not a
    number", for kappas that are numbers all."""
    wanted = sweep(paper_motor, [0.5, 2.0]).to_dict()
    assert sweep(paper_motor, (k for k in (0.5, 2.0))).to_dict() == wanted
    assert sweep(paper_motor, iter([0.5, 2.0])).to_dict() == wanted
    with pytest.raises(InputError, match=r"^kappas: 'x' is not a number"):
        sweep(paper_motor, (k for k in (0.5, "x")))  # type: ignore[arg-type]


def test_masked_kappas_are_not_swept(paper_motor: Motor) -> None:
    """np.asarray drops a masked array's mask: the kappas masked out were swept."""
    kappas = np.ma.masked_array([0.5, 2.0, 4.0], mask=[False, True, False])
    with pytest.raises(InputError, match=r"^kappas: some are masked; give those that are not"):
        sweep(paper_motor, kappas)
    unmasked = np.ma.masked_array([0.5, 2.0], mask=False)
    assert sweep(paper_motor, unmasked).to_dict() == sweep(paper_motor, [0.5, 2.0]).to_dict()


def test_the_kappa_that_is_no_number_is_named_among_numbers(paper_motor: Motor) -> None:
    """numpy reads [0.5, 'x'] as the texts '0.5' and 'x', and the message named the first:
    "kappas: '0.5' is not a number", of a number the caller gave as one."""
    with pytest.raises(InputError, match=r"^kappas: 'x' is not a number"):
        sweep(paper_motor, [0.5, "x"])
    with pytest.raises(InputError, match=r"^kappas: \[2.0\] is not a number"):
        sweep(paper_motor, [0.5, [2.0]])  # ragged


@pytest.mark.parametrize(
    ("kappas", "such"), [({0.5, 2.0}, "sorted(...)"), ({"a": 0.5}, "list(....values())")]
)
def test_a_set_or_dict_of_kappas_is_said_what_to_give(
    paper_motor: Motor, kappas: object, such: str
) -> None:
    """numpy took a set or a dict for one object, said to be no number; a set has no
    order for the sweep's rows, and of a dict one cannot tell keys from values."""
    name = type(kappas).__name__
    with pytest.raises(InputError) as caught:
        sweep(paper_motor, kappas)  # type: ignore[arg-type]
    assert str(caught.value) == (
        f"kappas: a {name} is not read as kappas; give a list or an array of them, such as {such}"
    )


def test_a_sweep_takes_decimals_and_fractions(paper_motor: Motor) -> None:
    from fractions import Fraction

    got = sweep(paper_motor, np.array([Decimal("0.5"), Fraction(3)], dtype=object))
    assert got.to_dict() == sweep(paper_motor, [0.5, 3.0]).to_dict()


def test_one_mode_not_in_a_sequence_is_said_so(paper_motor: Motor) -> None:
    """modes='continuous-slip-slip' (or a Mode, which is a str) was read letter by letter:
    "'c' is not a valid Mode", which names no mode the caller gave."""
    for one in ("continuous-slip-slip", Mode.CONTINUOUS_SLIP_SLIP):
        with pytest.raises(ValueError, match=r"^modes is a sequence of modes; for one, give \["):
            evaluate(paper_motor, modes=one)


def test_sweeps_compare_by_their_values(paper_motor: Motor) -> None:
    """== of two sweeps compared their arrays with ==, whose array of truth values no
    ``if`` can read: ValueError for any sweep of more than one kappa."""
    kappas = [0.5, 1.0, 2.0, 4.0]
    assert sweep(paper_motor, kappas) == sweep(paper_motor, np.array(kappas))
    assert sweep(paper_motor, kappas) != sweep(paper_motor, [0.5, 1.0, 2.0, 4.5])
    assert sweep(paper_motor, kappas) != sweep(paper_motor, kappas, q=0.9)
    one = sweep(paper_motor, kappas).curves
    assert one[0] != one[1]  # same kappas, other mode and values
    assert one[0] != "not a curve"
    assert evaluate(paper_motor) == evaluate(paper_motor)  # as the README says of both


def test_a_sweep_is_frozen_down_to_its_arrays(paper_motor: Motor) -> None:
    """The Sweep is a frozen dataclass, but its arrays took writes, so that a caller's
    edit changed the sweep for all who hold it."""
    curve = sweep(paper_motor, [0.5, 2.0, 4.0]).curve("continuous-slip-slip")
    for array in (curve.kappa, curve.rod_acceleration, *curve.indicators):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0


def test_a_sweep_unpickled_or_copied_is_frozen_too(paper_motor: Motor) -> None:
    """Pickle's default protocol, that of a process pool and of copy.deepcopy, made the
    arrays anew and writable: a sweep from a worker took writes again."""
    original = sweep(paper_motor, [0.5, 2.0, 4.0])
    for copied in (pickle.loads(pickle.dumps(original)), copy.deepcopy(original)):
        assert copied == original
        curve = copied.curve("continuous-slip-slip")
        for array in (curve.kappa, curve.rod_acceleration, *curve.indicators):
            with pytest.raises(ValueError, match="read-only"):
                array[0] = 0
