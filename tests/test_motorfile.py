"""calc.motorfile and calc.yamlfile: the bundled motor, and every class of bad input with
the line each must print (the corpus in tests/data/invalid/, one file a case)."""

from __future__ import annotations

import math
import os
import re
import time
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, MOTORS, PAPER_MOTOR

from calc.errors import InputError
from calc.motor import Motor
from calc.motorfile import load_motor, parse_motor
from calc.units import Measured
from calc.yamlfile import MAX_BYTES, parse_document

CORPUS = sorted((DATA / "invalid").glob("*.yaml"))


def _expectations(path: Path) -> tuple[list[str], int | None]:
    expects, count = [], None
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("# expect: "):
            expects.append(line.removeprefix("# expect: "))
        elif line.startswith("# problems: "):
            count = int(line.removeprefix("# problems: "))
    return expects, count


def _problems(path: Path, shown: str | None = None) -> list[str]:
    with pytest.raises(InputError) as caught:
        load_motor(path, shown=shown or path.name)
    return [str(p) for p in caught.value.problems]


def _follow(problem: str, path: Path, text: str, field: str, written: str) -> None:
    """Write the fix ``problem`` offers ("such as '2000 um'") for the line ``written`` in
    place of ``field`` of ``text`` into ``path``: the motor loads."""
    fix = problem.split("such as ")[1].strip("'")
    path.write_text(text.replace(field, f"{written.split(':')[0]}: {fix}", 1), encoding="utf-8")
    load_motor(path)


def _paper_motor_with(tmp_path: Path, field: str, written: str) -> tuple[Path, str]:
    """The paper's motor written to m.yaml with the line ``field`` as ``written``; its
    path and the text it was made from."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    assert field in text
    path = tmp_path / "m.yaml"
    path.write_text(text.replace(field, written, 1), encoding="utf-8")
    return path, text


def test_the_corpus_is_large_enough() -> None:
    assert len(CORPUS) >= 35


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_bad_file_gives_its_message_and_line(path: Path) -> None:
    expects, count = _expectations(path)
    assert expects, f"{path.name} has no '# expect:' line"
    lines = _problems(path)
    text = "\n".join(lines)
    for expect in expects:
        prefixed = f"{path.name}:{expect}" if expect[0].isdigit() else expect
        assert prefixed in text, f"{prefixed!r} not in:\n{text}"
    if count is not None:
        assert len(lines) == count, text
    assert all("\n" not in line for line in lines)
    assert all(line.startswith(f"{path.name}:") for line in lines)


def test_paper_motor_loads_in_si(paper_motor: Motor) -> None:
    assert paper_motor.slider_mass == 0.0014
    assert paper_motor.stroke == 25e-6
    assert paper_motor.rod_mass == 0.0026  # exact: '2.6 g' is read in decimal
    assert paper_motor.friction.static == 0.176
    assert paper_motor.orientation == 0.0
    assert paper_motor.gravity == 9.81
    assert paper_motor.drive.stick_slip_kappa == 1.0
    assert paper_motor.drive.slip_slip_kappa == 2.0
    assert isinstance(paper_motor.stroke, Measured)
    assert paper_motor.stroke.unit == "um"
    assert paper_motor.normal_force == pytest.approx(0.986266, rel=1e-12)
    source = paper_motor.source
    assert source is not None
    assert source.file.endswith("hunstig2013.yaml")
    assert len(source.sha256) == 64
    assert source.document.keys[("friction", "static")].line == 10


def test_every_bundled_motor_is_valid() -> None:
    for path in MOTORS.glob("*.yaml"):
        assert load_motor(path).name


def test_defaults_and_units_written_differently() -> None:
    motor = parse_motor(
        "name: other units\nrod_mass: 0.0026 kg\nslider_mass: 1400 mg\nstroke: 0.025 mm\n"
        "contact_force: 1000 mN\nfriction: {dynamic: 0.16, static: 0.176}\n"
    )
    assert motor.slider_mass == 0.0014
    assert motor.stroke == 2.5e-5
    assert motor.contact_force == 1.0
    assert motor.orientation == 0
    assert motor.gravity == 9.81
    assert motor.actuator is None


def test_python_api_checks_physics_too() -> None:
    with pytest.raises(ValueError, match="lifts off"):
        Motor(
            name="x",
            rod_mass="1 g",
            slider_mass="1 kg",
            stroke="1 um",  # type: ignore[arg-type]
            contact_force="1 N",
            friction={"dynamic": 0.1, "static": 0.1},
        )  # type: ignore[arg-type]


def test_a_copy_with_an_update_is_validated_as_replace_is(paper_motor: Motor) -> None:
    """pydantic's model_copy(update=...) took the new values unchecked: a stroke of 'abc',
    which evaluate then failed on far from its cause."""
    with pytest.raises(InputError, match=r"^stroke: 'abc' does not start with a number"):
        paper_motor.model_copy(update={"stroke": "abc"})
    copy = paper_motor.model_copy(update={"stroke": "50 um"})
    assert copy == paper_motor.replace(stroke="50 um")
    assert copy.varied == ("stroke",)
    assert copy.source == paper_motor.source
    assert paper_motor.model_copy() == paper_motor


def test_a_section_given_to_replace_replaces_the_whole_section() -> None:
    """As the README says: a key left out of the section takes its default."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "stick_slip_kappa: 1.0", "stick_slip_kappa: 0.5"
    )
    motor = parse_motor(text)
    assert motor.drive.stick_slip_kappa == 0.5
    variant = motor.replace(drive={"slip_slip_kappa": 3})
    assert (variant.drive.stick_slip_kappa, variant.drive.slip_slip_kappa) == (1.0, 3.0)
    assert variant.varied == ("drive",)


def test_replace_revalidates(paper_motor: Motor) -> None:
    assert paper_motor.replace(stroke="50 um").stroke == 5e-5
    with pytest.raises(InputError) as caught:
        paper_motor.replace(stroke="50 g", colour="red")
    assert [str(p) for p in caught.value.problems] == [
        "stroke: '50 g' is a mass; expected a length such as '25 um'",
        "colour: unknown key; expected one of: name, description, rod_mass, slider_mass, "
        "stroke, contact_force, friction, orientation, gravity, drive, actuator, requirements",
    ]  # the fields, as in a motor file, but no place in one


def test_replace_refuses_lone_surrogates_in_one_line_each(paper_motor: Motor) -> None:
    """Text that UTF-8 cannot hold: pydantic's "unable to parse raw data as a unicode
    string" named no fix, and a surrogate no decoding makes raised UnicodeEncodeError
    as the message quoted it. Each is said as in a file's text (calc.parse_motor)."""
    with pytest.raises(InputError) as caught:
        paper_motor.replace(name="motor \udcb5m", description="b\ud800c")
    assert [str(p) for p in caught.value.problems] == [
        "name: byte 0xb5 is not UTF-8 (it is 'µ' in Latin-1 and Windows-1252, which the "
        "file may be saved in), kept as U+DCB5 by errors='surrogateescape'; save the file "
        "as UTF-8",
        "description: U+D800 is a lone surrogate, half of a UTF-16 pair and no character; "
        "remove it",
    ]


@pytest.mark.parametrize(
    "number",
    [np.float32(0.25), np.int64(1), Decimal("0.25"), Fraction(1, 4)],
    ids=["float32", "int64", "Decimal", "Fraction"],
)
def test_replace_takes_a_plain_number_of_numpy_or_the_standard_library(
    paper_motor: Motor, number: object
) -> None:
    """np.float32(0.25) was refused as "not '0.25'", which reads as text in quotes, and so
    were np.int64, Decimal and Fraction, which evaluate() takes for a kappa."""
    varied = paper_motor.replace(
        friction={"dynamic": number, "static": 1.0},
        drive={"stick_slip_kappa": number, "slip_slip_kappa": number * 8},  # type: ignore[operator]
    )
    assert varied.friction.dynamic == varied.drive.stick_slip_kappa == float(number)  # type: ignore[arg-type]
    assert type(varied.friction.dynamic) is float
    signal = {"type": "fourier", "harmonics": np.int64(3)}
    assert paper_motor.replace(drive={"signal": signal}).drive.signal.harmonics == 3  # type: ignore[union-attr]


def test_replace_refuses_numpy_truth_values_and_fractional_counts(paper_motor: Motor) -> None:
    with pytest.raises(InputError) as caught:
        paper_motor.replace(
            friction={"dynamic": np.True_, "static": 1.0},
            drive={"signal": {"type": "fourier", "harmonics": np.float32(3.0)}},
        )
    assert [str(p) for p in caught.value.problems] == [
        "friction.dynamic: a friction coefficient is a plain number such as 0.16, not the "
        "boolean true",
        "drive.signal.harmonics: the number of harmonics is a whole number such as 5, not the "
        "number 3.0; write 3, without a decimal point or an exponent",
    ]


def test_replace_reads_a_pint_quantity_as_its_text(paper_motor: Motor) -> None:
    """A pint quantity was refused with "expected a length such as '25 um', got '50
    micrometer'", which names a length it would take as text."""
    import pint

    assert paper_motor.replace(stroke=pint.Quantity(50, "um")).stroke == 5e-5
    with pytest.raises(InputError) as caught:
        paper_motor.replace(stroke=pint.Quantity(50, "g"))
    assert str(caught.value) == "stroke: '50 gram' is a mass; expected a length such as '25 um'"


def test_replace_reads_a_pint_quantity_of_a_fraction_as_its_float(paper_motor: Motor) -> None:
    """pint.Quantity(Fraction(1, 40), "mm") was read as the text '1/40 millimeter', the
    number 1 and a unit '/40 millimeter': "the unit '/40 millimeter' has '/' without a
    unit before it", where a Fraction is taken as a friction coefficient or a kappa."""
    from fractions import Fraction

    import pint

    assert paper_motor.replace(stroke=pint.Quantity(Fraction(1, 40), "mm")).stroke == 2.5e-5
    with pytest.raises(InputError) as caught:
        paper_motor.replace(stroke=pint.Quantity(Fraction(1, 40), "g"))
    assert str(caught.value) == "stroke: '0.025 gram' is a mass; expected a length such as '25 um'"


def test_replace_refuses_a_measured_value_for_a_plain_number(paper_motor: Motor) -> None:
    """A Measured is a float, so one given where a plain number belongs was taken at its
    SI value: another motor's stroke as a friction coefficient, a length as kappa, where
    the file's '0.16 m' and a pint quantity of one are refused."""
    length = Measured(3.0, "m", 1.0, "3")
    with pytest.raises(InputError) as caught:
        paper_motor.replace(friction={"dynamic": Measured(0.16, "m", 1.0, "0.16"), "static": 0.2})
    assert str(caught.value) == (
        "friction.dynamic: a friction coefficient is a plain number such as 0.16, not '0.16 m'"
    )
    with pytest.raises(InputError) as caught:
        paper_motor.replace(drive={"slip_slip_kappa": length})
    assert (
        str(caught.value) == "drive.slip_slip_kappa: kappa is a plain number such as 2.0, not '3 m'"
    )
    with pytest.raises(InputError, match=r"^drive\.signal\.harmonics: .* not '3 m'$"):
        paper_motor.replace(drive={"signal": {"type": "fourier", "harmonics": length}})


def test_replace_checks_a_measured_value_as_its_text(paper_motor: Motor) -> None:
    """A Measured was taken as it was, whatever its kind: the slider mass given for the
    stroke made a stroke of 1.4 mm shown as '1.4 g', and a NaN stroke evaluated to NaN.
    One of another kind, not finite or not at its unit's scale is read as its text now,
    and refused as that text would be; the motor's own Measured are taken as they are."""
    cases = {
        "stroke": (paper_motor.slider_mass, "'1.4 g' is a mass; expected a length such as '25 um'"),
        "orientation": (
            paper_motor.stroke,
            "'25 um' is not an angle; expected an angle such as '0 deg'",
        ),
        "gravity": (
            Measured(math.nan, "m/s^2", 1.0, "nan"),
            "'nan m/s^2' does not start with a number; expected an acceleration such as "
            "'9.81 m/s^2'",
        ),
        "contact_force": (
            Measured(math.inf, "N", 1.0, "inf"),
            "'inf N' does not start with a number; expected a force such as '1 N'",
        ),
    }
    for name, (value, said) in cases.items():
        with pytest.raises(InputError) as caught:
            paper_motor.replace(**{name: value})
        assert str(caught.value) == f"{name}: {said}"
    # at a scale that is not its unit's, it is the value its text says: 30 um
    off = paper_motor.replace(stroke=Measured(3e-5, "um", 1.0, "30"))
    assert (float(off.stroke), off.stroke.scale) == (3e-5, 1e-6)
    kept = paper_motor.replace(stroke=paper_motor.stroke, gravity=Measured(1.62, "m/s^2", 1.0))
    assert kept.stroke is paper_motor.stroke
    assert float(kept.gravity) == 1.62


