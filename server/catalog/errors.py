"""Why a change to the library or the programs was refused (the routes map them to 403/409)."""

from __future__ import annotations

from controlcore.errors import TaskbenchError


class ReadOnlyError(TaskbenchError):
    """A built-in skill or program cannot be changed or deleted."""


class InUseError(TaskbenchError):
    """A skill cannot be deleted while other skills or programs use it."""
