"""Library and store exceptions as HTTP errors: 422 naming the field, 404, 403, 409.

Every 422 about one field has the shape of FastAPI's own validation errors, built here."""

from __future__ import annotations

import re

from fastapi import HTTPException, status

from controlcore.errors import (
    ProgramError,
    RuntimeStateError,
    SweepSpecError,
    SynthesisInputError,
    UnknownNameError,
)
from server.catalog.errors import InUseError, ReadOnlyError
from server.store.documents import DuplicateError

_INDEXED = re.compile(r"(.+)\[([0-9]{1,6})\]")


def field_path(field: str) -> list[str | int]:
    """``program.root.children[1].force`` -> ``["program", "root", "children", 1, "force"]``;
    ``grid.stiffness.2`` -> ``["grid", "stiffness", 2]``."""
    loc: list[str | int] = []
    for part in field.split("."):
        match = _INDEXED.fullmatch(part)
        if match is not None:
            loc.extend([match[1], int(match[2])])
        else:
            loc.append(int(part) if part.isdigit() else part)
    return loc


def field_detail(field: str, reason: str, kind: str = "value_error") -> list[dict[str, object]]:
    """The 422 ``detail`` naming ``field`` (dotted) of the request body, in FastAPI's shape."""
    return [{"loc": ["body", *field_path(field)], "msg": reason, "type": kind}]


def field_error(field: str, reason: str, kind: str = "value_error") -> HTTPException:
    return HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, field_detail(field, reason, kind))


def document_error(exc: ProgramError) -> ProgramError:
    """An error about a program posted as the whole body: ``program.root...`` -> ``root...``."""
    return ProgramError(exc.field.removeprefix("program."), exc.reason)


def http_error(exc: Exception) -> HTTPException:
    if isinstance(exc, ProgramError):
        return field_error(exc.field, exc.reason, "value_error.program")
    if isinstance(exc, SweepSpecError | SynthesisInputError):
        return field_error(exc.field, exc.reason)
    if isinstance(exc, UnknownNameError):
        return HTTPException(status.HTTP_404_NOT_FOUND, str(exc))
    if isinstance(exc, ReadOnlyError):
        return HTTPException(status.HTTP_403_FORBIDDEN, str(exc))
    if isinstance(exc, DuplicateError | InUseError | RuntimeStateError):
        return HTTPException(status.HTTP_409_CONFLICT, str(exc))
    raise exc


HANDLED = (ProgramError, UnknownNameError, ReadOnlyError, DuplicateError, InUseError,
           RuntimeStateError)  # fmt: skip
