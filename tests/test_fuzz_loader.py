"""The loader against random input: whatever the bytes or text, calc.motorfile.load_motor and
parse_motor return a Motor or raise InputError -- never anything else -- and every problem
prints as one line. Then the cases the fuzzing found, pinned down one by one."""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import pytest
from conftest import PAPER_MOTOR
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from calc.errors import InputError, Problem
from calc.motor import Motor
from calc.motorfile import load_motor, parse_motor

VALID = PAPER_MOTOR.read_text(encoding="utf-8")
FIELDS = ["name", "description", "rod_mass", "slider_mass", "stroke", "contact_force",
          "friction", "dynamic", "static", "orientation", "gravity", "drive",
          "stick_slip_kappa", "slip_slip_kappa", "actuator", "max_frequency",
          "max_acceleration", "requirements", "min_velocity", "max_startup_time",
          "min_smoothness", "min_step", "max_step", "mode", "direction"]  # fmt: skip
QUANTITIES = ["25 um", "1.4 g", "1 N", "0 deg", "9.81 m/s^2", "5 kHz", "2 ms", "30 mm/s",
              "-1 g", "0 um", "1e999 m", "1e-320 kg", "nan N", "1 m**2", "3 rad", "1 %",
              "1 µm", "2 ° ", "1 kg/s", "1 in", ".5 mm", "1 g0"]  # fmt: skip
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def loads_or_refuses(text: str) -> Motor | None:
    """The property: a Motor, or an InputError whose problems are one line each."""
    try:
        return parse_motor(text, "fuzz.yaml")
    except InputError as exc:
        problems = exc.problems
    assert_one_line_each(problems)
    return None


def assert_one_line_each(problems: tuple[Problem, ...]) -> None:
    assert problems
    for problem in problems:
        line = str(problem)
        assert "\n" not in line, repr(line)
        assert "\r" not in line, repr(line)
        assert problem.file == "fuzz.yaml"


scalars = (
    st.none() | st.booleans() | st.integers() | st.floats()
    | st.sampled_from(QUANTITIES) | st.text(max_size=20)
)  # fmt: skip
keys = st.sampled_from(FIELDS) | st.text(max_size=8)
documents = st.recursive(
    scalars,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(keys, inner, max_size=6),
    max_leaves=30,
)


def dump(data: Any, flow: bool) -> str:
    from ruamel.yaml import YAML

    yaml = YAML(typ="safe", pure=True)
    yaml.default_flow_style = flow
    stream = io.StringIO()
    yaml.dump(data, stream)
    return stream.getvalue()


@SETTINGS
@given(data=documents, flow=st.booleans())
def test_random_yaml_documents(data: Any, flow: bool) -> None:
    loads_or_refuses(dump(data, flow))


def _valid_data() -> dict[str, Any]:
    from calc.yamlfile import parse_document

    return parse_document(VALID, "x").data


@SETTINGS
@given(
    changes=st.dictionaries(st.sampled_from(FIELDS), documents, min_size=1, max_size=4),
    section=st.sampled_from([None, "friction", "drive", "actuator", "requirements"]),
)
def test_a_valid_motor_with_random_values(changes: dict[str, Any], section: str | None) -> None:
    """Near-valid files reach the validation of each field and the physics checks."""
    data = _valid_data()
    target = data if section is None else data.setdefault(section, {})
    if isinstance(target, dict):
        target.update(changes)
    motor = loads_or_refuses(dump(data, flow=False))
    if motor is not None:
        assert math.isfinite(motor.normal_force)
        assert motor.normal_force > 0


# Any code point, lone surrogates too (hypothesis' text() leaves them out): a str read with
# errors='surrogateescape' holds them; the second strategy makes them common.
ANY_CHARACTER = st.characters(exclude_categories=()) | st.characters(categories=["Cs"])


@SETTINGS
@given(text=st.text(ANY_CHARACTER, max_size=300))
def test_random_unicode(text: str) -> None:
    loads_or_refuses(text)


@SETTINGS
@given(
    edits=st.lists(
        st.tuples(
            st.integers(0, len(VALID)), st.integers(0, 3), st.text(ANY_CHARACTER, max_size=3)
        ),
        min_size=1, max_size=6,
    )
)  # fmt: skip
def test_random_edits_of_a_valid_file(edits: list[tuple[int, int, str]]) -> None:
    text = VALID
    for at, cut, insert in edits:
        text = text[:at] + insert + text[at + cut :]
    loads_or_refuses(text)


