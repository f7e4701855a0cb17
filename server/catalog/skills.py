"""The skill library the cell runs: the built-in prototypes plus the user's, stored in the
database. Built-ins cannot be replaced or deleted; a user skill cannot shadow one."""

from __future__ import annotations

import threading
from collections.abc import Callable

from controlcore.errors import UnknownNameError
from controlcore.skills.prototypes import SkillLibrary, SkillPrototype
from server.catalog.errors import InUseError, ReadOnlyError
from server.catalog.references import users_of
from server.store.documents import DuplicateError, NamedDocuments


class SkillCatalog:
    def __init__(self, builtin: SkillLibrary, stored: NamedDocuments) -> None:
        self.builtin = builtin
        self.stored = stored
        self._lock = threading.Lock()
        self._library = self._merged()
        self.programs_using: Callable[[str], list[str]] = lambda name: []  # set by the programs

    def _merged(self) -> SkillLibrary:
        return self.builtin.with_local(self.user_prototypes())

    def user_prototypes(self) -> list[SkillPrototype]:
        return [SkillPrototype.model_validate(d.document) for d in self.stored.items()]

    @property
    def library(self) -> SkillLibrary:
        """Built-in and user prototypes together (a new object after every change)."""
        return self._library

    def is_builtin(self, name: str) -> bool:
        return name in self.builtin.names()

    def is_user(self, name: str) -> bool:
        return self.stored.get(name) is not None

    def _check(self, prototype: SkillPrototype) -> None:
        """Resolve ``prototype`` against the library (without its old version); ProgramError
        naming the field of the request body."""
        others = [p for p in self.user_prototypes() if p.name != prototype.name]
        self.builtin.with_local([*others, prototype]).resolve(prototype.name, "prototype")

    def create(self, prototype: SkillPrototype) -> None:
        """Add a user skill; DuplicateError if the name is taken, ProgramError if it does not
        resolve (unknown prototype, a cycle, no kind)."""
        with self._lock:
            if self.is_builtin(prototype.name):
                raise DuplicateError(
                    f"{prototype.name!r} is a built-in skill; clone it under a new name "
                    f"(prototype: {prototype.name})"
                )
            self._check(prototype)
            self.stored.create(prototype.name, prototype.model_dump(mode="json"))
            self._library = self._merged()

    def replace(self, prototype: SkillPrototype) -> bool:
        """Create or replace a user skill; True if created. ReadOnlyError for a built-in."""
        with self._lock:
            if self.is_builtin(prototype.name):
                raise ReadOnlyError(f"{prototype.name!r} is a built-in skill and cannot be changed")
            self._check(prototype)
            _, created = self.stored.replace(prototype.name, prototype.model_dump(mode="json"))
            self._library = self._merged()
            return created

    def delete(self, name: str) -> None:
        """ReadOnlyError for a built-in, UnknownNameError for no such user skill, InUseError
        while other user skills or stored programs use it."""
        with self._lock:
            if self.is_builtin(name):
                raise ReadOnlyError(f"{name!r} is a built-in skill and cannot be deleted")
            if not self.is_user(name):
                known = [d.name for d in self.stored.items()]
                raise UnknownNameError("user skill", name, known)
            skills = users_of(name, self.user_prototypes())
            programs = self.programs_using(name)
            if skills or programs:
                users = [f"skill {s!r}" for s in skills] + [f"program {p!r}" for p in programs]
                raise InUseError(f"{name!r} is used by {', '.join(users)}; change those first")
            self.stored.delete(name)
            self._library = self._merged()