@pytest.mark.parametrize(
    ("number", "written"),
    [(np.float64(5e-5), "5e-05"), (Decimal("0.00005"), "0.00005"), (np.int64(25), "25")],
)
def test_replace_says_a_number_without_unit_in_its_digits(
    paper_motor: Motor, number: object, written: str
) -> None:
    """np.float64(5e-05) was told to write 'np.float64(5e-05) m', and Decimal('0.00005')
    "expected a length such as '25 um', got '0.00005'", not that it has no unit."""
    with pytest.raises(InputError) as caught:
        paper_motor.replace(stroke=number)
    assert str(caught.value) == (
        f"stroke: {written} has no unit; write it with one, such as '{written} m' or '{written} um'"
    )


@pytest.mark.parametrize(
    ("field", "written", "told"),
    [
        ("stroke: 25 um", "stroke: -1", "stroke: -1 has no unit; write a length above 0 with "
         "one, such as '25 um'"),
        ("stroke: 25 um", "stroke: 0", "stroke: 0 has no unit; write a length above 0"),
        ("gravity: 9.81 m/s^2", "gravity: -9.81", "gravity: -9.81 has no unit; write an "
         "acceleration of 0 or more with one, such as '9.81 m/s^2'"),
        # taken with a unit: the readings as before
        ("gravity: 9.81 m/s^2", "gravity: 0", "gravity: 0 has no unit; write it with one, "
         "such as '0 m/s^2'"),
        ("orientation: 0 deg", "orientation: -3", "orientation: -3 has no unit; write it "
         "with one, such as '-3 rad' or '-3 deg'"),
    ],
)  # fmt: skip
def test_a_number_without_unit_that_no_unit_makes_valid_is_given_the_example(
    tmp_path: Path, field: str, written: str, told: str
) -> None:
    """'stroke: -1' was told to write '-1 m' or '-1 um', which are out of range too."""
    path, text = _paper_motor_with(tmp_path, field, written)
    (problem,) = _problems(path)
    assert told in problem
    if "above 0" in told or "0 or more" in told:  # the fix it offers is taken
        _follow(problem, path, text, field, written)


@pytest.mark.parametrize(
    ("field", "written", "told"),
    [
        ("orientation: 0 deg", "orientation: 30", "orientation: 30 has no unit; write it with "
         "one, such as '30 deg'"),
        ("orientation: 0 deg", "orientation: -30", "orientation: -30 has no unit; write it "
         "with one, such as '-30 deg'"),
        ("stroke: 25 um", "stroke: 2000", "stroke: 2000 has no unit; write it with one, such "
         "as '2000 um'"),
        ("rod_mass: 2.6 g", "rod_mass: 2000", "rod_mass: 2000 has no unit; write it with "
         "one, such as '2000 g'"),
    ],
)  # fmt: skip
def test_a_number_without_unit_is_offered_in_the_units_that_make_it_valid(
    tmp_path: Path, field: str, written: str, told: str
) -> None:
    """'orientation: 30' was told to write '30 rad' or '30 deg', and '30 rad' was then
    refused as beyond 180 deg; 'stroke: 2000' offered '2000 m', beyond 1 m. A reading
    out of range is no longer offered, and the one offered is taken."""
    path, text = _paper_motor_with(tmp_path, field, written)
    (problem,) = _problems(path)
    assert problem.endswith(told)
    _follow(problem, path, text, field, written)


@pytest.mark.parametrize(
    ("field", "written", "told"),
    [
        ("orientation: 0 deg", "orientation: 200", "orientation: 200 has no unit; write it "
         "with one, such as '200 rad' or '200 deg', though both are out of range: the rod "
         "angle gamma lies within -180 deg .. 180 deg"),
        ("orientation: 0 deg", "orientation: -360", "though both are out of range: the rod "
         "angle gamma lies within -180 deg .. 180 deg"),
        ("stroke: 25 um", "stroke: 2e6", "stroke: 2e6 has no unit; write it with one, such "
         "as '2e6 m' or '2e6 um', though both are out of range: must be at least 1 pm"),
    ],
)  # fmt: skip
def test_a_number_without_unit_out_of_range_in_each_unit_offered_says_so(
    tmp_path: Path, paper_motor: Motor, field: str, written: str, told: str
) -> None:
    """'orientation: 200' was told to write '200 rad' or '200 deg', both refused next.
    One that a unit offered makes valid ('orientation: -30', as '-30 deg') is told as before
    (test_a_number_without_unit_that_no_unit_makes_valid_is_given_the_example)."""
    path, _ = _paper_motor_with(tmp_path, field, written)
    (problem,) = _problems(path)
    assert told in problem
    key, number = written.split(": ")
    with pytest.raises(InputError) as caught:  # from Python, in the same words
        paper_motor.replace(**{key: float(number)})
    assert told[told.index("though") :] in str(caught.value)  # 200.0 there: a float


def test_non_utf8(tmp_path: Path) -> None:
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"name: caf\xe9\n")
    assert _problems(path) == [
        "latin1.yaml:1:10: byte 0xe9 is not UTF-8 (it is 'é' in Latin-1 and Windows-1252, "
        "which the file may be saved in); save the file as UTF-8"
    ]


@pytest.mark.parametrize(
    ("byte", "named"),
    [
        (b"\xb5", "'µ' in Latin-1 and Windows-1252"),  # 'µm'
        (b"\xb0", "'°' in Latin-1 and Windows-1252"),  # '30 °'
        (b"\x96", "'–' in Windows-1252"),  # a dash, a C1 control in Latin-1
        (b"\xa0", "U+00A0 NO-BREAK SPACE in Latin-1 and Windows-1252"),  # not shown as ' '
        (b"\x81", None),  # no character in either
    ],
)
def test_a_byte_that_is_not_utf8_is_named_in_latin1(
    tmp_path: Path, byte: bytes, named: str | None
) -> None:
    """A file saved in Latin-1 or Windows-1252 ('25 \xb5m') was told its byte is not UTF-8,
    not what the byte is in the encoding it is most likely saved in."""
    path = tmp_path / "m.yaml"
    path.write_bytes(PAPER_MOTOR.read_bytes().replace(b"25 um", b"25 " + byte + b"m"))
    said = f" (it is {named}, which the file may be saved in)" if named else ""
    assert _problems(path) == [
        f"m.yaml:6:12: byte 0x{byte[0]:02x} is not UTF-8{said}; save the file as UTF-8"
    ]


@pytest.mark.parametrize(
    ("encoding", "named"),
    [
        ("utf-16-le", "UTF-16 (little-endian"),
        ("utf-16-be", "UTF-16 (big-endian"),
        ("utf-32-le", "UTF-32 (little-endian"),
        ("utf-32-be", "UTF-32 (big-endian"),
    ],
)
@pytest.mark.parametrize("text", ["ascii", "micro"])
def test_a_utf16_file_without_byte_order_mark_is_said_to_be_one(
    tmp_path: Path, encoding: str, named: str, text: str
) -> None:
    """Saved without a byte-order mark, UTF-16 was 'invalid YAML: control characters are
    not allowed' at 1:2 (its NUL bytes), or, holding a 'µ', 'byte 0xb5 is not UTF-8'."""
    motor = PAPER_MOTOR.read_text(encoding="utf-8")
    if text == "micro":
        motor = motor.replace("25 um", "25 µm")
    path = tmp_path / "m.yaml"
    path.write_bytes(motor.encode(encoding))
    assert _problems(path) == [
        f"m.yaml:1:1: the file is {named}, without a byte-order mark); save it as UTF-8"
    ]


@pytest.mark.parametrize(
    ("encoding", "named"),
    [("utf-16", "UTF-16"), ("utf-16-be", "UTF-16"), ("utf-32", "UTF-32")],
)
def test_a_utf16_file_is_said_to_be_one(tmp_path: Path, encoding: str, named: str) -> None:
    """What Windows' editors save as 'Unicode': it was said to hold a byte 0xff that is
    not UTF-8, at its first byte, its byte-order mark."""
    path = tmp_path / "m.yaml"
    mark = "\ufeff" if encoding.endswith("-be") else ""  # the codec adds none of its own
    path.write_bytes((mark + PAPER_MOTOR.read_text(encoding="utf-8")).encode(encoding))
    assert _problems(path) == [
        f"m.yaml:1:1: the file is {named} (its byte-order mark says so); save it as UTF-8"
    ]


@pytest.mark.parametrize(
    ("data", "where"),
    [
        ("name: Müller Ä \udcff\n".encode("utf-8", "surrogateescape"), "1:16"),  # characters
        (b"\xef\xbb\xbfname: T\xff\n", "1:8"),  # after a byte-order mark
        (b"name: T\rstroke: 25 um\r# caf\xe9\r", "3:6"),  # lines ended by CR alone
    ],
    ids=["after-umlauts", "after-a-bom", "cr-line-ends"],
)
def test_non_utf8_is_pointed_at_as_an_editor_counts(
    tmp_path: Path, data: bytes, where: str
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_bytes(data)
    [problem] = _problems(path)
    assert problem.startswith(f"bad.yaml:{where}: byte 0x")


def test_byte_order_mark_is_fine(tmp_path: Path) -> None:
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + PAPER_MOTOR.read_bytes())
    assert load_motor(path).name == "Hunstig 2013 test motor"


