"""calc.errors: a problem is one line, whatever the user wrote."""

from __future__ import annotations

import copy
import pickle
from typing import Any

import pytest

from calc.errors import ABRIDGE_AT, InputError, Problem, abridged, describe, nearest
from calc.motorfile import parse_motor


def test_input_error_says_how_its_problems_are_read() -> None:
    """help(calc.InputError) said it "carries every problem found at once", and neither it
    nor the README said where: a caller had to read the source to find ``problems``."""
    doc = InputError.__doc__ or ""
    for name in ("problems", "file", "line", "column", "field", "message"):
        assert f"``{name}``" in doc
    with pytest.raises(InputError) as raised:
        parse_motor("name: x\nstroke: 25\n", "lab.yaml")
    assert [p.line for p in raised.value.problems if p.field == "stroke"] == [2]
    assert str(raised.value) == "\n".join(map(str, raised.value.problems))


def test_problem_is_one_line_whatever_it_holds() -> None:
    problem = Problem("value 'a\rb' is bad", "dir\nname.yaml", 3, 4, "key\u2028x")
    assert str(problem) == "dir\\nname.yaml:3:4: key\\u2028x: value 'a\\rb' is bad"
    assert "\r" not in problem.message


def test_a_problem_is_shown_in_the_order_it_is_written() -> None:
    """A bidirectional override or isolate quoted in a message would turn the rest of the
    line around on a terminal (a file 'f\u202eg.yaml' shows as 'f' and then 'lmay.g'
    backwards); they are escaped, as control characters are."""
    problem = Problem("unknown key", "f\u202eg.yaml", 7, 1, "col\u2067our")
    assert str(problem) == "f\\u202eg.yaml:7:1: col\\u2067our: unknown key"
    # right-to-left letters and marks are left as they are
    assert str(Problem("'\u05d0\u200f' is bad")) == "'\u05d0\u200f' is bad"


def test_a_problem_holding_lone_surrogates_is_text() -> None:
    """A byte that is not UTF-8 in a file name (read with surrogateescape) and a lone half
    of a UTF-16 pair (given from Python) are each one U+FFFD: one_line raised
    UnicodeEncodeError for the second, as Motor.replace(name='b\\ud800c') quoted it."""
    problem = Problem("'b\ud800c\udfff' is bad", "m\udcff.yaml", field="name")
    assert str(problem) == "m\ufffd.yaml: name: 'b\ufffdc\ufffd' is bad"
    str(problem).encode("utf-8")


def test_a_text_root_with_a_carriage_return() -> None:
    # found by the fuzz test: the document "\r" is a text, named in the message
    with pytest.raises(InputError) as caught:
        parse_motor('"\\r"', "x.yaml")
    assert str(caught.value) == (
        "x.yaml:1:1: a motor file is a mapping of keys such as 'name: My motor', not '\\r'"
    )


@pytest.mark.parametrize(
    ("value", "text"),
    [(None, "an empty value"), (True, "the boolean true"), ({}, "a mapping"), ([], "a list"),
     (5, "the number 5"), (2.5, "the number 2.5"), ("x", "'x'")],
)  # fmt: skip
def test_describe(value: object, text: str) -> None:
    assert describe(value) == text


def test_long_quoted_values_are_abridged() -> None:
    kept = "'" + "x" * ABRIDGE_AT + "' is wrong"
    assert abridged(kept) == kept
    long = "y" * 30 + "z" * (ABRIDGE_AT - 29)  # one character more
    shown = abridged(f"--kappa: '{long}': START and STOP must be finite")
    start, end = "y" * 30 + "z" * 11, "z" * 10  # the first 41 characters and the last 10
    count = ABRIDGE_AT + 1
    assert shown == f"--kappa: '{start}…{end}' ({count} characters): START and STOP must be finite"
    assert str(Problem(f"'{'1' * 5000}' is not a format", field="--format")).endswith(
        "' (5000 characters) is not a format"
    )
    assert abridged("'a' and 'b'") == "'a' and 'b'"  # quotes that pair up short stay
    # the prose between two quoted values is not a value, nor is what follows an apostrophe
    prose = "'a' is not allowed: it must be a length of at least 1 mm and at most 1 m, not 'b'"
    prose = prose.replace("at most", "at most " + "really " * 40)  # longer than ABRIDGE_AT
    assert abridged(prose) == prose
    apostrophe = "rod_mass: 'the rod's mass " + "is not yet known " * 20 + "' is not a mass"
    assert abridged(apostrophe) == apostrophe  # left whole rather than cut wrongly


def test_describe_shortens_a_long_value() -> None:
    value = "the rod's mass " + "is not yet known, " * (ABRIDGE_AT // 10)
    assert describe(value) == f"'{value[:41]}…{value[-10:]}' ({len(value)} characters)"
    assert describe("25 um") == "'25 um'"


def test_a_huge_number_is_described_shortly() -> None:
    assert describe(10**400) == (
        "the number 10000000000000000000000000000000000000000…0000000000 (401 digits)"
    )
    assert describe(10**5000) == "a number of thousands of digits"  # repr() would raise


def test_a_long_field_is_shortened_where_printed() -> None:
    """A 300-character key was printed whole before its message."""
    key = "stroke" + "e" * 294
    problem = Problem("unknown key; did you mean 'stroke'?", "m.yaml", 6, 1, key)
    assert problem.field == key  # kept whole for the API and JSON
    assert str(problem) == (
        f"m.yaml:6:1: {key[:41]}…{key[-10:]} (300 characters): unknown key; did you mean 'stroke'?"
    )
    assert str(Problem("x", field="friction." + "a" * 71)) == "friction." + "a" * 71 + ": x"


@pytest.mark.parametrize(
    "passed",
    [
        lambda error: pickle.loads(pickle.dumps(error)),
        copy.copy,
        copy.deepcopy,
    ],
    ids=["pickled", "copied", "deep-copied"],
)
def test_an_input_error_pickled_or_copied_says_the_same(passed: Any) -> None:
    """An InputError raised in a worker of a process pool comes to the caller pickled: it
    was made again of its message alone, read as its problems, so that it said
    'm\\n.\\ny\\na...', a letter a line."""
    error = InputError(
        [Problem("unknown key", "m.yaml", 3, 1, "strok"), Problem("required", field="stroke")]
    )
    again = passed(error)
    assert type(again) is InputError
    assert again.problems == error.problems
    assert str(again) == str(error) == "m.yaml:3:1: strok: unknown key\nstroke: required"
    assert again.args == error.args


def test_nearest_offers_a_name_the_word_begins_with_after_the_near_ones() -> None:
    """A name of three or more letters that the word begins with is offered where difflib
    finds it too far ('logarithmic': 'log'), and after the names difflib finds nearer:
    'loggs' means 'logs' before 'log'. Shorter ones are not: '--quiet' is not offered '--q'."""
    assert nearest("logarithmic", [["linear"], ["log"]]) == ["log"]
    assert nearest("loggs", [["log"], ["logs"]]) == ["logs", "log"]
    assert nearest("--quiet", [["--q"], ["--jobs"]]) == []
