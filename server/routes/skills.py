"""The skill library and the program format, for editors and MES integrations."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, status
from pydantic import TypeAdapter

from controlcore.errors import ProgramError
from controlcore.skills.program import Program
from controlcore.skills.prototypes import ResolvedSkill
from server.services import Services, get_services

router = APIRouter(tags=["skills"])

ServicesDep = Annotated[Services, Depends(get_services)]


@router.get("/skills")
def list_skills(services: ServicesDep) -> list[ResolvedSkill]:
    """Every skill of the library, resolved: kind, parameters (type, unit, visibility,
    default), structure."""
    library = services.runtime.library
    return [library.resolve(name) for name in library.names()]


@router.get("/skills/{name}")
def get_skill(name: str, services: ServicesDep) -> ResolvedSkill:
    try:
        return services.runtime.library.resolve(name)
    except ProgramError as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, exc.reason) from exc


@router.get("/schema/program")
def program_schema() -> dict[str, Any]:
    """JSON Schema of a run's ``program`` (a program document or a move-to), the one the
    server validates against."""
    schema: dict[str, Any] = TypeAdapter(Program).json_schema()
    return schema