def test_too_large(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    path.write_bytes(b"# " + b"x" * MAX_BYTES + b"\n")
    assert _problems(path) == [
        f"big.yaml: is {MAX_BYTES + 3} bytes; motor files are limited to {MAX_BYTES} bytes (1 MiB)"
    ]


def test_text_too_large_is_refused_as_its_file_is(tmp_path: Path) -> None:
    """calc.parse_motor took any text, where the file of the same text is refused; the
    limit counts UTF-8 bytes, as the file's size does: 2**19 + 1 'µ' are fewer characters
    than the limit, twice as many bytes."""
    text = "# " + "\u00b5" * (MAX_BYTES // 2 + 1) + "\n"
    path = tmp_path / "big.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_motor(text, "big.yaml")
    told = [str(p) for p in caught.value.problems]
    assert told == [p.replace("bytes;", "bytes as UTF-8;") for p in _problems(path)]
    assert told == [f"big.yaml: is {MAX_BYTES + 5} bytes as UTF-8; motor files are limited to "
                    f"{MAX_BYTES} bytes (1 MiB)"]  # fmt: skip
    parse_motor(PAPER_MOTOR.read_text(encoding="utf-8") + "# " + "x" * (MAX_BYTES // 2) + "\n")


@pytest.mark.parametrize("where", ["25 um", "# mu_d"])  # in a value, in a comment
def test_text_read_with_surrogateescape_is_told_at_its_byte(tmp_path: Path, where: str) -> None:
    """A Latin-1 file read with errors='surrogateescape' holds U+DCB5 for its 'µ' byte:
    calc.parse_motor raised UnicodeEncodeError, a traceback where the file itself is one
    line. It is now told at the byte's line and column, as the file is."""
    data = PAPER_MOTOR.read_bytes()
    assert where.encode() in data
    path = tmp_path / "m.yaml"
    path.write_bytes(data.replace(where.encode(), where.encode().replace(b"u", b"\xb5", 1)))
    text = path.read_bytes().decode("utf-8", "surrogateescape")
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (told,) = (str(p) for p in caught.value.problems)
    (file_told,) = _problems(path)
    kept = ", kept as U+DCB5 by errors='surrogateescape'; "
    assert told == file_told.replace("; ", kept, 1)
    assert told.startswith("m.yaml:")


def test_a_lone_surrogate_is_told_at_its_place() -> None:
    """A surrogate no decoding made (half of a UTF-16 pair) cannot be encoded either."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_motor("\ufeff" + text + "#  \ud83d\n", "m.yaml")  # the BOM is not counted
    lines = text.count("\n")
    assert [str(p) for p in caught.value.problems] == [
        f"m.yaml:{lines + 1}:4: U+D83D is a lone surrogate, half of a UTF-16 pair and no "
        "character; remove it"
    ]


@pytest.mark.parametrize("name", ["m\x00.yaml", "m\ud800.yaml"], ids=["NUL", "surrogate"])
def test_a_path_no_file_can_have_is_one_line(tmp_path: Path, name: str) -> None:
    """calc.load_motor raised the ValueError (UnicodeEncodeError) of os.stat for a path
    given from Python that no file name can be, where its docstring promises InputError."""
    assert _problems(tmp_path / name, shown="m.yaml") == [
        "m.yaml: is no file name this system can have (it holds a NUL character or a lone "
        "surrogate); check the path"
    ]


def test_unreadable_paths(tmp_path: Path) -> None:
    assert _problems(tmp_path / "nope.yaml") == ["nope.yaml: no such file; check the path"]
    folder = tmp_path / "folder.yaml"
    folder.mkdir()
    assert _problems(folder) == ["folder.yaml: is a directory, not a motor file"]
    link = tmp_path / "link.yaml"
    link.symlink_to(tmp_path / "gone.yaml")
    assert _problems(link) == [  # what is wrong, and what would be right
        f"link.yaml: broken symbolic link to '{tmp_path / 'gone.yaml'}'; point it at the motor "
        "file, or give the file's own path"
    ]
    loop = tmp_path / "loop.yaml"
    loop.symlink_to(loop)  # was "cannot read: Too many levels of symbolic links"
    assert _problems(loop) == [
        "loop.yaml: symbolic links that lead back to themselves (or a chain of more than 40); "
        "give the motor file's own path"
    ]
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    assert _problems(fifo) == [  # what `inertia modes <(...)` is given
        "pipe.yaml: is not a regular file (a device, a pipe, a socket); save the motor file "
        "and give its path"
    ]


def test_permission_denied(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "secret.yaml"
    path.write_text("name: x\n")

    def refuse(self: Path, *args: object, **kwargs: object) -> None:
        raise PermissionError(13, "Permission denied")

    # CI runs as root, which reads every file whatever its mode: refuse the open instead
    monkeypatch.setattr(Path, "open", refuse)
    assert _problems(path) == ["secret.yaml: cannot read: Permission denied"]


def test_control_character(tmp_path: Path) -> None:
    path = tmp_path / "ctrl.yaml"
    path.write_bytes(b"name: a\x01b\n")
    lines = _problems(path)
    assert len(lines) == 1
    assert lines[0].startswith("ctrl.yaml:1:8: invalid YAML:")


def test_deep_nesting_is_refused() -> None:
    with pytest.raises(InputError, match="nested deeper than 32 levels"):
        parse_motor("name: " + "[" * 200 + "]" * 200 + "\n", "deep.yaml")


def test_huge_integer_is_refused() -> None:
    expected = (
        r"2:26: drive\.slip_slip_kappa: a number of 5000 digits is too long to read; "
        r"write it with an exponent, such as 1e300$"
    )
    with pytest.raises(InputError, match=expected):
        parse_motor("name: x\ndrive: {slip_slip_kappa: -" + "9" * 5000 + "}\n", "big.yaml")


@pytest.mark.parametrize(
    ("field", "number", "message"),
    [
        ("stick_slip_kappa", "0x" + "f" * 300, "a number of 362 digits is out of range: "
         "stick-slip modes need 1e-12 < kappa <= 1$"),
        ("slip_slip_kappa", "9" * 400, "a number of 400 digits is out of range: "
         "slip-slip modes need 1 < kappa <= 1e12$"),
    ],
)  # fmt: skip
def test_an_integer_beyond_a_float_is_out_of_range(field: str, number: str, message: str) -> None:
    """Finite, but beyond the largest float: out of the range, rather than 'not finite'."""
    with pytest.raises(InputError, match=rf"2:\d+: drive\.{field}: {message}"):
        parse_motor(f"name: x\ndrive: {{{field}: {number}}}\n", "big.yaml")


@pytest.mark.parametrize("field", ["stroke", "friction.dynamic", "drive.slip_slip_kappa"])
def test_a_hexadecimal_number_beyond_the_digit_limit_is_too_long(field: str) -> None:
    """0x and 4000 F: read by YAML, but beyond what Python writes in decimal (a traceback
    for the stroke, Python's own words for the others)."""
    text = PAPER_MOTOR.read_text(encoding="utf-8") + "\n"
    section, _, key = field.rpartition(".")
    huge = "0x" + "F" * 4000
    if section:
        text = re.sub(rf"(?m)^  {key}: .*$", f"  {key}: {huge}", text)
    else:
        text = re.sub(rf"(?m)^{key}: .*$", f"{key}: {huge}", text)
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (problem,) = caught.value.problems
    assert (problem.field, problem.message) == (
        field,
        "a number of 4000 digits is too long to read; write it with an exponent, such as 1e300",
    )


@pytest.mark.parametrize("huge", ["-0x" + "f" * 5000, "0b" + "1" * 20000, "-0o" + "7" * 6000])
def test_a_yaml11_number_beyond_the_digit_limit_is_text_without_a_hint(huge: str) -> None:
    """Signed hexadecimal and binary are text under YAML 1.2; beyond Python's digit limit
    the hint that writes them in decimal has no number to write (Python's own 'Exceeds
    the limit (4300 digits)' was the message)."""
    with pytest.raises(InputError) as caught:
        parse_motor(f"name: x\ndrive: {{slip_slip_kappa: {huge}}}\n", "big.yaml")
    (problem,) = [p for p in caught.value.problems if p.field == "drive.slip_slip_kappa"]
    assert problem.message.startswith("kappa is a plain number such as 2.0, not '")
    assert problem.message.endswith(f"' ({len(huge)} characters)")


def test_a_problem_inside_a_duplicate_key_is_named_by_that_key() -> None:
    """The value of a duplicate key is dropped, but what is wrong in it is said where it
    is: it was put under the reader's own marker, printed as '\\x00discard'."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    huge = "1" + "0" * 5000
    with pytest.raises(InputError) as caught:
        parse_motor(f"{text}drive: {{stick_slip_kappa: {huge}}}\ngravity: {huge}\n", "m.yaml")
    fields = [(p.field, p.message.split(";")[0]) for p in caught.value.problems]
    assert fields == [
        ("drive", "duplicate key (first written at line 13)"),
        ("drive", "a number of 5001 digits is too long to read"),
        ("gravity", "duplicate key (first written at line 12)"),
        ("gravity", "a number of 5001 digits is too long to read"),
    ]


def test_a_duplicate_key_on_the_line_of_the_first_says_its_column() -> None:
    """'first written at line 7', said on line 7, points nowhere new."""
    text = re.sub(
        r"friction:\n.*\n.*\n",
        "friction: {dynamic: 0.16, dynamic: 0.2, static: 0.176}\n",
        PAPER_MOTOR.read_text(encoding="utf-8"),
    )
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (problem,) = caught.value.problems
    assert (problem.field, problem.column) == ("friction.dynamic", 27)
    assert problem.message == "duplicate key (first written at column 12 of this line)"


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("  dynamic: 0,16", "friction.dynamic: a friction coefficient is a plain number such "
         "as 0.16, not '0,16'; write 0.16 (a decimal point, not a comma)"),
        ("  dynamic: 1,000", "friction.dynamic: a friction coefficient is a plain number such "
         "as 0.16, not '1,000'; write 1.000 or 1000 (a decimal point, not a comma, and none "
         "between thousands)"),
        # digits other than 0-9 (full-width, Arabic-Indic), which Python reads
        ("  dynamic: \uff10.\uff11\uff16", "friction.dynamic: a friction coefficient is a "
         "plain number such as 0.16, not '\uff10.\uff11\uff16'; write 0.16 (a number is "
         "written in the digits 0-9)"),
        # a minus as typeset (U+2212), as a quantity's is told
        ("  dynamic: \u22120.16", "friction.dynamic: a friction coefficient is a plain "
         "number such as 0.16, not '\u22120.16'; write -0.16 (a minus is the ASCII '-', not "
         "U+2212 MINUS SIGN), though -0.16 is out of range: must be positive"),
        # a power of ten as documents write it, as a quantity's '2.5×10⁻⁵ m' is told
        ("  dynamic: 1.6\u00d710^-1", "friction.dynamic: a friction coefficient is a plain "
         "number such as 0.16, not '1.6\u00d710^-1'; write 1.6e-1 (a power of ten is written "
         "with an 'e')"),
        ("  dynamic: 16 x 10\u207b\u00b2", "friction.dynamic: a friction coefficient is a "
         "plain number such as 0.16, not '16 x 10\u207b\u00b2'; write 16e-2 (a power of ten is "
         "written with an 'e')"),
        ("  dynamic: 1.6e-1*10**0", "friction.dynamic: a friction coefficient is a plain "
         "number such as 0.16, not '1.6e-1*10**0'"),  # an exponent already: no number read
    ],
)  # fmt: skip
def test_a_decimal_comma_is_told_the_number_to_write(line: str, message: str) -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("  dynamic: 0.16", line)
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert [f"{p.field}: {p.message}" for p in caught.value.problems] == [message]


@pytest.mark.parametrize(
    ("line", "written", "message"),
    [
        ("  dynamic: 0.16", "  dynamic: 1e400", "friction.dynamic: a friction coefficient must "
         "be a finite number such as 0.16, not 1e400"),  # the float is inf
        ("  dynamic: 0.16", "  dynamic: 1e-400", "friction.dynamic: 1e-400 is 0 in double "
         "precision, which is out of range: must be positive"),  # the float is 0
        ("drive:", "drive: {stick_slip_kappa: 0.1e-11}\nx:", "drive.stick_slip_kappa: 0.1e-11 "
         "is out of range: stick-slip modes need 1e-12 < kappa <= 1"),
        ("drive:", "drive: {signal: {type: fourier, harmonics: 1e1}}\nx:",
         "drive.signal.harmonics: the number of harmonics is a whole number such as 5, not the "
         "number 1e1; write 10, without a decimal point or an exponent"),  # not 10.0
        ("name: Hunstig 2013 test motor", "name: 1e3", "name: must be text, not the number "
         "1e3; quote it"),  # not 1000.0
    ],
)  # fmt: skip
def test_a_number_is_named_as_the_file_writes_it(line: str, written: str, message: str) -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(line, written)
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    messages = [f"{p.field}: {p.message}" for p in caught.value.problems]
    assert message in messages, messages


@pytest.mark.parametrize(
    ("written", "hint"),
    [("16 %", "; write 0.16 for 16 %"), ("17.6percent", "; write 0.176 for 17.6percent")],
)
def test_a_percentage_is_told_the_fraction_to_write(written: str, hint: str) -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("dynamic: 0.16", f"dynamic: {written}")
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert [p.message for p in caught.value.problems] == [
        f"a friction coefficient is a plain number such as 0.16, not '{written}'{hint}"
    ]


def test_a_percentage_beyond_the_range_is_told_so_with_its_fraction() -> None:
    """As the hints of a decimal comma do: 'write 1.5 for 150 %' alone would be followed
    only to be refused next."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace("stick_slip_kappa: 1.0", "stick_slip_kappa: 150 %"))
    assert [p.message for p in caught.value.problems] == [
        "kappa is a plain number such as 1.0, not '150 %'; write 1.5 for 150 %, though 1.5 "
        "is out of range: stick-slip modes need 1e-12 < kappa <= 1"
    ]


def test_the_percentage_of_a_long_one_is_shortened() -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace("dynamic: 0.16", "dynamic: 16." + "1" * 5000 + " %"))
    [problem] = caught.value.problems
    assert len(str(problem)) < 400  # each of the three quotes of it shortened
    assert problem.message.startswith("a friction coefficient is a plain number such as 0.16")
    assert problem.message.endswith("1111 % (5005 characters)")


def test_the_number_for_a_long_one_with_a_comma_is_shortened() -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace("dynamic: 0.16", "dynamic: 0," + "1" * 5000))
    [problem] = caught.value.problems
    assert len(str(problem)) < 400
    assert problem.message.endswith("1111111111 (5002 characters) (a decimal point, not a comma)")


def test_a_comment_without_a_space_before_it_is_told_so() -> None:
    """YAML reads '0.16#mu_d' as one piece of text, not 0.16 and a comment: said so, with
    the line to write, where the value before the '#' is one the key takes."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    text = text.replace("dynamic: 0.16", "dynamic: 0.16#mu_d")
    text = text.replace("stroke: 25 um", "stroke: 25 um#x_R")
    text = text.replace("slip_slip_kappa: 2.0", "slip_slip_kappa: 0.5#kappa")
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert sorted(p.message for p in caught.value.problems) == [
        "'25 um#x_R': a comment needs a space before its '#'; write '25 um #x_R'",
        "a friction coefficient is a plain number such as 0.16, not '0.16#mu_d'; a comment "
        "needs a space before its '#': write '0.16 #mu_d'",
        "kappa is a plain number such as 2.0, not '0.5#kappa'; a comment needs a space before "
        "its '#': write '0.5 #kappa', though 0.5 is out of range: slip-slip modes need 1 < "
        "kappa <= 1e12",
    ]
    fixed = text.replace("#", " #").replace("0.5 #kappa", "2.0")  # the fix is taken
    assert parse_motor(fixed).stroke == parse_motor(PAPER_MOTOR.read_text(encoding="utf-8")).stroke


def test_a_no_break_space_before_a_comment_is_named() -> None:
    """A no-break space (text pasted from a web page) before a '#' is no space to YAML, so
    the comment is part of the value: '25 um\u00a0# x' was told "cannot read the unit 'um #
    x'", and a number its plain "not '0.16 # x'", which look like a value and a comment."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    text = text.replace("dynamic: 0.16", "dynamic: 0.16\u00a0#mu_d")
    text = text.replace("stroke: 25 um", "stroke: 25 um\u00a0#x_R")
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    named = "a comment needs a space before its '#', and U+00A0 NO-BREAK SPACE is none to YAML"
    assert sorted(p.message for p in caught.value.problems) == [
        f"'25 um\u00a0#x_R': {named}; write '25 um #x_R'",
        "a friction coefficient is a plain number such as 0.16, not '0.16\u00a0#mu_d'; "
        f"{named}: write '0.16 #mu_d'",
    ]
    fixed = text.replace("\u00a0#", " #")  # the fix is taken
    assert parse_motor(fixed).stroke == parse_motor(PAPER_MOTOR.read_text(encoding="utf-8")).stroke


@pytest.mark.parametrize(
    ("old", "new"),
    [("stroke: 25 um ", 'stroke: "25 um#x_R" '),  # quoted: the '#' is the value's
     ("stroke: 25 um ", "stroke: '25 um#x_R' "),
     ("stroke: 25 um              # x_R,max", "stroke: |-\n  25 um#x_R"),  # a block scalar
     ("friction:\n  dynamic: 0.16            # mu_d\n  static: 0.176 ",
      "friction: {dynamic: 0.16#x, static: 0.176} "),
     ("  dynamic: 0.16            # mu_d\n", "  dynamic: 0.16#x\n    more\n")],  # over lines
)  # fmt: skip
def test_a_hash_that_can_be_no_comment_gets_no_comment_hint(old: str, new: str) -> None:
    """Inside quotes or a block scalar a '#' is text, in a flow collection the comment the
    hint wrote would swallow the '}' after it, and in a value run on over lines it would
    leave the next line without a key: such a value is refused as written, with no "a
    comment needs a space before its '#'"."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    assert old in text
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace(old, new))
    [problem] = caught.value.problems
    assert "comment" not in problem.message
    assert problem.message in (
        "'25 um#x_R': cannot read the unit 'um#x_R'; expected a length such as '25 um'",
        "a friction coefficient is a plain number such as 0.16, not '0.16#x'",
        "a friction coefficient is a plain number such as 0.16, not '0.16#x more'",
    )


def test_a_comment_without_a_space_is_told_so_in_a_block_mapping_inside_a_flow_one() -> None:
    """Only a flow collection keeps the hint back: a block mapping under a plain key, in a
    file that writes flow collections elsewhere, is told of its comment."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    text = text.replace("dynamic: 0.16", "dynamic: 0.16#x") + "points: [{kappa: 0.5}]\n"
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert any("a comment needs a space before its '#': write '0.16 #x'" in p.message
               for p in caught.value.problems)  # fmt: skip


@pytest.mark.parametrize(
    ("harmonics", "fix"),
    [("5.0#x", "; a comment needs a space before its '#': write '5 #x'"),
     ("1e1#x", "; a comment needs a space before its '#': write '10 #x'"),
     ("5.5#x", "")],
)  # fmt: skip
def test_a_comment_without_a_space_after_a_count_writes_a_whole_number(
    harmonics: str, fix: str
) -> None:
    """harmonics: 5.0#x was told "write '5.0 #x'", which is refused next (5.0 is no whole
    number); 5.5#x has no whole number to write."""
    signal = "drive:\n  signal:\n    type: fourier\n    harmonics: {}\n"
    text = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0] + signal.format(harmonics)
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert [p.message for p in caught.value.problems] == [
        f"the number of harmonics is a whole number such as 5, not '{harmonics}'{fix}"
    ]


def test_a_comment_without_a_space_after_a_quantity_out_of_range_says_so() -> None:
    """'-25 um#x_R' was told "write '-25 um #x_R'", refused next as out of range: said so
    at once, as of a plain number ('-1#mu_d': "though -1 is out of range")."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("stroke: 25 um", "stroke: -25 um#x")
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert [p.message for p in caught.value.problems] == [
        "'-25 um#x': a comment needs a space before its '#'; write '-25 um #x', though '-25 um' "
        "is out of range: must be at least 1 pm (1e-12 m), at most 1 m"
    ]


@pytest.mark.parametrize(
    ("written", "message"),
    [
        ("1.00000000000000001", "1.00000000000000001 is 1 in double precision, which is out of "
         "range: slip-slip modes need 1 < kappa <= 1e12; the nearest number taken is "
         "1.0000000000000002"),
        ("1.0", "1.0 is out of range: slip-slip modes need 1 < kappa <= 1e12"),  # as written
        ("0.5", "0.5 is out of range: slip-slip modes need 1 < kappa <= 1e12"),  # far from it
        # beside the border on the side refused, as written too: no rounding to blame
        ("0.99999999999999999", "0.99999999999999999 is out of range: slip-slip modes need 1 "
         "< kappa <= 1e12"),
    ],
)  # fmt: skip
def test_a_number_beyond_a_border_that_rounds_onto_it_is_told_so(
    written: str, message: str
) -> None:
    """slip_slip_kappa: 1.00000000000000001 was '1.00000000000000001 is out of range: ...
    need 1 < kappa', which it seems to meet: its float is 1."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace("slip_slip_kappa: 2.0", f"slip_slip_kappa: {written}"))
    assert [p.message for p in caught.value.problems] == [message]


def test_a_whole_number_is_not_told_a_decimal_one() -> None:
    """harmonics: 1,5 is no whole number either way; 1,000 is a thousand."""
    signal = "drive:\n  signal:\n    type: fourier\n    harmonics: {}\n"
    base = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0]
    messages = []
    for written in ("1,5", "1,000"):
        with pytest.raises(InputError) as caught:
            parse_motor(base + signal.format(written))
        messages += [p.message for p in caught.value.problems]
    assert messages == [
        "the number of harmonics is a whole number such as 5, not '1,5'",
        "the number of harmonics is a whole number such as 5, not '1,000'; write 1000 (no "
        "commas between thousands), though 1000 is out of range: the Fourier series needs at "
        "least 1 harmonic, and at most 100",
    ]


def test_the_hint_for_a_long_number_with_underscores_is_shortened() -> None:
    """The value and the number its hint writes are each shortened, as every long value
    a message quotes: the line stays readable (it was 611 characters)."""
    with pytest.raises(InputError) as caught:
        parse_motor("name: x\ndrive: {slip_slip_kappa: 1_" + "0" * 400 + "}\n", "big.yaml")
    (problem,) = [p for p in caught.value.problems if p.field == "drive.slip_slip_kappa"]
    assert problem.message.endswith(
        "; write it with an exponent (a YAML 1.2 number has no underscores)"
    )  # no number of 401 digits that could be written
    assert len(str(problem)) < 250


def test_an_integer_out_of_range_is_shortened() -> None:
    with pytest.raises(InputError) as caught:
        parse_motor("name: x\ndrive: {slip_slip_kappa: " + "9" * 300 + "}\n", "big.yaml")
    (problem,) = [p for p in caught.value.problems if p.field == "drive.slip_slip_kappa"]
    assert problem.message.startswith(
        "99999999999999999999999999999999999999999…9999999999 (300 digits) is out of range"
    )


@pytest.mark.parametrize(
    ("written", "hint"),
    [('"0.16"', True), ("'-.5'", True), ('"2e-1"', True), ("inf", False), ('"1_0"', False),
     ('"0.16 N"', False), ("'.5e1x'", False)],
)  # fmt: skip
def test_a_number_in_quotes_is_told_to_lose_them(written: str, hint: bool) -> None:
    text = (PAPER_MOTOR.read_text(encoding="utf-8")
            .replace("dynamic: 0.16 ", f"dynamic: {written} "))  # fmt: skip
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (message,) = [str(p) for p in caught.value.problems]
    assert "friction.dynamic: a friction coefficient is a plain number" in message
    assert message.endswith("; write it without quotes") is hint


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("\x1b[31mred", "must be one line of printable text; it holds a tab or control character"),
        ("a\x01b", "must be one line of printable text; it holds a tab or control character"),
        ("a\x9bb", "must be one line of printable text; it holds a tab or control character"),
        ("a\u2028b", "must be one line of text; it holds a line break (join the lines)"),
        ("a\x85b", "must be one line of text; it holds a line break (join the lines)"),
        (
            "Motor \u202eA 2",
            "must be one line of printable text; it holds U+202E RIGHT-TO-LEFT "
            "OVERRIDE, which would reorder the text shown after it (leave it out)",
        ),
        (
            "\u2067x",
            "must be one line of printable text; it holds U+2067 RIGHT-TO-LEFT "
            "ISOLATE, which would reorder the text shown after it (leave it out)",
        ),
        ("  ", "must not be blank; e.g. 'name: My motor'"),
        (  # printed blank, as a name of spaces does
            "\u200b \u2060",
            "must not be blank; it holds only U+200B ZERO WIDTH SPACE and U+2060 WORD JOINER, "
            "which cannot be seen; write a name",
        ),
        (
            "\ufeff",
            "must not be blank; it holds only U+FEFF ZERO WIDTH NO-BREAK SPACE, which "
            "cannot be seen; write a name",
        ),
    ],
)
def test_a_name_is_one_line_of_printable_text(paper_motor: Motor, name: str, message: str) -> None:
    """One control character or separator is as wrong as two (the pattern once let a
    single one through)."""
    with pytest.raises(InputError) as caught:
        paper_motor.replace(name=name)
    assert [str(p) for p in caught.value.problems] == [f"name: {message}"]
    assert paper_motor.replace(name="Ångström µ-drive №5 压电").name == "Ångström µ-drive №5 压电"
    # right-to-left letters and the marks that go with them are text like any other
    assert paper_motor.replace(name="מנוע \u200fא").name == "מנוע \u200fא"
    # beside letters, those that cannot be seen are text too (the joiner of an emoji)
    assert paper_motor.replace(name="Stage \U0001f468\u200d\U0001f52c").name.startswith("Stage")


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"])
def test_messages_that_read_the_line_find_it_with_any_line_break(newline: str) -> None:
    """The parser counts CR and CRLF as line breaks, as editors do; the messages that look
    at the line (a tab indent, a %YAML directive) count alike. (NEL and the Unicode
    separators, which it counts too and editors do not, are refused: see below.)"""
    cases = {
        ("%YAML 2.0", "---", "name: x"): "m.yaml:1:1: %YAML 2.0: motor files are read as YAML 1.2",
        ("name: x", "friction:", "\tdynamic: 0.1"): "m.yaml:3:1: invalid YAML: a tab indents",
    }
    for lines, expected in cases.items():
        with pytest.raises(InputError) as caught:
            parse_motor(newline.join(lines) + newline, "m.yaml")
        assert str(caught.value.problems[0]).startswith(expected)


