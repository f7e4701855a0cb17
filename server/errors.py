"""Error responses: request validation errors always serialize, whatever the input was."""

from __future__ import annotations

import math
from typing import Any

from fastapi import FastAPI, Request, status
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from controlcore.skills.program import PROGRAM_KINDS
from server.cell_process import ControlProcessError


def _finite(value: Any) -> Any:
    """Replace NaN and infinities (not representable in JSON) by their names."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    return value


RUN_PROGRAM = ("body", "program")  # where a run request holds its program


def untagged(loc: list[Any], union: tuple[Any, ...] = RUN_PROGRAM) -> list[Any]:
    """Drop the tag pydantic puts after the program union at ``union``
    (``body.program.move_to.x`` -> ``body.program.x``; ``union`` is ``("body",)`` for a
    whole-body program, ``()`` for a program file), so a location names the field as the
    client wrote it."""
    n = len(union)
    if len(loc) > n and tuple(loc[:n]) == union and loc[n] in PROGRAM_KINDS:
        return [*loc[:n], *loc[n + 1 :]]
    return loc


async def validation_error(_: Request, exc: Exception) -> JSONResponse:
    errors = exc.errors() if isinstance(exc, RequestValidationError) else []
    errors = [{**e, "loc": untagged(list(e.get("loc", ())))} for e in errors]
    detail = _finite(jsonable_encoder(errors, custom_encoder={Exception: str}))
    return JSONResponse({"detail": detail}, status_code=status.HTTP_422_UNPROCESSABLE_CONTENT)


async def control_process_error(_: Request, exc: Exception) -> JSONResponse:
    """The cell's control process does not answer: the service is unavailable, not the
    request wrong (PUT /cell starts a new one)."""
    return JSONResponse(
        {"detail": str(exc)}, status_code=status.HTTP_503_SERVICE_UNAVAILABLE,
        headers={"Retry-After": "5"},
    )  # fmt: skip


def install(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, validation_error)
    app.add_exception_handler(ControlProcessError, control_process_error)
