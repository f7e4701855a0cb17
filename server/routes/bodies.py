"""Request bodies read by hand: a program as JSON or YAML (``application/yaml``), and the
validation of a run request that reports errors instead of refusing them."""

from __future__ import annotations

import json
from typing import Any

import yaml
from fastapi import Request
from fastapi.exceptions import RequestValidationError
from pydantic import ValidationError

from controlcore.skills.document import ProgramDocument
from controlcore.skills.program import MoveToProgram
from server.catalog.programs import PROGRAM
from server.errors import untagged

YAML_TYPES = ("application/yaml", "application/x-yaml", "text/yaml")
_PROGRAM_SCHEMA = {"oneOf": [{"$ref": "#/components/schemas/ProgramDocument"},
                             {"$ref": "#/components/schemas/MoveToProgram"}]}  # fmt: skip
PROGRAM_BODY: dict[str, Any] = {
    "requestBody": {
        "required": True,
        "description": "a program document, as JSON or as YAML (the format of the files in "
        "skill_library/programs)",
        "content": {t: {"schema": _PROGRAM_SCHEMA} for t in ("application/json", *YAML_TYPES)},
    }
}


def error_list(
    exc: ValidationError, prefix: list[Any], union: tuple[Any, ...]
) -> list[dict[str, Any]]:
    """Pydantic errors with ``prefix`` before their locations and the program union's tag at
    ``union`` dropped, JSON-safe."""
    return [
        {"loc": untagged([*prefix, *e["loc"]], union), "msg": e["msg"], "type": e["type"]}
        for e in exc.errors(include_url=False, include_context=False, include_input=False)
    ]


async def read_data(request: Request) -> Any:
    """The body as data: YAML for a YAML content type, JSON otherwise (422 if unreadable)."""
    raw = await request.body()
    kind = request.headers.get("content-type", "application/json").split(";")[0].strip()
    try:
        if kind in YAML_TYPES:
            return yaml.safe_load(raw.decode())
        return json.loads(raw, parse_constant=_refuse_constant)
    except (yaml.YAMLError, ValueError) as exc:
        fmt = "YAML" if kind in YAML_TYPES else "JSON"
        raise RequestValidationError(
            [{"loc": ["body"], "msg": f"not valid {fmt}: {exc}", "type": "value_error.format"}]
        ) from exc


def _refuse_constant(name: str) -> Any:
    raise ValueError(f"{name} is not a number JSON allows")


async def program_body(request: Request) -> MoveToProgram | ProgramDocument:
    """The request body as a program (JSON or YAML); 422 naming the field otherwise."""
    data = await read_data(request)
    try:
        return PROGRAM.validate_python(data)
    except ValidationError as exc:
        raise RequestValidationError(error_list(exc, ["body"], ("body",))) from exc