@pytest.mark.parametrize("char", ["\u2028", "\u2029", "\x85"])
@pytest.mark.parametrize(
    ("original", "written", "where"),
    [
        # a key after it in a comment was read: gravity 20 m/s^2, shown as a comment
        ("orientation: 0 deg         # gamma", "orientation: 0 deg  # gamma{}gravity: 20 m/s^2",
         "11:28"),
        # the lines below were numbered one more than an editor numbers them
        ("stroke: 25 um              # x_R,max", "stroke: 25 um  # x_R,max{}", "6:25"),
        ("description: Fixed", "description: Fix{}ed", "3:17"),  # was 4:1, 'no ': ''
        ("name: Hunstig 2013 test motor", 'name: "Hunstig{}2013"', "2:15"),
    ],
)  # fmt: skip
def test_a_line_break_that_editors_do_not_show_is_refused_where_they_show_it(
    char: str, original: str, written: str, where: str
) -> None:
    """U+2028, U+2029 and NEL, which the parser reads as line breaks (as YAML 1.1 does)
    and editors and YAML 1.2 read as text: the parser's lines were not an editor's."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    line = next(line for line in text.splitlines() if line.startswith(original))
    bad = text.replace(line, written.format(char) + line[len(original) :])
    hidden = "gravity: 20" in bad
    if hidden:
        bad = bad.replace("gravity: 9.81 m/s^2\n", "")
    with pytest.raises(InputError) as caught:
        parse_motor(bad, "m.yaml")
    name = {"\u2028": "U+2028 LINE SEPARATOR", "\u2029": "U+2029 PARAGRAPH SEPARATOR",
            "\x85": "U+0085 NEXT LINE"}[char]  # fmt: skip
    assert [str(p) for p in caught.value.problems] == [
        f"m.yaml:{where}: {name} here is a line break to the YAML reader, though not to "
        "editors (nor to YAML 1.2); remove it, or break the line with a plain line break"
    ]
    parse_motor(bad.replace(char, "\n" if hidden else ""))  # nothing else is wrong


def test_a_file_of_lines_separated_by_u2028_is_one_line_to_an_editor() -> None:
    with pytest.raises(InputError) as caught:
        parse_motor("name: x\u2028friction:\u2028\tdynamic: 0.1\u2028", "m.yaml")
    assert str(caught.value.problems[0]).startswith("m.yaml:1:8: U+2028 LINE SEPARATOR here")


@pytest.mark.parametrize(("angle", "gamma"), [("200 grad", math.pi), ("-200 grad", -math.pi),
                                              ("0.5 turn", math.pi)])  # fmt: skip
def test_an_angle_on_its_bound_but_for_rounding_is_the_bound(angle: str, gamma: float) -> None:
    """200 grad converts to pi + 1 ulp (the grad's scale is rounded): it is 180 deg, the
    bound, not beyond it; 180.0001 deg still is."""
    paper = PAPER_MOTOR.read_text(encoding="utf-8")
    text = paper.replace("orientation: 0 deg", f"orientation: {angle}")
    assert f"orientation: {angle}" in text
    motor = parse_motor(text, "m.yaml")
    assert float(motor.orientation) == gamma
    assert str(motor.orientation) == angle
    with pytest.raises(InputError, match=r"'180\.0001 deg' is out of range"):
        parse_motor(paper.replace("orientation: 0 deg", "orientation: 180.0001 deg"))


@pytest.mark.parametrize(
    ("written", "value"),
    [("10", 10), ("-7", -7), ("+7", 7), ("010", 10), ("0o10", 8), ("0x1F", 31),
     ("1.5", 1.5), (".5", 0.5), ("1.", 1.0), ("1e3", 1000.0), (".5e1", 5.0), ("-.inf", -math.inf),
     ("true", True), ("FALSE", False), ("~", None), ("Null", None), ("", None),
     ("1_0", "1_0"), ("0b1", "0b1"), ("-0x1F", "-0x1F"), ("+0o7", "+0o7"), ("0o8", "0o8"),
     ("2024-01-01", "2024-01-01"), ("2001-12-14t21:59:43.10-05:00", "2001-12-14t21:59:43.10-05:00"),
     ("yes", "yes"), ("on", "on"), ("NaN", "NaN"), ("1e", "1e"), ("<<", "<<"), ("=", "=")],
)  # fmt: skip
def test_plain_scalars_read_by_the_yaml_1_2_core_schema(written: str, value: object) -> None:
    """Integers [-+]?[0-9]+, 0o and 0x; floats; true/false; null; all else is text, where
    ruamel's own rules read 1_0 as 10, 0b1 as 1 and 2024-01-01 as a date, as in YAML 1.1."""
    from calc.yamlfile import parse_document

    read = parse_document(f"k: {written}\n", "x").data["k"]
    assert type(read) is type(value)
    assert read == value


@pytest.mark.parametrize("key", ["name", "description"])
def test_a_date_is_text(key: str) -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    motor = parse_motor(text.replace(f"{key}: ", f"{key}: 2024-01-01  # "))
    assert getattr(motor, key) == "2024-01-01"


@pytest.mark.parametrize("section", ["drive", "actuator", "requirements"])
def test_an_empty_optional_section_holds_its_defaults(section: str) -> None:
    """`drive:` with nothing under it was refused as not a mapping, where an empty
    `actuator:` or `requirements:` was read as none."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0] + f"{section}:\n"
    motor = parse_motor(text)
    assert motor.drive.stick_slip_kappa == 1.0
    assert motor.drive.slip_slip_kappa == 2.0
    assert motor.drive.signal is None
    assert getattr(motor, section) == (motor.drive if section == "drive" else None)


@pytest.mark.parametrize(
    ("angle", "hint"),
    [("3.1416 rad", "3.1416 rad is pi rounded, just beyond 180 deg: write '180 deg'"),
     ("-3.142 rad", "-3.142 rad is -pi rounded, just beyond -180 deg: write '-180 deg'"),
     ("3.1416 radian", "3.1416 radian is pi rounded, just beyond 180 deg: write '180 deg'"),
     ("3.15 rad", "did you mean '3.15 deg'?"), ("30 rad", "did you mean '30 deg'?")],
)  # fmt: skip
def test_an_angle_in_radians_just_beyond_pi_is_pi_rounded(angle: str, hint: str) -> None:
    """pi rounded up to the digits written (3.1416 is 7e-6 beyond, within half of its last
    digit) was told 'did you mean 3.1416 deg'; 3.15 is beyond pi by more than that."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "orientation: 0 deg", f"orientation: {angle}"
    )
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (problem,) = caught.value.problems
    assert problem.message.endswith(f"lies within -180 deg .. 180 deg; {hint}")


