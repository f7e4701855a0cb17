"""The skill library (built-in and user prototypes) and the program format, for editors and
MES integrations. User prototypes are stored in the database; built-ins are read-only."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, Response, status
from pydantic import BaseModel, Field, TypeAdapter

from controlcore.errors import ProgramError
from controlcore.skills.program import Program
from controlcore.skills.prototypes import ResolvedSkill, SkillPrototype
from server.routes.problems import HANDLED, http_error
from server.services import Services, get_services

router = APIRouter(tags=["skills"])

ServicesDep = Annotated[Services, Depends(get_services)]


class SkillOut(ResolvedSkill):
    builtin: bool = Field(description="part of the installed library (read-only)")


class UserSkillOut(BaseModel):
    skill: SkillOut = Field(description="the stored prototype, resolved")
    prototype: SkillPrototype = Field(description="the prototype as stored")


def _resolved(services: Services, name: str) -> SkillOut:
    skills = services.data.skills
    resolved = skills.library.resolve(name)
    return SkillOut(**resolved.model_dump(), builtin=skills.is_builtin(name))


@router.get("/skills")
def list_skills(services: ServicesDep) -> list[SkillOut]:
    """Every skill of the library, resolved: kind, parameters (type, unit, visibility,
    default), structure; built-in and user ones."""
    library = services.data.skills.library
    return [_resolved(services, name) for name in library.names()]


@router.get("/skills/{name}")
def get_skill(name: str, services: ServicesDep) -> SkillOut:
    """One skill, resolved through its prototype chain; 404 if the library has no such skill."""
    try:
        return _resolved(services, name)
    except ProgramError as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, exc.reason) from exc


@router.post("/skills", status_code=status.HTTP_201_CREATED)
def create_skill(prototype: SkillPrototype, services: ServicesDep) -> UserSkillOut:
    """Add a user prototype (usually a clone of a library skill with some values set).
    409 if the name is taken (a built-in or a user skill); 422 if it does not resolve."""
    try:
        services.data.skills.create(prototype)
    except HANDLED as exc:
        raise http_error(exc) from exc
    return UserSkillOut(skill=_resolved(services, prototype.name), prototype=prototype)


@router.put("/skills/{name}", responses={201: {"model": UserSkillOut}})
def replace_skill(
    name: str, prototype: SkillPrototype, services: ServicesDep, response: Response
) -> UserSkillOut:
    """Create (201) or replace (200) a user prototype. 403 for a built-in skill; 422 if the
    body's name differs from the path's or the prototype does not resolve."""
    try:
        if prototype.name != name:
            raise ProgramError("name", f"{prototype.name!r} differs from the path's {name!r}")
        if services.data.skills.replace(prototype):
            response.status_code = status.HTTP_201_CREATED
    except HANDLED as exc:
        raise http_error(exc) from exc
    return UserSkillOut(skill=_resolved(services, name), prototype=prototype)


@router.delete("/skills/{name}", status_code=status.HTTP_204_NO_CONTENT)
def delete_skill(name: str, services: ServicesDep) -> None:
    """403 for a built-in skill, 404 for no such user skill, 409 while other user skills or
    stored programs use it (the message lists them)."""
    try:
        services.data.skills.delete(name)
    except HANDLED as exc:
        raise http_error(exc) from exc


@router.get("/schema/program")
def program_schema() -> dict[str, Any]:
    """JSON Schema of a run's ``program`` (a program document or a move-to), the one the
    server validates against."""
    schema: dict[str, Any] = TypeAdapter(Program).json_schema()
    return schema
