"""The JSON Schema (draft-07) of a motor file, derived from the pydantic models.

Editors read it through a first line ``# yaml-language-server: $schema=...`` to complete
keys and flag mistakes as they are typed. It checks what a schema can: keys, types,
ranges of plain numbers, that a quantity is a number followed by a unit. Units, their
dimension and the physics are checked by `inertia check` alone.

pydantic writes draft 2020-12; :func:`to_draft7` converts its output (``$defs`` become
``definitions``, ``$ref`` beside other keywords goes into ``allOf``, since draft-07 ignores
siblings of ``$ref``) and refuses keywords that draft-07 lacks, so that a model change
that needs one fails loudly here instead of giving editors a schema they misread.

The stored copy is ``schema/motor.schema.json``; regenerate it after a change of the
file format with ``inertia schema > schema/motor.schema.json``.
"""

from __future__ import annotations

import json
from typing import Any

from pydantic.json_schema import GenerateJsonSchema, JsonSchemaValue
from pydantic_core import core_schema

from calc.motor import Motor
from calc.units import Measured

DRAFT_07 = "http://json-schema.org/draft-07/schema#"
STORED = "schema/motor.schema.json"
REGENERATE = f"inertia schema > {STORED}"

# Keywords of draft 2019-09 / 2020-12 with no draft-07 equivalent that we translate.
UNSUPPORTED = frozenset(
    {"$anchor", "$dynamicRef", "$dynamicAnchor", "$recursiveRef", "$recursiveAnchor",
     "$vocabulary", "unevaluatedProperties", "unevaluatedItems", "minContains",
     "maxContains", "dependentSchemas", "dependentRequired", "contentSchema"}
)  # fmt: skip
# Keywords whose value is a schema, a list of schemas or a mapping of name -> schema:
# only those are walked, so that a property *named* like a keyword is left alone.
SCHEMA = ("additionalProperties", "additionalItems", "items", "not", "if", "then", "else",
          "contains", "propertyNames")  # fmt: skip
SCHEMA_LISTS = ("allOf", "anyOf", "oneOf", "prefixItems")
SCHEMA_MAPS = ("properties", "patternProperties", "$defs", "definitions")


class _Generator(GenerateJsonSchema):
    """pydantic's generator, with quantity defaults written as in a file: '0 deg', and
    none of null: an editor completes a key with its default ('actuator: null')."""

    def encode_default(self, dft: Any) -> Any:
        if isinstance(dft, Measured):
            return str(dft)
        return super().encode_default(dft)

    def nullable_schema(self, schema: core_schema.NullableSchema) -> JsonSchemaValue:
        """An optional value of one type is one schema of two types, not an anyOf: an
        editor showed the anyOf's first schema as a key's hover text, that of its kind
        ('frequency with a unit'), not the key's own ('Highest drive frequency.')."""
        inner = self.generate_inner(schema["schema"])
        if isinstance(inner.get("type"), str) and "$ref" not in inner:
            return {**inner, "type": [inner["type"], "null"]}
        return self.get_union_of_schemas([inner, {"type": "null"}])

    def default_schema(self, schema: core_schema.WithDefaultSchema) -> JsonSchemaValue:
        json_schema = super().default_schema(schema)
        if "default" in json_schema and json_schema["default"] is None:
            del json_schema["default"]
        return json_schema


