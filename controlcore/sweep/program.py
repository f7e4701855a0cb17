"""The program a sweep runs: a program file of the library or an inline document, with
parameter values overridden.

An override names a skill and gives values: they are merged into every use of that skill in
the program (its root and the children and states of its own skills), over the values the
program passes. ``{push: {controller: impedance}}`` turns every push of ``press_on_plate``
into an impedance push; ``{press_and_hold: {seconds: 5.0}}`` holds the press longer.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from controlcore.errors import ProgramError, SweepSpecError
from controlcore.itasc.frames import FrameRegistry
from controlcore.sim.scene import CellSpec, cell_frames
from controlcore.skills.document import ProgramDocument
from controlcore.skills.plan import plan_program
from controlcore.skills.prototypes import PROGRAMS_DIR, SkillLibrary, SkillPrototype, SkillRef

Overrides = Mapping[str, Mapping[str, Any]]  # skill name -> parameter -> value


def program_names(directory: Path = PROGRAMS_DIR) -> list[str]:
    """Names (file stems) of the program documents in ``directory``."""
    return sorted(p.stem for p in directory.glob("*.yaml"))


def load_program(name: str, field: str, directory: Path = PROGRAMS_DIR) -> ProgramDocument:
    """The program document ``name``.yaml of ``directory``; SweepSpecError at ``field`` if
    there is none or it is not a skill program."""
    path = directory / f"{name}.yaml"
    if not path.is_file():
        known = ", ".join(program_names(directory))
        raise SweepSpecError(field, f"unknown program {name!r}; known: {known}")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise SweepSpecError(field, f"program file {path.name} is not YAML: {exc}") from exc
    if not isinstance(data, dict) or data.get("kind") != "program":
        raise SweepSpecError(field, f"{name!r} is not a skill program (kind: program)")
    try:
        return ProgramDocument.model_validate(data)
    except ValidationError as exc:
        raise SweepSpecError(field, f"program file {path.name}: {exc}") from exc


def with_overrides(doc: ProgramDocument, overrides: Overrides, field: str) -> ProgramDocument:
    """``doc`` with the values of ``overrides`` merged into every use of the named skills.

    Raises SweepSpecError at ``field.<skill>`` for a skill the program does not use.
    """
    if not overrides:
        return doc
    used: set[str] = set()

    def ref(r: SkillRef) -> SkillRef:
        used.add(r.skill)
        extra = overrides.get(r.skill)
        return r if not extra else r.model_copy(update={"values": {**r.values, **extra}})

    def prototype(p: SkillPrototype) -> SkillPrototype:
        update: dict[str, Any] = {}
        if p.children is not None:
            update["children"] = [ref(c) for c in p.children]
        if p.states is not None:
            update["states"] = {name: ref(s) for name, s in p.states.items()}
        return p.model_copy(update=update)

    out = doc.model_copy(
        update={"root": ref(doc.root), "skills": [prototype(p) for p in doc.skills]}
    )
    for name in overrides:
        if name not in used:
            raise SweepSpecError(
                f"{field}.{name}",
                f"the program uses no skill {name!r}; it uses: {', '.join(sorted(used))}",
            )
    return out


def check_program(doc: ProgramDocument, cell: CellSpec, field: str) -> None:
    """Plan ``doc`` against the library and the cell's frames, as a run would before it
    starts; SweepSpecError at ``field`` with the program's own field path on failure."""
    frames = FrameRegistry(cell_frames(cell)).names()
    try:
        plan_program(doc, SkillLibrary.load(), frames)
    except ProgramError as exc:
        raise SweepSpecError(field, str(exc)) from exc
