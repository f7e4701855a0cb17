"""Which skills a prototype or a program uses by name (for deletes that would break them)."""

from __future__ import annotations

from collections.abc import Iterable

from controlcore.skills.document import ProgramDocument
from controlcore.skills.prototypes import SkillPrototype


def prototype_uses(prototype: SkillPrototype) -> set[str]:
    """The skills ``prototype`` clones or runs as children or states."""
    used = {prototype.prototype} if prototype.prototype is not None else set()
    used.update(c.skill for c in prototype.children or ())
    used.update(s.skill for s in (prototype.states or {}).values())
    return used


def program_uses(program: ProgramDocument) -> set[str]:
    """The library skills ``program`` uses (its own prototypes excluded)."""
    own = {p.name for p in program.skills}
    used = {program.root.skill}
    for p in program.skills:
        used |= prototype_uses(p)
    return used - own


def users_of(name: str, prototypes: Iterable[SkillPrototype]) -> list[str]:
    return sorted(p.name for p in prototypes if name in prototype_uses(p))
