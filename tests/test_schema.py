"""calc.schema and `inertia schema`: a valid draft-07 schema, the stored copy current, and
what it accepts and refuses compared with the loader."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import jsonschema
import pytest
from conftest import DATA, MOTORS, ROOT

from calc.schema import DRAFT_07, REGENERATE, STORED, motor_schema, schema_text, to_draft7
from calc.starter import starter_text
from calc.yamlfile import YamlDocument, decode, parse_document, read_bytes

SCHEMA_FILE = ROOT / STORED
MODELINE = "# yaml-language-server: $schema="


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft7Validator:
    schema = motor_schema()
    jsonschema.Draft7Validator.check_schema(schema)
    return jsonschema.Draft7Validator(schema, format_checker=jsonschema.FormatChecker())


def read_document(path: Path) -> YamlDocument:
    return parse_document(decode(read_bytes(path, str(path)), str(path)), str(path))


def _errors(validator: jsonschema.Draft7Validator, path: Path) -> list[str]:
    return [e.message for e in validator.iter_errors(read_document(path).data)]


def test_stored_schema_is_current() -> None:
    stored = SCHEMA_FILE.read_text(encoding="utf-8") if SCHEMA_FILE.exists() else ""
    assert stored == schema_text(), (
        f"{STORED} is stale: the motor file format changed; regenerate it with `{REGENERATE}`"
    )


def test_it_is_draft_07_throughout() -> None:
    schema = motor_schema()
    assert schema["$schema"] == DRAFT_07
    text = json.dumps(schema)
    assert "$defs" not in text
    assert "#/definitions/" in text

    def walk(node: object) -> None:
        if isinstance(node, dict):
            if "$ref" in node:  # draft-07 ignores every sibling of $ref
                assert set(node) == {"$ref"}, node
                assert node["$ref"].removeprefix("#/definitions/") in schema["definitions"]
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    walk(schema)


def test_quantity_defaults_are_written_as_in_a_file() -> None:
    properties = motor_schema()["properties"]
    assert properties["orientation"]["default"] == "0 deg"
    assert properties["gravity"]["default"] == "9.81 m/s^2"


def test_no_key_has_a_default_of_null() -> None:
    """An editor completes a key with its default: 'actuator: null', 'min_velocity: null',
    where a key left out or left empty is what null means."""
    text = schema_text()
    assert '"default": "0 deg"' in text  # the defaults that are values are kept
    assert '"default": null' not in text


def test_every_key_has_a_description() -> None:
    """An editor shows a key's description as it completes the key: drive, actuator and
    requirements had none, and the file's own said 'in SI units', which the model is and
    the file is not."""
    schema = motor_schema()
    assert "with a unit" in schema["description"]
    for model in [schema, *schema["definitions"].values()]:
        for key, value in model.get("properties", {}).items():
            assert value.get("description") or "$ref" in value, key  # a $ref: the model's


def test_an_optional_key_is_one_schema_with_its_own_description(
    validator: jsonschema.Draft7Validator,
) -> None:
    """An editor showed the first schema of an optional key's anyOf as its hover text,
    that of its kind: 'frequency with a unit, e.g. '5 kHz'' for both max_frequency keys,
    and offered an actuator's max_acceleration the gravity's '9.81 m/s^2'. A value of one
    type or null is now one schema of two types, with the key's own description."""
    properties = motor_schema()["properties"]
    frequency = properties["actuator"]["properties"]["max_frequency"]
    assert frequency["description"] == "Highest drive frequency."
    assert frequency["type"] == ["string", "null"]
    assert "anyOf" not in frequency
    assert properties["actuator"]["properties"]["max_acceleration"]["examples"] == ["3000 m/s^2"]
    smoothness = properties["requirements"]["properties"]["min_smoothness"]
    assert (smoothness["description"], smoothness["type"]) == (
        "Lowest smoothness.",
        ["number", "null"],
    )
    # the same files pass and fail: null or a value of the kind's form, nothing else
    for value, valid in [(None, True), ("5 kHz", True), (5000, False), ("5000", False)]:
        motor = {"name": "m", "rod_mass": "2.6 g", "slider_mass": "1.4 g", "stroke": "25 um",
                 "contact_force": "1 N", "friction": {"dynamic": 0.16, "static": 0.176},
                 "actuator": {"max_frequency": value}}  # fmt: skip
        assert validator.is_valid(motor) is valid, value