@pytest.mark.parametrize(
    ("key", "section", "message"),
    [
        ("stick_slip_kappa: 1.0", None,
         "unknown key at the top level; 'stick_slip_kappa' goes under 'drive'"),
        ("signal: {type: ideal}", None,
         "unknown key at the top level; 'signal' goes under 'drive'"),
        ("max_frequency: 5 kHz", None,
         "unknown key at the top level; 'max_frequency' goes under 'actuator' or 'requirements'"),
        ("Min_Velocity: 30 mm/s", None,
         "unknown key at the top level; 'min_velocity' goes under 'requirements'"),
        ("harmonics: 5", "drive",
         "unknown key under 'drive'; 'harmonics' goes under 'drive.signal'"),
        ("stroke: 25 um", "drive", "unknown key under 'drive'; 'stroke' goes at the top level"),
        ("Slip_Slip_Kappa: 2.0", "drive", "unknown key; did you mean 'slip_slip_kappa'?"),
        ("mu_0: 0.2", None, "unknown key; this value goes under 'friction.static'"),
        # speed for velocity: not 'did you mean min_step', which it looks more like
        ("min_speed: 30 mm/s", "requirements", "unknown key; did you mean 'min_velocity'?"),
        ("Min_Speed: 30 mm/s", "requirements", "unknown key; did you mean 'min_velocity'?"),
    ],
)  # fmt: skip
def test_a_key_of_another_section_is_told_where_it_goes(
    key: str, section: str | None, message: str
) -> None:
    """Only the paper's symbols (m_R, mu_0) were told where they go; a key of another
    section got the list of this one's keys, and a key in other case no guess."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0]  # its last section
    text += f"{key}\n" if section is None else f"{section}:\n  {key}\n"
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert message in [p.message for p in caught.value.problems]


@pytest.mark.parametrize(
    ("key", "field"),
    [('"stroke ": 25 um', "'stroke '"), ('" stroke": 25 um', "' stroke'"), ('"": 1', "''"),
     ('friction: {"static ": 0.176, dynamic: 0.16}', "friction.'static '")],
)  # fmt: skip
def test_a_key_with_spaces_at_its_ends_is_quoted(key: str, field: str) -> None:
    """'"stroke ": 25 um' was told 'stroke : unknown key; did you mean 'stroke'?', the
    space hard to see and the key seemingly the one it should be."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    line = "stroke: 25 um" if "stroke" in key else "friction:"
    text = "\n".join(
        key if row.startswith(line) else row
        for row in text.splitlines()
        if not (line == "friction:" and row.startswith("  "))
    )
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert field in [p.field for p in caught.value.problems], caught.value.problems


@pytest.mark.parametrize("written", ["1" + "0" * 400, ".nan", "-.inf"])
def test_a_number_beyond_a_float_without_a_unit_is_refused(written: str) -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("stroke: 25 um", f"stroke: {written}")
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (problem,) = caught.value.problems
    assert " has no unit; write " in problem.message


@pytest.mark.parametrize(
    ("dynamic", "static"),
    [("0.29137883496110456", "29.137883496110458"), ("4.495461156822593", "449.5461156822593")],
)
def test_static_friction_100_times_the_sliding_as_its_ratio_rounds_is_taken(
    dynamic: str, static: str
) -> None:
    """mu_0 one float above 100 * mu_d, as the product rounds, is 100 times mu_d as the
    quotient rounds: it was refused as 'mu_0 = ... is 100 times mu_d', of a limit of 'at
    most 100 times'. The ratio the message writes is the one the check compares."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    text = text.replace("dynamic: 0.16", f"dynamic: {dynamic}")
    text = text.replace("static: 0.176", f"static: {static}")
    assert float(static) / float(dynamic) == 100.0
    motor = parse_motor(text)
    assert (motor.friction.dynamic, motor.friction.static) == (float(dynamic), float(static))


@pytest.mark.parametrize(("dynamic", "static"), [("0.3621", "36.21"), ("0.0007", "0.07")])
def test_static_friction_100_times_the_sliding_as_written_is_taken(
    dynamic: str, static: str
) -> None:
    """mu_0 = 100 mu_d in the decimals written, whose floats' quotient rounds above 100
    (100.00000000000001), was refused as 'mu_0 = 36.21 is 100.00000000000001 times mu_d
    = 0.3621'; one digit more is still refused."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("dynamic: 0.16", f"dynamic: {dynamic}")
    assert float(static) / float(dynamic) > 100.0
    motor = parse_motor(text.replace("static: 0.176", f"static: {static}"))
    assert (motor.friction.dynamic, motor.friction.static) == (float(dynamic), float(static))
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace("static: 0.176", f"static: {static}01"))
    (problem,) = caught.value.problems
    assert problem.message.startswith(f"mu_0 = {static}01 is 100.")


