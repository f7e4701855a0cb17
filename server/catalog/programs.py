"""The programs a cell can run by name: the examples shipped in ``skill_library/programs``
(read-only built-ins, always the installed version) and the user's, stored in the database.

A program is stored under its document's ``name``. Built-ins cannot be replaced or deleted;
to change one, save a copy under a new name.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from pydantic import TypeAdapter, ValidationError

from controlcore.errors import ConfigurationError, ProgramError, UnknownNameError
from controlcore.skills.document import ProgramDocument
from controlcore.skills.program import MoveToProgram, Program
from controlcore.skills.prototypes import PROGRAMS_DIR, SkillLibrary
from server.catalog.errors import ReadOnlyError
from server.catalog.parameters import with_parameters
from server.catalog.references import program_uses
from server.store.documents import DuplicateError, NamedDocuments, StoredDocument

PROGRAM = TypeAdapter[MoveToProgram | ProgramDocument](Program)


@dataclass(frozen=True)
class ProgramEntry:
    name: str
    program: MoveToProgram | ProgramDocument
    builtin: bool
    revision: int  # 0 for a built-in
    created_at: float | None  # wall clock [s since epoch]; None for a built-in
    updated_at: float | None


def document_of(program: MoveToProgram | ProgramDocument) -> dict[str, Any]:
    """The program as plain data without its defaults (``kind`` always first), for storage
    and YAML export; it validates back to the same program."""
    return {"kind": program.kind, **program.model_dump(mode="json", exclude_defaults=True)}


def load_builtin_programs(
    directory: Path = PROGRAMS_DIR,
) -> dict[str, MoveToProgram | ProgramDocument]:
    programs: dict[str, MoveToProgram | ProgramDocument] = {}
    for path in sorted(directory.glob("*.yaml")):
        try:
            program = PROGRAM.validate_python(yaml.safe_load(path.read_text()))
        except (yaml.YAMLError, ValidationError) as exc:
            raise ConfigurationError(f"example program {path.name}: {exc}") from exc
        programs[program.name] = program
    return programs


def check_name(name: str) -> None:
    if "/" in name or name.endswith(".yaml") or name != name.strip():
        raise ProgramError(
            "name",
            f"{name!r} cannot name a stored program (no '/', no surrounding spaces, "
            "not ending in '.yaml')",
        )


class ProgramCatalog:
    def __init__(
        self, builtin: dict[str, MoveToProgram | ProgramDocument], stored: NamedDocuments
    ) -> None:
        self.builtin = builtin
        self.stored = stored
        self._lock = threading.Lock()

    def _entry(self, doc: StoredDocument) -> ProgramEntry:
        program = PROGRAM.validate_python(doc.document)
        return ProgramEntry(doc.name, program, False, doc.revision, doc.created_at, doc.updated_at)

    def entries(self) -> list[ProgramEntry]:
        """Built-ins first, then the stored programs, each by name."""
        builtin = [ProgramEntry(n, p, True, 0, None, None) for n, p in sorted(self.builtin.items())]
        return builtin + [self._entry(d) for d in self.stored.items()]

    def get(self, name: str) -> ProgramEntry:
        if name in self.builtin:
            return ProgramEntry(name, self.builtin[name], True, 0, None, None)
        doc = self.stored.get(name)
        if doc is None:
            raise UnknownNameError("program", name, [e.name for e in self.entries()])
        return self._entry(doc)

    def instantiate(
        self, name: str, parameters: dict[str, Any], library: SkillLibrary
    ) -> MoveToProgram | ProgramDocument:
        """The program ``name`` with ``parameters`` set (see ``catalog.parameters``);
        ProgramError at ``program_name`` or ``parameters.<name>``."""
        try:
            program = self.get(name).program
        except UnknownNameError as exc:
            raise ProgramError("program_name", str(exc)) from exc
        return with_parameters(program, parameters, library)

    def create(self, program: MoveToProgram | ProgramDocument) -> ProgramEntry:
        """Store a new program (checked by the caller); DuplicateError if the name is taken."""
        check_name(program.name)
        with self._lock:
            if program.name in self.builtin:
                raise DuplicateError(
                    f"{program.name!r} is a built-in program; save it under another name"
                )
            return self._entry(self.stored.create(program.name, document_of(program)))

    def replace(
        self, name: str, program: MoveToProgram | ProgramDocument
    ) -> tuple[ProgramEntry, bool]:
        """Create or replace the stored program ``name``; True if created."""
        if program.name != name:
            raise ProgramError("name", f"{program.name!r} differs from the program's name in "
                                       f"the path, {name!r}")  # fmt: skip
        check_name(name)
        with self._lock:
            if name in self.builtin:
                raise ReadOnlyError(f"{name!r} is a built-in program and cannot be changed")
            doc, created = self.stored.replace(name, document_of(program))
            return self._entry(doc), created

    def delete(self, name: str) -> None:
        with self._lock:
            if name in self.builtin:
                raise ReadOnlyError(f"{name!r} is a built-in program and cannot be deleted")
            if not self.stored.delete(name):
                raise UnknownNameError(
                    "stored program", name, [d.name for d in self.stored.items()]
                )

    def using(self, skill: str) -> list[str]:
        """Stored programs that use the library skill ``skill``."""
        return [
            e.name
            for e in self.entries()
            if not e.builtin
            and isinstance(e.program, ProgramDocument)
            and skill in program_uses(e.program)
        ]