@pytest.mark.parametrize(
    ("path", "description"),
    [
        (["drive"], "Operating points (optional): kappa of each family of modes, and the "
                    "drive signal of `inertia simulate`."),
        (["actuator"], "Limits of the actuator (optional), which the operating points are "
                       "reported against."),
        (["requirements"], "What the motor must achieve (optional); checked by `inertia check`."),
        (["drive", "signal"], "The drive signal of `inertia simulate`; default: ideal."),
        (["requirements", "mode"], "The mode that must meet them; default: any one mode."),
    ],
)  # fmt: skip
def test_an_optional_model_is_one_schema_with_the_key_s_description(
    path: list[str], description: str
) -> None:
    """An editor takes a key's hover text from the first schema its value matches, and the
    branch of an anyOf matches before the key's own: 'requirements.mode' showed 'Mode of
    operation, named by motion ...', 'drive.signal' lost 'default: ideal'. A key of a
    model or null is now that model's schema with null added, and its own description."""
    schema = motor_schema()
    node = schema["properties"][path[0]]
    for key in path[1:]:
        node = node["properties"][key]
    assert "anyOf" not in node
    assert "$ref" not in node
    assert node["description"] == description
    assert "null" in node["type"]
    assert "definitions" not in json.dumps(node)


@pytest.mark.parametrize(
    ("mode", "valid"),
    [("", True), ("continuous-slip-slip", True), ("continuous_slip_slip", False), ("[]", False)],
)
def test_schema_and_loader_agree_on_a_required_mode(
    validator: jsonschema.Draft7Validator, mode: str, valid: bool
) -> None:
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8").split("drive:")[0]
    text += f"requirements:\n  mode: {mode}\n"
    assert verdicts(validator, text) == (valid, valid)


def test_to_draft7_conversions() -> None:
    converted = to_draft7(
        {
            "$defs": {"P": {"prefixItems": [{"type": "number"}], "items": False}},
            "properties": {
                "p": {"$ref": "#/$defs/P", "description": "a pair"},
                "$defs": {"type": "string"},  # a property of that name is left alone
            },
        }
    )
    assert converted == {
        "definitions": {"P": {"items": [{"type": "number"}], "additionalItems": False}},
        "properties": {
            "p": {"description": "a pair", "allOf": [{"$ref": "#/definitions/P"}]},
            "$defs": {"type": "string"},
        },
    }
    with pytest.raises(ValueError, match="unevaluatedProperties"):
        to_draft7({"unevaluatedProperties": False})


def test_command_prints_it(inertia_command: str) -> None:
    done = subprocess.run([inertia_command, "schema"], capture_output=True, text=True, check=False)
    assert done.returncode == 0
    assert done.stdout == schema_text()
    assert json.loads(done.stdout)["title"] == "inertia-calc motor file"


def test_command_through_the_runner() -> None:
    from typer.testing import CliRunner

    from calc.cli import app

    result = CliRunner().invoke(app, ["schema"])
    assert result.exit_code == 0
    assert result.stdout == SCHEMA_FILE.read_text(encoding="utf-8")


def test_every_motor_file_points_at_the_schema() -> None:
    paths = sorted(MOTORS.glob("*.yaml"))
    assert paths
    for path in paths:
        first = path.read_text(encoding="utf-8").splitlines()[0]
        assert first.startswith(MODELINE), path.name
        target = (path.parent / first.removeprefix(MODELINE)).resolve()
        assert target == SCHEMA_FILE.resolve(), path.name


def test_the_ranges_an_editor_shows_are_those_of_the_schema() -> None:
    """The hover text of harmonics and ratio said 'N >= 1' and nothing of a limit, where
    the schema (and the loader) holds them to 1..100 and (0, 1e6]; the two step limits
    gave one example, 25 um, for both, where the starter file has 10 and 60 um."""
    schema = motor_schema()
    signal = schema["properties"]["drive"]["properties"]["signal"]["properties"]
    harmonics, ratio = signal["harmonics"], signal["ratio"]
    assert f"{harmonics['minimum']} to {harmonics['maximum']}." in harmonics["description"]
    assert ratio["exclusiveMinimum"] == 0.0
    assert (
        f"above 0 and at most {ratio['maximum']:.0e}".replace("e+0", "e") in (ratio["description"])
    )
    requirements = schema["properties"]["requirements"]["properties"]
    starter = starter_text("Any motor", schema=None, file="x.yaml")
    for key in ("min_step", "max_step"):
        (example,) = requirements[key]["examples"]
        assert f"{key}: {example}" in starter


