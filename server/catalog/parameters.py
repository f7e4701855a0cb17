"""Parameters of a program: those of its root skill.

A program document's root is a use of a skill with values; the parameters that skill declares
(through its prototype chain) are the program's parameters, with their types, units, ranges
and defaults. A run or a job sets them with ``parameters: {name: value}``, which override the
root's ``values`` before the program is checked: a root sequence that declares ``force`` and
passes ``$force`` to its pressing child presses with 12 N for ``{"force": 12.0}``. A move-to
program has no parameters.
"""

from __future__ import annotations

from typing import Any

from controlcore.errors import ConfigurationError, ProgramError
from controlcore.skills.document import ProgramDocument
from controlcore.skills.parameters import ParameterSpec
from controlcore.skills.program import MoveToProgram
from controlcore.skills.prototypes import SkillLibrary

PARAMETERS = "parameters"  # the request field that carries them


def program_parameters(
    program: MoveToProgram | ProgramDocument, library: SkillLibrary
) -> dict[str, ParameterSpec]:
    """The parameters ``program`` takes (empty for a move-to or a root that does not
    resolve; the check of the program reports that)."""
    if not isinstance(program, ProgramDocument):
        return {}
    try:
        return library.with_local(program.skills).resolve(program.root.skill).parameters
    except (ProgramError, ConfigurationError):
        return {}


def with_parameters(
    program: MoveToProgram | ProgramDocument, parameters: dict[str, Any], library: SkillLibrary
) -> MoveToProgram | ProgramDocument:
    """``program`` with ``parameters`` set on its root. Raises ProgramError at
    ``parameters.<name>`` for a name the program does not have."""
    if not parameters:
        return program
    if not isinstance(program, ProgramDocument):
        raise ProgramError(
            f"{PARAMETERS}.{next(iter(parameters))}",
            f"program {program.name!r} is a move_to; it has no parameters",
        )
    known = program_parameters(program, library)
    for name in parameters:
        if name not in known:
            listed = ", ".join(sorted(known)) or "none"
            raise ProgramError(
                f"{PARAMETERS}.{name}",
                f"program {program.name!r} has no parameter {name!r}; its parameters: {listed}",
            )
    root = program.root.model_copy(update={"values": {**program.root.values, **parameters}})
    return program.model_copy(update={"root": root})


def blame_parameter(exc: ProgramError, parameters: dict[str, Any]) -> ProgramError:
    """An error about a root value that came from ``parameters``, moved to name the override
    (``program.root.values.force`` -> ``parameters.force``)."""
    prefix = "program.root.values."
    name = exc.field.removeprefix(prefix)
    if exc.field.startswith(prefix) and name in parameters:
        return ProgramError(f"{PARAMETERS}.{name}", exc.reason)
    return exc