@pytest.mark.parametrize(
    ("dynamic", "ratio"),
    [("4.9e-324", "more than 1e308"), ("1e-300", "1.76e299"), ("0.001", "176")],
)
def test_static_friction_far_beyond_100_times_the_sliding_is_told_a_number(
    dynamic: str, ratio: str
) -> None:
    """mu_d = 4.9e-324 made the ratio overflow, said as 'mu_0 = 0.176 is inf times mu_d'."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("dynamic: 0.16", f"dynamic: {dynamic}")
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    messages = [p.message for p in caught.value.problems]
    assert any(m.startswith(f"mu_0 = 0.176 is {ratio} times mu_d = ") for m in messages), messages


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("name: x\nstroke 25 um\n",
         "m.yaml:2:1: invalid YAML: this line has no ': ' after its key; write 'stroke: 25 um'"),
        ("name x\nstroke: 25 um\n",  # the next line is read on as part of line 1
         "m.yaml:1:1: invalid YAML: this line has no ': ' after its key, and the next is read "
         "as part of it; write 'name: x'"),
        ("name:x\nstroke: 25 um\n",
         "m.yaml:1:1: invalid YAML: a key needs a space after its ':', or this line and the next "
         "are read as one value; write 'name: x'"),
        ("name: x\nstroke:25 um\nrod_mass: 1 g\n",  # read as a key 'stroke:25 um rod_mass'
         "m.yaml:2:1: invalid YAML: a key needs a space after its ':'; write 'stroke: 25 um'"),
        ("name: x\nstroke:25 um  # x_R\n",  # the last line
         "m.yaml:2:1: invalid YAML: a key needs a space after its ':'; write 'stroke: 25 um'"),
        ("name x  # the motor\nstroke: 25 um\n",  # a file begun as one text
         "m.yaml:1:1: invalid YAML: this line has no ': ' after its key; write 'name: x  # the "
         "motor'"),
        ("name:x  # the motor\nstroke: 25 um\n",
         "m.yaml:1:1: invalid YAML: a key needs a space after its ':'; write 'name: x'"),
        # no key before the text ('0.16 g'): no fix such as '0.16: g', the parser's words
        ("name: x\n0.16 g\nstroke: 1 um\n",
         "m.yaml:3:1: invalid YAML: could not find expected ':' (while scanning a simple key)"),
        ("name? x\nstroke: 25 um\n",  # not 'name?: x', a key no motor file has
         "m.yaml:1:1: invalid YAML: this line has no ': ' after its key, and the next is read "
         "as part of it"),
        ("name: a: b\n",
         "m.yaml:1:8: invalid YAML: a ': ' within a value; quote the value: write "
         "'name: \"a: b\"'"),
        ("name: x\n  stroke: 25 um\n",
         "m.yaml:2:3: invalid YAML: this line is indented deeper than the key of line 1, which "
         "has a value, and is read as part of that value; indent it as that key, or quote the "
         "value if this line continues it"),
        ("points:\n  - kappa: 0.5\n      stick: 1\n",  # the key of a list item
         "m.yaml:3:7: invalid YAML: this line is indented deeper than the key of line 2, which "
         "has a value, and is read as part of that value; indent it as that key, or quote the "
         "value if this line continues it"),
        ("points:\n  - kappa 0.5\n    mode: x\n",
         "m.yaml:2:5: invalid YAML: this line has no ': ' after its key, and the next is read "
         "as part of it; write 'kappa: 0.5'"),
        ("friction:\n  dynamic: 0.16\n static: 0.176\n",
         "m.yaml:3:2: invalid YAML: this line is indented by 1 space, as no key above it is "
         "(they are indented by 0 or 2); indent it as the other keys of its mapping"),
        ("points:\n  - kappa: 0.5\n mode: x\n",  # neither the '- ' nor the key of line 2
         "m.yaml:3:2: invalid YAML: this line is indented by 1 space, as no key above it is "
         "(they are indented by 0 or 2 or 4); indent it as the other keys of its mapping"),
        ("contact_force: 1 N  # F_Mfriction:\n  dynamic: 0.16\n",  # a line break lost
         "m.yaml:2:3: invalid YAML: this line is indented deeper than the key of line 1, which "
         "has a value, not keys under it; indent it as that key"),
        ("name: x\nstroke: [25 um\nslider_mass: 1 g\n",
         "m.yaml:2:9: invalid YAML: the list begun with '[' here is not closed; end it with "
         "']', or quote the value if the '[' is part of its text"),
        ("friction: {dynamic: 0.16 static: 0.176}\n",
         "m.yaml:1:32: invalid YAML: a ',' or '}' is missing here, in the mapping begun with "
         "'{' at column 11; separate its items with ', '"),
        ("points: [\n  {kappa: 0.5}\n  {kappa: 2}\n]\n",  # a list over lines, a ',' missing
         "m.yaml:3:3: invalid YAML: a ',' or ']' is missing here, in the list begun with '[' at "
         "line 1, column 9; separate its items with ', '"),
        ("name: x\nstroke: [25 um\n",  # to the end of the file
         "m.yaml:2:9: invalid YAML: the list begun with '[' here is not closed; end it with "
         "']', or quote the value if the '[' is part of its text"),
        ('name: "x\nstroke: 25 um\n',
         "m.yaml:1:7: invalid YAML: the value quoted with \" here is not closed; end it with \""),
        ('name: "x" y\n',
         "m.yaml:1:11: invalid YAML: more text after the value's closing \"; write it within "
         "the quotes"),
        ("name: [x] y\n",
         "m.yaml:1:11: invalid YAML: more text after the closing ]; quote the whole value: "
         "write 'name: \"[x] y\"'"),
        ("name: x\n- kappa: 0.5\n",  # 'points:', which it once suggested, is no key
         "m.yaml:2:1: invalid YAML: a list item where a key is expected; a motor file holds no "
         "lists: remove the '-'"),
        ("drive:\n  slip_slip_kappa: - 2.0\n",
         "m.yaml:2:20: invalid YAML: a list item ('- ') cannot start on the line of its key, and "
         "a motor file holds no lists; write 'slip_slip_kappa: 2.0', or 'slip_slip_kappa: "
         "-2.0' for a negative number (no space after its '-')"),
        ("points:\n  - kappa: 0.5\n  kappa: 2\n",
         "m.yaml:3:3: invalid YAML: this line, within the list begun at line 2, is no item of "
         "it; start it with '- ' as the items are, or indent it as the keys of the item above"),
        ("name: @x\n",
         "m.yaml:1:7: invalid YAML: a value cannot start with '@', which YAML reserves; quote "
         "it: write 'name: \"@x\"'"),
        ("name: x\n`stroke: 25 um\n",
         "m.yaml:2:1: invalid YAML: '`' cannot start a key, as YAML reserves it; remove it"),
        # what has no better words keeps the parser's
        ("name: x\n!stroke: 25 um\n", "m.yaml:3:1: invalid YAML: could not find expected ':' "
         "(while scanning a simple key)"),
    ],
)  # fmt: skip
def test_a_syntax_error_is_said_with_its_fix(text: str, problem: str) -> None:
    """The parser's words ('mapping values are not allowed in this context', 'did not find
    expected key (while parsing a block mapping)') said neither what was wrong in the
    file's terms nor what to write, and pointed at the ':' or token where the parser
    stopped, often a line below the one to mend."""
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [problem]


def _written_fix(message: str) -> str:
    """The text a syntax message says to write: what its last "write '...'" quotes."""
    return message.rsplit("write '", 1)[1].rsplit("'", 1)[0]


@pytest.mark.parametrize(
    ("text", "line"),
    [("description: stored in C:\\motors: test\n", 1),  # '\m' is no escape in "..."
     ("description: a\\tb: c\n", 1),  # '\t' would read as a tab
     ("name: x\nstroke: @25 um\\x\n", 2)],
)  # fmt: skip
def test_a_syntax_fix_that_quotes_a_backslash_keeps_it(text: str, line: int) -> None:
    """A value quoted in double quotes for its fix has its '\\' written '\\\\': in double
    quotes a backslash starts an escape ('C:\\motors' is refused, 'a\\tb' holds a tab)."""
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    [problem] = [p for p in caught.value.problems if "invalid YAML" in p.message]
    fix = _written_fix(problem.message)
    lines = text.splitlines()
    lines[line - 1] = fix
    document = parse_document("\n".join(lines) + "\n", "m.yaml")
    key, _, value = text.splitlines()[line - 1].partition(": ")
    assert document.data[key] == value


@pytest.mark.parametrize(
    ("text", "problem"),
    [("name: x\nfriction: {dynamic: @1, static: 2}\n",  # the fix quoted the rest of the line
      "m.yaml:2:21: invalid YAML: a value cannot start with '@', which YAML reserves; quote "
      "it: write '\"@1\"'"),
     ("name: x\nfriction: [0.16, @b]\n",  # no key: an item of a flow list
      "m.yaml:2:18: invalid YAML: '@' cannot start a key or value, as YAML reserves it; quote "
      "it: write '\"@b\"'"),
     ('name: x\nstroke: "25 um" @\n',  # no key: text after a quoted value
      "m.yaml:2:17: invalid YAML: found character that cannot start any token (while "
      "scanning for the next token)")],
)  # fmt: skip
def test_a_reserved_character_in_a_flow_collection_or_after_a_value(
    text: str, problem: str
) -> None:
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [problem]


def test_a_colon_in_a_value_over_three_lines_is_no_key_without_its_colon() -> None:
    """The second line of a value that runs over lines is no key: it was told 'this line
    has no ': ' after its key; write 'text: that'', which would make it one."""
    text = "description: a long\n  text that\n  goes on: and on\n"
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [
        "m.yaml:3:10: invalid YAML: a ': ' within the value of line 1, which runs on to this "
        "line; quote the value"
    ]


@pytest.mark.parametrize(
    ("text", "problem"),
    [("friction: - dynamic: 0.16\n",  # 'friction: dynamic: 0.16' is refused in turn
      "m.yaml:1:11: invalid YAML: a list item ('- ') cannot start on the line of its key, and "
      "a motor file holds no lists; write 'dynamic: 0.16' on a line of its own below "
      "'friction:', indented"),
     ("orientation: - 30 deg\n",  # '30 deg' would turn the angle round
      "m.yaml:1:14: invalid YAML: a list item ('- ') cannot start on the line of its key, and "
      "a motor file holds no lists; write 'orientation: 30 deg', or 'orientation: -30 deg' "
      "for a negative number (no space after its '-')")],
)  # fmt: skip
def test_a_list_item_is_told_that_a_motor_file_has_no_lists(text: str, problem: str) -> None:
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert [str(p) for p in caught.value.problems if "invalid YAML" in p.message] == [problem]


@pytest.mark.parametrize(
    ("text", "problem"),
    [("name: 'it's fine'\n",
      "m.yaml:1:11: invalid YAML: a ' within a value quoted with ' ends it; write it twice: "
      "write 'name: 'it''s fine''"),
     ('name: "say "hi" now"  # c\n',
      "m.yaml:1:13: invalid YAML: a \" within a value quoted with \" ends it; write it \\\": "
      "write 'name: \"say \\\"hi\\\" now\"'")],
)  # fmt: skip
def test_a_quote_within_a_value_of_its_quotes_is_told_so(text: str, problem: str) -> None:
    """'more text after the value's closing '; write it within the quotes' said of
    'it's fine', whose text is within them: its apostrophe ended the value."""
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    [found] = caught.value.problems
    assert str(found) == problem
    assert parse_document(f"name: {_written_fix(found.message)[6:]}\n", "m").data["name"] in (
        "it's fine",
        'say "hi" now',
    )


@pytest.mark.parametrize(
    ("line", "section", "hint"),
    [
        ("mode: CONTINUOUS-SLIP-SLIP", "requirements", "did you mean 'continuous-slip-slip'?"),
        ("mode: Discrete-Stick-Slip", "requirements", "did you mean 'discrete-stick-slip'?"),
        ("direction: BOTH", "requirements", "did you mean 'both'?"),
        ("direction: POSITIVE", "requirements", "did you mean 'positive'?"),
        ("signal: {type: FOURIER, harmonics: 5}", "drive", "did you mean 'fourier'?"),
    ],
)
def test_a_choice_in_another_case_is_told_the_one_to_write(
    line: str, section: str, hint: str
) -> None:
    """A file's choices are taken as written, but one in capitals got no guess where a key
    in capitals did ('STROKE' -> 'stroke'): 'BOTH' was told only the list of choices."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0]  # its last section
    text += f"{section}:\n  {line}\n"
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    (problem,) = caught.value.problems
    assert problem.message.endswith(f"; {hint}")


@pytest.mark.parametrize(
    ("line", "hint"),
    [
        ("direction: positive, negative", "for both directions write 'both'"),
        ("direction: [positive, negative]", "for both directions write 'both'"),
        ("direction: negative and positive", "for both directions write 'both'"),
        ("direction: [negative]", "write one value, 'negative', not a list"),
        ("mode: [continuous-slip-slip]", "write one value, 'continuous-slip-slip', not a list"),
    ],
)
def test_two_choices_at_once_are_told_the_one_that_means_them(line: str, hint: str) -> None:
    """'positive, negative' was told "did you mean 'positive'?", which drops the one the
    user also wanted, and a list of one choice got no hint at all."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0]
    with pytest.raises(InputError) as caught:
        parse_motor(f"{text}requirements:\n  {line}\n", "m.yaml")
    (problem,) = caught.value.problems
    assert problem.message.endswith(f"; {hint}")


@pytest.mark.parametrize(
    ("written", "problem"),
    [
        ("stroke :25 um", "6:1: invalid YAML: a key is followed by ': ', not ' :'; write "
         "'stroke: 25 um'"),
        ("stroke::25 um", "6:1: invalid YAML: a key is followed by ': ', not '::'; write "
         "'stroke: 25 um'"),
        ("stroke = 25 um", "6:1: invalid YAML: a key is followed by ': ', not ' ='; write "
         "'stroke: 25 um'"),
        ("stroke=25 um", "6:1: invalid YAML: a key is followed by ': ', not '='; write "
         "'stroke: 25 um'"),  # was pointed at line 7, in the parser's words
        ("stroke; 25 um", "6:1: invalid YAML: a key is followed by ': ', not ';'; write "
         "'stroke: 25 um'"),
        ("  dynamic :0.16", "9:3: invalid YAML: a key is followed by ': ', not ' :', or the "
         "next line is read as part of this one; write 'dynamic: 0.16'"),
        ("  dynamic = 0.16", "9:3: invalid YAML: a key is followed by ': ', not ' =', or the "
         "next line is read as part of this one; write 'dynamic: 0.16'"),
        # ':=' of Make, Pascal, Go: was told to write 'stroke: = 25 um'
        ("stroke:= 25 um", "6:1: invalid YAML: a key is followed by ': ', not ':='; write "
         "'stroke: 25 um'"),
        ("stroke:=25 um", "6:1: invalid YAML: a key is followed by ': ', not ':='; write "
         "'stroke: 25 um'"),
        ("stroke := 25 um", "6:1: invalid YAML: a key is followed by ': ', not ' :='; write "
         "'stroke: 25 um'"),
        ("  dynamic:= 0.16", "9:3: invalid YAML: a key is followed by ': ', not ':=', or the "
         "next line is read as part of this one; write 'dynamic: 0.16'"),
    ],
)  # fmt: skip
def test_a_key_followed_by_other_than_its_colon_and_space_is_told_the_line_to_write(
    written: str, problem: str
) -> None:
    """'stroke :25 um' and 'stroke::25 um' were told to write 'stroke: :25 um', which
    moves the ':' into the value, and 'stroke = 25 um' (the '=' of INI and TOML) 'stroke:
    = 25 um'; the fix named is the line that loads."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    original = next(line for line in text.splitlines() if line.startswith(written[:6]))
    bad = text.replace(original, written)
    with pytest.raises(InputError) as caught:
        parse_motor(bad, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [f"m.yaml:{problem}"]
    parse_motor(bad.replace(written, " " * _indent_of(written) + _written_fix(problem)))


def _indent_of(line: str) -> int:
    return len(line) - len(line.lstrip(" "))


@pytest.mark.parametrize(
    ("original", "written", "problem"),
    [
        ("stroke: 25 um", "stroke:\u00a025 um", "6:8: invalid YAML: U+00A0 NO-BREAK SPACE here "
         "is no space to YAML; write 'stroke: 25 um'"),  # was 7:1, "could not find ':'"
        ("stroke: 25 um", "stroke\uff1a 25 um", "6:7: invalid YAML: U+FF1A FULLWIDTH COLON "
         "here is no ':' to YAML; write 'stroke: 25 um'"),
        ("stroke: 25 um", "stroke:\u3000 25 um", "6:8: invalid YAML: U+3000 IDEOGRAPHIC SPACE "
         "here is no space to YAML; write 'stroke: 25 um'"),
        ("stroke: 25 um", "stroke:\u200b25 um", "6:8: invalid YAML: U+200B ZERO WIDTH SPACE "
         "here, which cannot be seen, is no space to YAML; write 'stroke: 25 um'"),
        ("  static: 0.176", "  static:\u00a00.176", "10:10: invalid YAML: U+00A0 NO-BREAK "
         "SPACE here is no space to YAML; write 'static: 0.176'"),
        # was 'line 10 is indented deeper than the key of line 9', where the space is
        ("  dynamic: 0.16", "\u00a0\u00a0dynamic: 0.16", "9:1: invalid YAML: two U+00A0 "
         "NO-BREAK SPACE characters indent this line; YAML indents with spaces only"),
        ("  dynamic: 0.16", "  dynamic:\u00a00.16", "9:11: invalid YAML: U+00A0 NO-BREAK "
         "SPACE here is no space to YAML; write 'dynamic: 0.16'"),
        # parsed, as keys no motor file has: named by the character, which cannot be told
        # from a space in the message
        ("stroke: 25 um", "stroke\u00a0: 25 um", "6:1: stroke\u00a0: unknown key; it holds "
         "U+00A0 NO-BREAK SPACE, which YAML does not read as a space; write 'stroke'"),
        ("stroke: 25 um", "\u00a0stroke: 25 um", "6:1: \u00a0stroke: unknown key; it starts "
         "with U+00A0 NO-BREAK SPACE, which YAML does not read as a space; write 'stroke' at "
         "the start of the line"),
        ("  static: 0.176", "\u00a0\u00a0static: 0.176", "10:1: \u00a0\u00a0static: unknown "
         "key; it is indented with two U+00A0 NO-BREAK SPACE characters, which YAML does not "
         "read as spaces; indent with plain spaces only"),
        # one after the name too: mending the indentation alone left it to be told next
        ("  static: 0.176", "\u00a0\u00a0static\u00a0: 0.176", "10:1: \u00a0\u00a0static\u00a0: "
         "unknown key; it is indented with two U+00A0 NO-BREAK SPACE characters, which YAML "
         "does not read as spaces; indent with plain spaces only, and write the key as "
         "'static'"),
    ],
)  # fmt: skip
def test_a_space_or_colon_that_yaml_does_not_read_as_one_is_named(
    original: str, written: str, problem: str
) -> None:
    """A no-break space, as text copied from a web page holds, an ideographic space or a
    full-width colon of an input method: the parser said 'could not find expected ':''
    at the line below, or blamed the indentation of the next line, and named no
    character; a key holding one was offered the key it looks like."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    line = next(line for line in text.splitlines() if line.startswith(original))
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace(line, written), "m.yaml")
    problems = [str(p) for p in caught.value.problems]
    assert f"m.yaml:{problem}" in problems
    assert len(problems) == (1 if "invalid YAML" in problem else 2)  # and the key missing
    if "write '" not in problem:
        return
    fixed = _written_fix(problem).removesuffix("' at the start of the line")
    if "invalid YAML" in problem:  # the line to write
        parse_motor(text.replace(line, " " * _indent_of(original) + fixed))
    else:  # the key to write
        parse_motor(text.replace(line, fixed + written[written.index(":") :]))