def test_valid_files_pass_the_schema(validator: jsonschema.Draft7Validator) -> None:
    for path in [*MOTORS.glob("*.yaml"), *(DATA / "check").glob("*.yaml")]:
        assert _errors(validator, path) == [], path.name
    starter = starter_text("Any motor", schema=None, file="x.yaml")
    assert list(validator.iter_errors(read_document_text(starter))) == []


def read_document_text(text: str) -> object:
    from calc.yamlfile import parse_document

    return parse_document(text, "<starter>").data


def verdicts(validator: jsonschema.Draft7Validator, text: str) -> tuple[bool, bool]:
    """Whether the schema takes the motor file ``text``, and whether the loader does."""
    from calc.errors import InputError
    from calc.motorfile import parse_motor

    schema_takes = list(validator.iter_errors(read_document_text(text))) == []
    try:
        parse_motor(text)
    except InputError:
        return schema_takes, False
    return schema_takes, True


@pytest.mark.parametrize(
    "name",
    [
        "unknown-key",  # additionalProperties: false, and stroke required
        "unknown-nested-key",
        "bare-number",  # a quantity must be text with a unit
        "name-number",
        "kappa-text",
        "kappa-stick-range",  # plain numbers have their ranges
        "kappa-zero",
        "mu-with-unit",
        "friction-not-mapping",
        "missing-nested",
        "requirement-mode-typo",
        "requirement-direction-typo",
        "requirement-key-typo",
        "requirements-not-mapping",
        "actuator-unknown-key",
        "quoted-bare-number",
        "nan-force",
        "name-empty-text",
    ],
)
def test_schema_refuses_what_it_can_see(validator: jsonschema.Draft7Validator, name: str) -> None:
    assert _errors(validator, DATA / "invalid" / f"{name}.yaml")


@pytest.mark.parametrize(
    "name", ["stroke-in-grams", "lift-off", "static-below-dynamic", "unknown-unit"]
)
def test_units_and_physics_are_left_to_the_check(
    validator: jsonschema.Draft7Validator, name: str
) -> None:
    """The schema cannot tell a mass from a length, nor compute F_c: the loader does."""
    assert _errors(validator, DATA / "invalid" / f"{name}.yaml") == []


@pytest.mark.parametrize("section", ["drive", "actuator", "requirements"])
@pytest.mark.parametrize(("written", "valid"), [("", True), ("{}", True), ("[]", False)])
def test_schema_and_loader_agree_on_an_empty_section(
    validator: jsonschema.Draft7Validator, section: str, written: str, valid: bool
) -> None:
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8").split("drive:")[0]
    text += f"{section}: {written}\n"
    assert verdicts(validator, text) == (valid, valid)


@pytest.mark.parametrize(
    "stroke",
    [
        "２５ um",  # full-width digits: Python's \d, as jsonschema reads a pattern, took them
        "٢٥ um",  # Arabic-Indic digits
        "1,4 um",  # a decimal comma: the number 1 and a 'unit' ',4 um'
        "25 000 nm",  # a space between thousands: 25 and '000 nm'
        "25 .5 um",
        "25_000 nm",  # underscores between digits, as YAML 1.1 and Python write them
        "2_5 um",
        "25 _um",
        "0x1F um",  # another base than ten: the number 0 and a 'unit' 'x1F um'
        "0o17um",
        "0b1 um",
    ],
)
def test_schema_and_loader_agree_that_a_quantity_is_no_number_and_unit(
    validator: jsonschema.Draft7Validator, stroke: str
) -> None:
    """Each was taken by the schema as a number and a unit and refused by the loader; a
    unit starts with none of the digits 0-9, a comma, a point or an underscore, and a
    number is decimal."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    text = text.replace("stroke: 25 um", f"stroke: {stroke}")
    assert verdicts(validator, text) == (False, False)


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("dynamic: 0.16", "dynamic: .inf"),
        ("static: 0.176", "static: 1e400"),  # beyond a float: inf, to YAML as to the editor
        ("drive:", "requirements: {min_smoothness: .inf}\ndrive:"),
        # NaN, which compares with no bound: every plain number took it
        ("dynamic: 0.16", "dynamic: .nan"),
        ("stick_slip_kappa: 1.0", "stick_slip_kappa: .NaN"),
        ("slip_slip_kappa: 2.0", "slip_slip_kappa: .nan"),
        ("drive:", "requirements: {min_smoothness: .nan}\ndrive:"),
        ("slip_slip_kappa: 2.0", "slip_slip_kappa: 2.0\n  signal: {type: two-sine, ratio: .nan}"),
    ],
)
def test_schema_and_loader_agree_that_a_plain_number_is_finite(
    validator: jsonschema.Draft7Validator, old: str, new: str
) -> None:
    """A plain number with no bound above (a friction coefficient, a smoothness) was taken
    as .inf by the schema and refused by the loader ('must be a finite number'); any plain
    number was taken as .nan."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8").replace(old, new)
    assert verdicts(validator, text) == (False, False)


