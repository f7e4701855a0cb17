"""Programs by name: the built-in examples (read-only) and the user's, stored in the database;
YAML import and export; validation with the field paths a run request would get."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import yaml
from fastapi import APIRouter, Depends, Request, Response, status
from pydantic import BaseModel, Field, ValidationError

from controlcore.errors import ProgramError
from controlcore.skills.document import ProgramDocument
from controlcore.skills.parameters import ParameterSpec
from controlcore.skills.program import MoveToProgram
from server.catalog.parameters import blame_parameter, program_parameters
from server.catalog.programs import ProgramEntry, document_of
from server.errors import RUN_PROGRAM
from server.routes.bodies import PROGRAM_BODY, error_list, program_body, read_data
from server.routes.problems import HANDLED, document_error, field_path, http_error
from server.routes.runs import resolve
from server.schemas import RunCreate
from server.services import Services, get_services

router = APIRouter(prefix="/programs", tags=["programs"])

ServicesDep = Annotated[Services, Depends(get_services)]
ProgramBody = Annotated[MoveToProgram | ProgramDocument, Depends(program_body)]
YAML = "application/yaml"


class ProgramOut(BaseModel):
    name: str
    builtin: bool = Field(description="an example shipped with taskbench (read-only)")
    revision: int = Field(description="1 when stored, +1 per replacement; 0 for a built-in")
    created_at: float | None = Field(description="wall clock [s since epoch]")
    updated_at: float | None = Field(description="wall clock [s since epoch]")
    parameters: dict[str, ParameterSpec] = Field(
        description="what a run or job can set with 'parameters': the root skill's parameters"
    )
    program: dict[str, Any] = Field(description="the program document (see /schema/program)")


class ValidationIssue(BaseModel):
    loc: list[str | int] = Field(description="the field, as in a 422 of POST /runs")
    msg: str


class ValidationResult(BaseModel):
    valid: bool
    errors: list[ValidationIssue]


def _out(services: Services, entry: ProgramEntry) -> ProgramOut:
    return ProgramOut(
        name=entry.name, builtin=entry.builtin, revision=entry.revision,
        created_at=entry.created_at, updated_at=entry.updated_at,
        parameters=program_parameters(entry.program, services.data.skills.library),
        program=document_of(entry.program),
    )  # fmt: skip


def _yaml(entry: ProgramEntry) -> Response:
    text = yaml.safe_dump(document_of(entry.program), sort_keys=False, allow_unicode=True)
    disposition = f'attachment; filename="{entry.name.replace(chr(34), "")}.yaml"'
    return Response(text, media_type=YAML, headers={"content-disposition": disposition})


def _checked(services: Services, program: MoveToProgram | ProgramDocument) -> None:
    """422 with the field inside the posted document if the cell could not run it."""
    try:
        services.data.cell.check(services, program)
    except ProgramError as exc:
        raise http_error(document_error(exc)) from exc


@router.get("")
def list_programs(services: ServicesDep) -> list[ProgramOut]:
    """Built-in examples first, then the stored programs, each by name."""
    return [_out(services, e) for e in services.data.programs.entries()]


@router.post("", status_code=status.HTTP_201_CREATED, openapi_extra=PROGRAM_BODY)
def create_program(program: ProgramBody, services: ServicesDep) -> ProgramOut:
    """Store a program under its ``name`` (JSON, or YAML with ``content-type:
    application/yaml``). It is checked as a run would be: 422 names the field inside the
    document. 409 if the name is taken."""
    _checked(services, program)
    try:
        return _out(services, services.data.programs.create(program))
    except HANDLED as exc:
        raise http_error(exc) from exc


@router.post("/validate")
async def validate_program(request: Request, services: ServicesDep) -> ValidationResult:
    """Check a run request (``{"program": ...}`` or ``{"program_name": ..., "parameters":
    ...}``, the body of ``POST /runs``) without running it; errors carry the locations a run
    request would get in its 422."""
    data = await read_data(request)
    try:
        body = RunCreate.model_validate(data)
    except ValidationError as exc:
        issues = error_list(exc, ["body"], RUN_PROGRAM)
        return ValidationResult(valid=False, errors=[ValidationIssue(**i) for i in issues])
    try:
        program, _ = resolve(services, body)
        services.data.cell.check(services, program)
    except ProgramError as exc:
        exc = blame_parameter(exc, body.parameters)
        issue = ValidationIssue(loc=["body", *field_path(exc.field)], msg=exc.reason)
        return ValidationResult(valid=False, errors=[issue])
    return ValidationResult(valid=True, errors=[])


_EXPORT = {200: {"content": {YAML: {}}, "description": "the program (YAML with ?format=yaml)"}}


@router.get("/{name}.yaml", responses={200: {"content": {YAML: {}}}}, response_class=Response)
def export_program(name: str, services: ServicesDep) -> Response:
    """The program document as a YAML file (importable with ``POST /programs``)."""
    try:
        return _yaml(services.data.programs.get(name))
    except HANDLED as exc:
        raise http_error(exc) from exc


@router.get("/{name}", response_model=ProgramOut, responses=_EXPORT)  # type: ignore[arg-type]
def get_program(
    name: str, services: ServicesDep, format: Literal["json", "yaml"] = "json"
) -> ProgramOut | Response:
    """The program with its parameters and revision; ``?format=yaml`` gives the document as
    YAML instead. 404 for an unknown name."""
    try:
        entry = services.data.programs.get(name)
    except HANDLED as exc:
        raise http_error(exc) from exc
    return _yaml(entry) if format == "yaml" else _out(services, entry)


@router.put("/{name}", openapi_extra=PROGRAM_BODY, responses={201: {"model": ProgramOut}})
def replace_program(
    name: str, program: ProgramBody, services: ServicesDep, response: Response
) -> ProgramOut:
    """Create (201) or replace (200, revision + 1) the stored program ``name``; the
    document's name must be ``name``. 403 for a built-in."""
    _checked(services, program)
    try:
        entry, created = services.data.programs.replace(name, program)
    except HANDLED as exc:
        raise http_error(exc) from exc
    if created:
        response.status_code = status.HTTP_201_CREATED
    return _out(services, entry)


@router.delete("/{name}", status_code=status.HTTP_204_NO_CONTENT)
def delete_program(name: str, services: ServicesDep) -> None:
    """403 for a built-in, 404 for no such stored program. Its past runs keep their copy."""
    try:
        services.data.programs.delete(name)
    except HANDLED as exc:
        raise http_error(exc) from exc