@pytest.fixture(scope="module")
def scratch(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


@SETTINGS
@given(data=st.binary(max_size=300) | st.builds(lambda b: VALID.encode()[: len(b)], st.binary()))
def test_random_bytes(scratch: Path, data: bytes) -> None:
    path = scratch / "motor.yaml"
    path.write_bytes(data)
    try:
        load_motor(path, shown="fuzz.yaml")
    except InputError as exc:
        problems = exc.problems
    else:
        return
    assert_one_line_each(problems)


NESTINGS = {
    "flow lists": lambda n: "name: " + "[" * n + "]" * n,
    "flow mappings": lambda n: "name: " + "{a: " * n + "1" + "}" * n,
    "unclosed": lambda n: "name: " + "[{" * n,
    "block mappings": lambda n: "".join(f"{' ' * i}k{i}:\n" for i in range(n)),
    "block lists": lambda n: "".join(f"{' ' * (2 * i)}- \n" for i in range(n)) + "x",
    "under a key": lambda n: "friction: " + "[" * n + "]" * n,
}


# far past Python's recursion limit (1000); a block style's text grows with the square of
# its depth (its indentation), so that 20000 levels were 400 MB of text and 6 s to scan
DEEPEST = {"block lists": 5000, "block mappings": 5000}


@pytest.mark.parametrize(
    ("shape", "depth"),
    [(s, d) for s in sorted(NESTINGS) for d in (31, 32, 33, 1000, DEEPEST.get(s, 20000))],
)
def test_deep_nesting(shape: str, depth: int) -> None:
    loads_or_refuses(NESTINGS[shape](depth))


# --- what the fuzzing found ----------------------------------------------------------------


def test_a_list_where_a_choice_belongs_gets_no_guess() -> None:
    """A list's text once earned it a 'did you mean' from its first item."""
    with pytest.raises(InputError) as caught:
        parse_motor(VALID + "requirements: {mode: [continuous-slip-slip]}\n", "x.yaml")
    (problem,) = caught.value.problems
    assert problem.message.startswith("a list is not one of discrete-stick-slip, ")
    assert "did you mean" not in problem.message


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ('"\\r": null\n', "x.yaml:1:1: \\r: unknown key; expected one of: name, "),
        ('name: x\nstroke: "25\\n g"\n', "x.yaml:2:9: stroke: '25\\n g' is a mass; expected"),
        ('name: x\nstroke: "25 u\\u2028m"\n', "x.yaml:2:9: stroke: '25 u\\u2028m' is of dimension"),
    ],
)
def test_line_breaks_in_keys_and_values_are_escaped(text: str, line: str) -> None:
    """A key or value holding a line break once split its message over two lines."""
    with pytest.raises(InputError) as caught:
        parse_motor(text, "x.yaml")
    shown = [str(p) for p in caught.value.problems]
    assert any(s.startswith(line) for s in shown), shown
    assert all("\n" not in s and "\r" not in s and "\u2028" not in s for s in shown)


def test_a_file_name_with_a_line_break(tmp_path: Path) -> None:
    from calc.check import check, render_text

    path = tmp_path / "two\nlines.yaml"
    path.write_text("name: x\n")
    (result,) = check([path])
    assert result.file == f"{tmp_path}/two\\nlines.yaml"
    report = render_text([result]).splitlines()
    assert report[0].startswith(f"INVALID {tmp_path}/two\\nlines.yaml:1:1: rod_mass: required")
    assert len(report) == 1 + len(result.problems)


# --- the reader kept between files ---------------------------------------------------------


def test_the_kept_reader_forgets_each_file_and_is_one_per_thread() -> None:
    """calc.yamlfile keeps one YAML reader per thread (building one costs more than a file):
    files read after a broken one, and files read at once in threads, read as alone."""
    from concurrent.futures import ThreadPoolExecutor

    from calc.yamlfile import _yaml

    broken = ["name: [", "%YAML 1.1\n---\nname: x\n", "a: 1\n---\nb: 2\n", "name: &a x\n"]
    for text in broken:
        loads_or_refuses(text)
    assert parse_motor(VALID).name == "Hunstig 2013 test motor"
    assert _yaml().doc_infos == []
    texts = [VALID.replace("25 um", f"{n} um") for n in range(1, 41)]
    with ThreadPoolExecutor(max_workers=4) as pool:
        strokes = list(pool.map(lambda text: parse_motor(text).stroke, texts * 5))
    assert strokes == [float(f"{n}e-6") for n in range(1, 41)] * 5  # read in decimal


@settings(max_examples=200, deadline=None)
@given(value=scalars)
def test_remembered_scalars_read_as_fresh_ones(value: Any) -> None:
    """calc.yamlfile remembers what a scalar's text reads as; a warm read equals a cold one,
    plain or quoted."""
    from calc import yamlfile

    texts = [dump({"k": value}, flow=False)]
    if isinstance(value, str):
        texts.append(f"k: {json.dumps(value, ensure_ascii=False)}\n")  # JSON's quoting is YAML's
    for text in texts:
        yamlfile._SCALARS.clear()
        try:
            cold = yamlfile.parse_document(text, "x").data
        except InputError:  # characters YAML refuses, as a loader rightly says
            continue
        warm = yamlfile.parse_document(text, "x").data
        assert repr(warm) == repr(cold)
        assert type(warm["k"]) is type(cold["k"])