@pytest.mark.parametrize(
    ("original", "written", "problem"),
    [
        # the fix held the zero-width space, which was then a value '\u200b25 um'
        ("stroke: 25 um", "stroke:\u00a0\u200b25 um", "6:8: invalid YAML: U+00A0 NO-BREAK "
         "SPACE and U+200B ZERO WIDTH SPACE, which cannot be seen, here are no spaces to "
         "YAML; write 'stroke: 25 um'"),
        ("stroke: 25 um", "stroke:\u200b\u00a025 um", "6:8: invalid YAML: U+200B ZERO WIDTH "
         "SPACE, which cannot be seen, and U+00A0 NO-BREAK SPACE here are no spaces to YAML; "
         "write 'stroke: 25 um'"),
        # only the first was named: removing it left the second to be told of next
        ("  static: 0.176", " \u200b\u00a0static: 0.176", "10:2: invalid YAML: U+200B ZERO "
         "WIDTH SPACE, which cannot be seen, and U+00A0 NO-BREAK SPACE indent this line; YAML "
         "indents with spaces only"),
        ("stroke: 25 um", "\u200b\u00a0stroke: 25 um", "6:1: \u200b\u00a0stroke: unknown "
         "key; it starts with U+200B ZERO WIDTH SPACE and U+00A0 NO-BREAK SPACE, which YAML "
         "does not read as spaces; write 'stroke' at the start of the line"),
        # the zero-width space was read as a space: 'stro ke', no key, and no fix
        ("stroke: 25 um", "stro\u200bke: 25 um", "6:1: stro\u200bke: unknown key; it holds "
         "U+200B ZERO WIDTH SPACE, which YAML does not read as a space; write 'stroke'"),
        # before a value: "'\u200b 25 um' does not start with a number", shown as ' 25 um'
        ("stroke: 25 um", "stroke: \u200b\u00a025 um", "6:9: stroke: '\u200b\u00a025 um' "
         "holds U+200B ZERO WIDTH SPACE, which cannot be seen; remove it"),
        ("stroke: 25 um", "stroke: 25\u200b um", "6:9: stroke: '25\u200b um' holds U+200B "
         "ZERO WIDTH SPACE, which cannot be seen; remove it"),
        # "a friction coefficient is a plain number such as 0.16, not '  0.16'"
        ("  dynamic: 0.16", "  dynamic: \u00a0\u00a00.16", "9:12: friction.dynamic: "
         "'\u00a0\u00a00.16' starts with two U+00A0 NO-BREAK SPACE characters, which YAML "
         "does not read as spaces, and so is text; write 0.16"),
        # the same character twice is counted, and said so ('holds U+200B ..., remove them')
        ("stroke: 25 um", "stroke: 25\u200b\u200b um", "6:9: stroke: '25\u200b\u200b um' "
         "holds two U+200B ZERO WIDTH SPACE characters, which cannot be seen; remove them"),
        ("stroke: 25 um", "stroke:\u00a0\u00a025 um", "6:8: invalid YAML: two U+00A0 NO-BREAK "
         "SPACE characters here are no spaces to YAML; write 'stroke: 25 um'"),
        # a full-width colon after the ':' was "'\uff1a25 um' does not start with a number"
        ("stroke: 25 um", "stroke: \uff1a25 um", "6:9: stroke: '\uff1a25 um' starts with "
         "U+FF1A FULLWIDTH COLON, which YAML does not read as a ':'; remove it"),
        ("stroke: 25 um", "stroke: \uff1a\uff1a 25 um", "6:9: stroke: '\uff1a\uff1a 25 um' "
         "starts with two U+FF1A FULLWIDTH COLON characters, which YAML does not read as ':'; "
         "remove them"),
        # and before a number it is no space either
        ("  dynamic: 0.16", "  dynamic: \uff1a0.16", "9:12: friction.dynamic: '\uff1a0.16' "
         "starts with U+FF1A FULLWIDTH COLON, which YAML does not read as a ':', and so is "
         "text; write 0.16"),
        # only those it starts with are said to start it, not one after the number or key
        ("stroke: 25 um", "stroke: \uff1a25\u00a0um\uff1a", "6:9: stroke: '\uff1a25\u00a0um"
         "\uff1a' starts with U+FF1A FULLWIDTH COLON, which YAML does not read as a ':'; "
         "remove it"),
        ("  dynamic: 0.16", "  dynamic: \u00a00.16\u00a0", "9:12: friction.dynamic: "
         "'\u00a00.16\u00a0' starts with U+00A0 NO-BREAK SPACE, which YAML does not read as "
         "a space, and so is text; write 0.16"),
        ("stroke: 25 um", "\u00a0stroke\u00a0: 25 um", "6:1: \u00a0stroke\u00a0: unknown "
         "key; it starts with U+00A0 NO-BREAK SPACE, which YAML does not read as a space; "
         "write 'stroke' at the start of the line"),
    ],
)  # fmt: skip
def test_invisible_characters_side_by_side_are_named_together(
    original: str, written: str, problem: str
) -> None:
    """Two characters that look like spaces, or cannot be seen, in a row: in a key, in
    the indentation, after a key or before a value."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    line = next(line for line in text.splitlines() if line.startswith(original))
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace(line, written + line[len(original) :]), "m.yaml")
    shown = [str(p) for p in caught.value.problems]
    if "unknown key" in problem:  # and the key it is not is said to be missing
        assert shown[0].startswith("m.yaml:1:1: stroke: required")
        shown = shown[1:]
    assert shown == [f"m.yaml:{problem}"]


@pytest.mark.parametrize(
    "written",
    [
        "stroke \u200b25 um",  # the line to write held the zero-width space
        "stroke \ufeff 25 um",
        "stroke \u00a0\u206025 um",
        "stroke \uff1a25 um",  # a full-width colon after a space: "write 'stroke: ：25 um'"
        "stroke \u3000\uff1a 25 um",
    ],
)
def test_a_key_without_its_colon_is_told_a_line_without_look_alikes(written: str) -> None:
    """A key, a space, then characters that look like spaces or a ':' before the value:
    the line to write leaves them out: it is the bundled motor's line, which loads."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    line = next(line for line in text.splitlines() if line.startswith("stroke: 25 um"))
    with pytest.raises(InputError) as caught:
        parse_motor(text.replace(line, written), "m.yaml")
    assert [str(p) for p in caught.value.problems] == [
        "m.yaml:6:1: invalid YAML: this line has no ': ' after its key; write 'stroke: 25 um'"
    ]