@pytest.mark.parametrize(
    ("harmonics", "valid"), [("5", (True, True)), ("5.0", (True, False)), ("1e1", (True, False))]
)
def test_a_count_with_a_point_passes_the_schema_as_the_readme_says(
    validator: jsonschema.Draft7Validator, harmonics: str, valid: tuple[bool, bool]
) -> None:
    """JSON has one kind of number, and JSON Schema's integer is one without a fraction:
    5.0 is one, which the loader refuses ('write 5'); the README says so."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    text += f"  signal: {{type: fourier, harmonics: {harmonics}}}\n"  # under drive
    assert verdicts(validator, text) == valid
    readme = " ".join((ROOT / "README.md").read_text(encoding="utf-8").split())
    assert "`harmonics: 5.0` or `1e1`, passes the schema" in readme


@pytest.mark.parametrize(
    "stroke", ["25 um", "25um", ".5 mm", "5. um", "+2.5e-5 m", "1E-2 mm", "25 (um)", "25 µm"]
)
def test_schema_takes_a_number_and_a_unit_as_the_loader_does(
    validator: jsonschema.Draft7Validator, stroke: str
) -> None:
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    text = text.replace("stroke: 25 um", f"stroke: {stroke}")
    assert verdicts(validator, text) == (True, True)


@pytest.mark.parametrize(
    ("signal", "valid"),
    [
        ("{type: ideal}", True),
        ("{type: pullback, pullback_time: 20 us}", True),
        ("{type: fourier, harmonics: 5}", True),
        ("{type: two-sine}", True),
        ("{type: two-sine, ratio: 0.5, phase: 180 deg, frequency: 2 kHz, amplitude: 5 um}", True),
        ("{type: fourier, harmonics: 5, ratio: }", True),  # a key with nothing is not set
        ("{type: ideal, harmonics: 3}", False),  # a key of another type of signal
        ("{type: fourier, harmonics: 5, ratio: 0.5}", False),
        ("{type: two-sine, pullback_time: 20 us}", False),
        ("{type: pullback}", False),  # the key the type needs
        ("{type: fourier}", False),
        ("{type: fourier, harmonics: }", False),
    ],
)
def test_schema_and_loader_agree_on_the_keys_of_a_signal(
    validator: jsonschema.Draft7Validator, signal: str, valid: bool
) -> None:
    """The keys of one type of signal, and those it needs: the schema took any of them
    with any type, which the loader refuses."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    text += f"  signal: {signal}\n"  # under drive, the file's last section
    assert verdicts(validator, text) == (valid, valid)


@pytest.mark.parametrize("block", ["|\n  25 um", ">\n  25 um", "|+\n  25 um\n", ">+\n  25 um\n\n"])
def test_schema_takes_a_quantity_in_a_block_scalar_as_the_loader_does(
    validator: jsonschema.Draft7Validator, block: str
) -> None:
    """A block scalar ends in its line breaks ('25 um\\n', '|+' keeps the blank lines too),
    which the loader reads as spaces after the unit; the schema's '.*$' refused them: an
    editor's regex (ECMA) took no line break at all, and Python's '$' only one."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    text = re.sub(r"^stroke: .*$", lambda _: f"stroke: {block}", text, count=1, flags=re.M)
    assert read_document_text(text)["stroke"].startswith("25 um\n")  # type: ignore[index]
    assert verdicts(validator, text) == (True, True)
