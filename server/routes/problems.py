"""Library and store exceptions as HTTP errors: 422 naming the field, 404, 403, 409."""

from __future__ import annotations

import re

from fastapi import HTTPException, status

from controlcore.errors import ProgramError, RuntimeStateError, UnknownNameError
from server.catalog.errors import InUseError, ReadOnlyError
from server.store.documents import DuplicateError

_INDEXED = re.compile(r"(.+)\[([0-9]{1,6})\]")


def field_path(field: str) -> list[str | int]:
    """``program.root.children[1].force`` -> ``["program", "root", "children", 1, "force"]``."""
    loc: list[str | int] = []
    for part in field.split("."):
        match = _INDEXED.fullmatch(part)
        if match is None:
            loc.append(part)
        else:
            loc.extend([match[1], int(match[2])])
    return loc


def program_error_detail(exc: ProgramError) -> list[dict[str, object]]:
    """A ProgramError in the shape of FastAPI's validation errors: ``loc`` names the field
    (``body`` first)."""
    return [{"loc": ["body", *field_path(exc.field)], "msg": exc.reason,
             "type": "value_error.program"}]  # fmt: skip


def document_error(exc: ProgramError) -> ProgramError:
    """An error about a program posted as the whole body: ``program.root...`` -> ``root...``."""
    return ProgramError(exc.field.removeprefix("program."), exc.reason)


def http_error(exc: Exception) -> HTTPException:
    if isinstance(exc, ProgramError):
        return HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, program_error_detail(exc))
    if isinstance(exc, UnknownNameError):
        return HTTPException(status.HTTP_404_NOT_FOUND, str(exc))
    if isinstance(exc, ReadOnlyError):
        return HTTPException(status.HTTP_403_FORBIDDEN, str(exc))
    if isinstance(exc, DuplicateError | InUseError | RuntimeStateError):
        return HTTPException(status.HTTP_409_CONFLICT, str(exc))
    raise exc


HANDLED = (ProgramError, UnknownNameError, ReadOnlyError, DuplicateError, InUseError,
           RuntimeStateError)  # fmt: skip