@pytest.mark.parametrize(
    ("written", "problem"),
    [
        ("friction: {dynamic:0.16, static: 0.176}", "8:12: invalid YAML: a key needs a space "
         "after its ':'; write 'dynamic: 0.16'"),  # was "found unexpected ':'"
        ("friction: {dynamic: 0.16, static:0.176}", "8:27: invalid YAML: a key needs a space "
         "after its ':'; write 'static: 0.176'"),
        ("friction: {dynamic 0.16, static: 0.176}", "8:12: friction.dynamic 0.16: unknown key; "
         "'dynamic' has no ': ' after it; write 'dynamic: 0.16'"),  # was "did you mean 'dynamic'?"
        ("friction: {dynamic=0.16, static: 0.176}", "8:12: friction.dynamic=0.16: unknown key; "
         "a key is followed by ': ', not '='; write 'dynamic: 0.16'"),
    ],
)  # fmt: skip
def test_a_key_of_a_flow_mapping_without_its_colon_and_space_is_told_the_item_to_write(
    written: str, problem: str
) -> None:
    """As JSON writes it ('{dynamic:0.16}'), or without its ':' at all: the fix named is
    the item that loads."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    block = (
        "friction:\n  dynamic: 0.16            # mu_d\n  static: 0.176            # mu_0 = 1.1 mu_d"
    )
    assert block in text
    bad = text.replace(block, written)
    with pytest.raises(InputError) as caught:
        parse_motor(bad, "m.yaml")
    assert f"m.yaml:{problem}" in [str(p) for p in caught.value.problems]
    fix = _written_fix(problem)
    item = re.search(rf"{fix.split(':')[0]}\W[^,}}]*", written)
    assert item is not None
    parse_motor(bad.replace(item[0], fix))


def test_a_long_flow_mapping_item_before_a_colon_is_explained_in_linear_time() -> None:
    """The key before a ':' that ends no text of a flow mapping was searched for with a
    regex anchored at the line's end, which tried every start in a run of letters: 40 000
    of them ending in a character no key holds took 4 s, a line of a 1 MiB file most of an
    hour. The parser itself reads such a line in milliseconds."""
    bad = "name: x\nfriction: {" + "a" * 100_000 + "é:0.16}\n"
    started = time.perf_counter()
    with pytest.raises(InputError) as caught:
        parse_motor(bad, "m.yaml")
    assert time.perf_counter() - started < 5  # it took 27 s
    (problem,) = caught.value.problems
    assert (problem.line, problem.column) == (2, 100_013)


@pytest.mark.parametrize(
    ("original", "written", "problem"),
    [
        ("  dynamic: 0.16            # mu_d", "  dynamic=0.16  # mu_d", "9:3: invalid YAML: a "
         "key is followed by ': ', not '='; write 'dynamic: 0.16  # mu_d'"),
        ("  dynamic: 0.16            # mu_d", "  dynamic 0.16  # mu_d", "9:3: invalid YAML: this "
         "line has no ': ' after its key; write 'dynamic: 0.16  # mu_d'"),
        ("  stick_slip_kappa: 1.0    # stick-slip modes need 0 < kappa <= 1",
         "  stick_slip_kappa=1.0  # x", "14:3: invalid YAML: a key is followed by ': ', not "
         "'='; write 'stick_slip_kappa: 1.0  # x'"),  # was 'did not find expected key' at 15
    ],
)  # fmt: skip
def test_the_first_key_of_a_section_without_its_colon_is_told_the_line_to_write(
    original: str, written: str, problem: str
) -> None:
    """The first key of a section, without its ': ', is read as the section's value, and
    the key below it is refused: it was blamed on that key ('this line is indented by 2
    spaces, as no key above it is ... indent it as the other keys', a fix that breaks the
    file more) or said in the parser's words at it ('did not find expected key'), where
    the same key elsewhere is told the line to write."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    assert original in text
    bad = text.replace(original, written)
    with pytest.raises(InputError) as caught:
        parse_motor(bad, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [f"m.yaml:{problem}"]
    parse_motor(bad.replace(written, "  " + _written_fix(problem)))


_HEAD = "name: x\nrod_mass: 2.6 g\nslider_mass: 1.4 g\nstroke: 25 um\ncontact_force: 1 N\n"
_TOP_KEYS = (
    "name, description, rod_mass, slider_mass, stroke, contact_force, friction, orientation, "
    "gravity, drive, actuator, requirements"
)


@pytest.mark.parametrize(
    ("written", "expected"),
    [
        # an alias of a mapping on the anchor's line: its column
        ("friction: {dynamic: 0.16, static: 0.176}\nx: [&f {dynamic: 1}, *f]\n",
         ["7:1: x: unknown key; expected one of: " + _TOP_KEYS,
          "7:5: x: anchors (&f) are not allowed; write the value out",
          "7:22: x: aliases (*f) are not allowed; write the value of &f (column 5 of this "
          "line) out here"]),
        # an alias within the mapping it names, which is not written out yet: as before
        ("friction: &f {dynamic: *f, static: 0.1}\n",
         ["6:11: friction: anchors (&f) are not allowed; write the value out",
          "6:24: friction.dynamic: aliases (*f) are not allowed; write the value out"]),
        # the anchor named again, of a number: the alias is of the last, as before
        ("a: &f {dynamic: 1}\nb: &f 3\nfriction: *f\n",
         ["6:1: a: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: a: anchors (&f) are not allowed; write the value out",
          "7:1: b: unknown key; expected one of: " + _TOP_KEYS,
          "7:4: b: anchors (&f) are not allowed; write the value out",
          "8:11: friction: aliases (*f) are not allowed; write the value out"]),
    ],
)  # fmt: skip
def test_an_alias_of_a_mapping_names_the_anchors_line(written: str, expected: list[str]) -> None:
    """An alias of a mapping is told the anchor's line (or column, on its line), to copy
    the mapping from; it is not read: the file is refused. An alias within the mapping it
    names, or of an anchor named again for a number, is told as before."""
    with pytest.raises(InputError) as caught:
        parse_motor(_HEAD + written, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [f"m.yaml:{e}" for e in expected]


_MERGE = "merge keys are not read (YAML 1.2 has none); write the keys of"


@pytest.mark.parametrize(
    ("written", "expected"),
    [
        # a list of aliases: one message at the '<<', naming each anchor's line; the keys
        # they hold are not also said to be missing
        ("a: &a {dynamic: 0.16}\nb: &b {static: 0.176}\nfriction:\n  <<: [*a, *b]\n",
         ["6:1: a: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: a: anchors (&a) are not allowed; write the value out",
          "7:1: b: unknown key; expected one of: " + _TOP_KEYS,
          "7:4: b: anchors (&b) are not allowed; write the value out",
          f"9:3: friction.<<: {_MERGE} &a (line 6) and &b (line 7) out here"]),
        # a mapping in the list, written in place, named by its line
        ("a: &a {dynamic: 0.16}\nfriction:\n  <<: [*a, {static: 0.176}]\n",
         ["6:1: a: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: a: anchors (&a) are not allowed; write the value out",
          f"8:3: friction.<<: {_MERGE} &a (line 6) and the mapping of line 8 out here"]),
        # a mapping written in place, in flow or block style, or in a list: named by its
        # line; its keys are not said to be missing, the others are
        ("friction:\n  <<: {dynamic: 0.16}\n  static: 0.176\n",
         [f"7:3: friction.<<: {_MERGE} the mapping of line 7 out here"]),
        ("friction:\n  <<:\n    dynamic: 0.16\n    static: 0.176\n",
         [f"7:3: friction.<<: {_MERGE} the mapping of line 8 out here"]),
        ("friction:\n  <<: [{dynamic: 0.16}]\n",
         ["6:1: friction.static: required; add it, e.g. 'static: 0.176'",
          f"7:3: friction.<<: {_MERGE} the mapping of line 7 out here"]),
        # two on one line are named once, as is an alias named twice
        ("friction:\n  <<: [{dynamic: 0.16}, {static: 0.176}]\n",
         [f"7:3: friction.<<: {_MERGE} the mappings of line 7 out here"]),
        ("a: &a {dynamic: 0.16}\nfriction:\n  <<: [*a, *a]\n  static: 0.176\n",
         ["6:1: a: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: a: anchors (&a) are not allowed; write the value out",
          f"8:3: friction.<<: {_MERGE} &a (line 6) out here"]),
        # a merge of nothing is an unknown key
        ("friction:\n  <<: []\n  dynamic: 0.16\n  static: 0.176\n",
         ["7:3: friction.<<: unknown key; expected one of: dynamic, static"]),
        # in a flow mapping; the key written besides is read, the one merged not missing
        ("a: &a {dynamic: 0.16}\nfriction: {<<: *a, static: 0.176}\n",
         ["6:1: a: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: a: anchors (&a) are not allowed; write the value out",
          f"7:12: friction.<<: {_MERGE} &a (line 6) out here"]),
        # a merge within the anchored mapping: its keys are those it would merge
        ("a: &a {dynamic: 0.16}\nb: &b {<<: *a, static: 0.176}\nfriction:\n  <<: *b\n",
         ["6:1: a: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: a: anchors (&a) are not allowed; write the value out",
          "7:1: b: unknown key; expected one of: " + _TOP_KEYS,
          "7:4: b: anchors (&b) are not allowed; write the value out",
          f"7:8: b.<<: {_MERGE} &a (line 6) out here",
          f"9:3: friction.<<: {_MERGE} &b (line 7) out here"]),
        # an anchor the file does not define: its keys unknown, the missing ones are said
        ("friction:\n  <<: *nothing\n",
         ["6:1: friction.dynamic: required; add it, e.g. 'dynamic: 0.16'",
          "6:1: friction.static: required; add it, e.g. 'static: 0.176'",
          f"7:3: friction.<<: {_MERGE} &nothing out here"]),
        # an anchor of no mapping is no merge: the alias is said, as before
        ("m: &m 3\nfriction:\n  <<: *m\n",
         ["6:1: m: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: m: anchors (&m) are not allowed; write the value out",
          "7:1: friction.dynamic: required; add it, e.g. 'dynamic: 0.16'",
          "7:1: friction.static: required; add it, e.g. 'static: 0.176'",
          "8:7: friction.<<: aliases (*m) are not allowed; write the value out"]),
        # a quoted '<<' is a key of that name, not a merge key: its alias is said
        ("b: &b {dynamic: 0.16, static: 0.176}\nfriction:\n  '<<': *b\n",
         ["6:1: b: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: b: anchors (&b) are not allowed; write the value out",
          "7:1: friction.dynamic: required; add it, e.g. 'dynamic: 0.16'",
          "7:1: friction.static: required; add it, e.g. 'static: 0.176'",
          "8:9: friction.<<: aliases (*b) are not allowed; write the value of &b (line 6) out "
          "here"]),
        # an alias as a key, after a merge key: as before, and not taken for a merge
        ("b: &b {x: 1}\nfriction:\n  <<: *b\n  *b : 3\n",
         ["6:1: b: unknown key; expected one of: " + _TOP_KEYS,
          "6:4: b: anchors (&b) are not allowed; write the value out",
          "7:1: friction.dynamic: required; add it, e.g. 'dynamic: 0.16'",
          "7:1: friction.static: required; add it, e.g. 'static: 0.176'",
          f"8:3: friction.<<: {_MERGE} &b (line 6) out here",
          "9:3: friction: aliases (*b) are not allowed; write the value out"]),
    ],
)  # fmt: skip
def test_a_merge_key_is_told_so_with_the_anchors_it_names(
    written: str, expected: list[str]
) -> None:
    """YAML 1.1's '<<' merge key, which YAML 1.2 has not: said once, at the key, with the
    line of each anchor it names; the keys it would merge are not said to be missing (the
    others are). It is not read: the file is refused."""
    with pytest.raises(InputError) as caught:
        parse_motor(_HEAD + written, "m.yaml")
    assert [str(p) for p in caught.value.problems] == [f"m.yaml:{e}" for e in expected]


@pytest.mark.parametrize(
    ("given", "told"),
    [
        (PAPER_MOTOR.read_bytes(), r"not bytes; decode it first \(data\.decode\('utf-8'\)\)"),
        ({"name": "x"}, r"not dict; read a file with calc\.load_motor$"),
        (PAPER_MOTOR, r"not \w*Path; read a file with calc\.load_motor$"),
    ],
)
def test_parse_motor_given_no_text_says_what_to_give(given: object, told: str) -> None:
    """A file's bytes, as open(path, 'rb').read() or a download gives them, were "cannot
    use a string pattern on a bytes-like object" from the YAML reader's inside."""
    with pytest.raises(TypeError, match=r"^text: expected a motor file's YAML as a str, " + told):
        parse_motor(given)  # type: ignore[arg-type]


def test_parse_motor_names_the_text_by_a_path_too() -> None:
    """parse_motor(text, Path('lab.yaml')), a name as a path, was "'PosixPath' object has
    no attribute 'encode'", and None or a number likewise."""
    with pytest.raises(InputError, match=r"^lab\.yaml:1:1: rod_mass: required"):
        parse_motor("name: x\n", Path("lab.yaml"))
    assert parse_motor(PAPER_MOTOR.read_text(encoding="utf-8"), PAPER_MOTOR).source is not None
    with pytest.raises(TypeError, match=r"^shown: expected the name of the text in messages, a "
                       r"str, not None; such as 'lab\.yaml'$"):  # fmt: skip
        parse_motor("name: x\n", None)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("text", "holds"),
    [
        ("", "the file is empty"),
        (" \n\n  \n", "the file is empty"),
        ("# a motor, to be written\n\n   # stroke: 25 um\n", "the file holds only comments"),
        ("\ufeff# c\r\n\r\n# d", "the file holds only comments"),
        ("---\n...\n", "the file is empty"),  # a document's markers only
        # a null, as YAML reads it, and no mapping: it had been told 'the file is empty'
        ("~\n", "the file holds only a null ('~'), no keys"),
        ("# motor\n--- null  # to do\n", "the file holds only a null ('null'), no keys"),
    ],
)
def test_a_file_of_comments_is_not_called_empty(text: str, holds: str) -> None:
    """A file holding only comments was told 'the file is empty'."""
    with pytest.raises(InputError) as caught:
        parse_motor(text, "m.yaml")
    assert str(caught.value).startswith(f"m.yaml:1:1: {holds}")
    assert str(caught.value).endswith("; a motor file is a mapping such as 'name: My motor'")


def test_load_motor_given_an_empty_path_says_so() -> None:
    """load_motor('') read Path(''), which is '.', and was told ": is a directory, not a
    motor file", a message with no file before its colon; `inertia modes ''` says that
    the argument is empty."""
    with pytest.raises(InputError) as caught:
        load_motor("")
    assert str(caught.value) == "path: is empty; give a motor file's path"


def test_load_motor_names_the_file_by_a_path_too(tmp_path: Path) -> None:
    """load_motor(path, shown=Path('lab.yaml')) was "'PosixPath' object has no attribute
    'encode'", and shown=5 likewise, where parse_motor takes a path as its name and says
    what to give for a number."""
    path = tmp_path / "x.yaml"
    path.write_text("name: x\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"^lab\.yaml:1:1: rod_mass: required"):
        load_motor(path, shown=Path("lab.yaml"))
    with pytest.raises(TypeError, match=r"^shown: expected the name of the text in messages, a "
                       r"str, not an int; such as 'lab\.yaml'$"):  # fmt: skip
        load_motor(path, shown=5)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("given", "told"),
    [
        (str(PAPER_MOTOR).encode(), r"not bytes; give os\.fsdecode\(path\)$"),
        (None, r"not NoneType; give a str or a pathlib\.Path$"),
        ("open", r"not an open file \(TextIOWrapper\); give its path, or its text to "
                 r"calc\.parse_motor\(f\.read\(\)\)$"),
    ],
    ids=["bytes", "None", "open file"],
)  # fmt: skip
def test_load_motor_given_no_path_says_what_to_give(given: object, told: str) -> None:
    """A path of bytes and an open file were pathlib's "argument should be a str object
    or an os.PathLike object returning str", which named no way on."""
    told = r"^path: expected a motor file's path, " + told
    with PAPER_MOTOR.open(encoding="utf-8") as stream, pytest.raises(TypeError, match=told):
        load_motor(stream if given == "open" else given)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("written", "hint"),
    [("1e3", "; write 1000, without a decimal point or an exponent, though 1000 is out of "
      "range: the Fourier series needs at least 1 harmonic, and at most 100"),
     ("0.0", "; write 0, without a decimal point or an exponent, though 0 is out of range: "
      "the Fourier series needs at least 1 harmonic, and at most 100"),
     ("1e300", "")],
)  # fmt: skip
def test_a_count_written_as_a_float_is_told_a_whole_number_within_range(
    written: str, hint: str
) -> None:
    """harmonics: 1e3 was told "write 1000", refused next as out of range, where '1,000'
    says so at once; 1e300 was told to write its float's 301 digits."""
    signal = "drive:\n  signal:\n    type: fourier\n    harmonics: {}\n"
    text = PAPER_MOTOR.read_text(encoding="utf-8").split("drive:")[0] + signal.format(written)
    with pytest.raises(InputError) as caught:
        parse_motor(text)
    assert [p.message for p in caught.value.problems] == [
        f"the number of harmonics is a whole number such as 5, not the number {written}{hint}"
    ]