def to_draft7(schema: dict[str, Any]) -> dict[str, Any]:
    """Convert a draft 2020-12 schema as pydantic writes it to draft-07.

    Examples
    --------
    >>> to_draft7({"$ref": "#/$defs/Friction", "description": "Coulomb friction"})
    {'description': 'Coulomb friction', 'allOf': [{'$ref': '#/definitions/Friction'}]}
    """
    out: dict[str, Any] = {}
    for key, value in schema.items():
        if key in UNSUPPORTED:
            raise ValueError(f"the JSON Schema keyword {key!r} has no draft-07 equivalent")
        if key == "$defs":
            key = "definitions"
        if key == "$ref":
            value = value.replace("#/$defs/", "#/definitions/")
        elif key in SCHEMA and isinstance(value, dict):
            value = to_draft7(value)
        elif key in SCHEMA_LISTS:
            value = [to_draft7(item) for item in value]
        elif key in SCHEMA_MAPS:
            value = {name: to_draft7(item) for name, item in value.items()}
        out[key] = value
    if "prefixItems" in out:  # tuples: draft-07 writes them as a list of items
        rest = out.pop("items", None)
        out["items"] = out.pop("prefixItems")
        if rest is not None:
            out["additionalItems"] = rest
    if "$ref" in out and len(out) > 1:  # draft-07 ignores every sibling of $ref
        out["allOf"] = [{"$ref": out.pop("$ref")}, *out.get("allOf", [])]
    return out


def inline_optional_models(schema: dict[str, Any]) -> dict[str, Any]:
    """``schema`` with each key whose value is a model or null (``anyOf: [{$ref}, null]``)
    written as that model's schema with the type null added and the key's own description,
    and the definitions no longer referred to left out.

    An editor takes a key's hover text from the first schema that matches its value, and
    the branch of an anyOf matches before the key's own schema: ``requirements.mode``
    showed the Mode's 'Mode of operation, named by ...', not 'The mode that must meet
    them; default: any one mode.', as the nullable keys of one type did (see
    :meth:`_Generator.nullable_schema`).

    >>> inline_optional_models({"definitions": {"M": {"type": "string", "enum": ["a"]}},
    ...     "properties": {"m": {"anyOf": [{"$ref": "#/definitions/M"}, {"type": "null"}],
    ...     "description": "the m"}}})
    {'properties': {'m': {'type': ['string', 'null'], 'enum': ['a', None], 'description': 'the m'}}}
    """
    definitions: dict[str, Any] = schema.get("definitions", {})

    def inlined(model: dict[str, Any]) -> dict[str, Any]:
        properties = model.get("properties")
        if not properties:
            return model
        return {**model, "properties": {key: optional(value) for key, value in properties.items()}}

    def optional(value: dict[str, Any]) -> dict[str, Any]:
        branches = value.get("anyOf", [])
        refs = [branch["$ref"] for branch in branches if set(branch) == {"$ref"}]
        if len(branches) != 2 or {"type": "null"} not in branches or len(refs) != 1:
            return value
        target = inlined(definitions[refs[0].removeprefix("#/definitions/")])
        own = {key: item for key, item in value.items() if key != "anyOf"}
        merged = {**target, "type": [target["type"], "null"], **own}
        if "enum" in target:
            merged["enum"] = [*target["enum"], None]
        return merged

    out = inlined(schema)
    out["definitions"] = {name: inlined(model) for name, model in definitions.items()}
    text = json.dumps({key: value for key, value in out.items() if key != "definitions"})
    used = {name for name in out["definitions"] if f'"#/definitions/{name}"' in text}
    out["definitions"] = {name: out["definitions"][name] for name in sorted(used)}
    if not out["definitions"]:
        del out["definitions"]
    return out


def motor_schema() -> dict[str, Any]:
    """The draft-07 JSON Schema of a motor file."""
    generated = Motor.model_json_schema(schema_generator=_Generator)
    schema = {
        "$schema": DRAFT_07,
        "$comment": f"Generated from inertia-calc's motor model; regenerate with `{REGENERATE}`.",
        **inline_optional_models(to_draft7(generated)),
    }
    schema["title"] = "inertia-calc motor file"
    schema["description"] = (  # the model's own says it is in SI units, which a file is not
        "An inertia motor of the fixed-actuator type (table 1 of the paper); each quantity "
        "is a number with a unit, such as '25 um'."
    )
    return schema


def schema_text() -> str:
    """The schema as `inertia schema` prints it and the stored copy holds it."""
    return json.dumps(motor_schema(), indent=2, ensure_ascii=False) + "\n"
