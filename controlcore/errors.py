"""The exception tree of taskbench: every library error derives from :class:`TaskbenchError`."""

from __future__ import annotations

from typing import Any


class TaskbenchError(Exception):
    """Root of all errors raised by taskbench on purpose.

    Errors pickle with their fields (``field``, ``known`` ...), so one raised in the control
    process reaches the API's process whole, whatever the subclass's constructor takes.
    """

    def __reduce__(self) -> tuple[Any, ...]:
        return _rebuild, (type(self), self.args, self.__dict__)


def _rebuild(cls: type[TaskbenchError], args: tuple[Any, ...], state: dict[str, Any]) -> Any:
    error = cls.__new__(cls)
    error.args = args
    error.__dict__.update(state)
    return error


class ConfigurationError(TaskbenchError):
    """A profile, a cell description or a setting is invalid."""


class UnknownNameError(ConfigurationError, KeyError):
    """A name (robot, frame, joint ...) does not exist; the message lists the known ones."""

    def __init__(self, kind: str, name: str, known: list[str] | tuple[str, ...]) -> None:
        self.kind = kind
        self.name = name
        self.known = tuple(known)
        super().__init__(f"unknown {kind} {name!r}; known: {', '.join(self.known)}")

    def __str__(self) -> str:  # KeyError would quote the message otherwise
        return str(self.args[0])


class RobotDescriptionError(ConfigurationError):
    """A URDF could not be found or processed."""


class ProgramError(TaskbenchError):
    """A program is invalid for the attached robot or cell (raised before anything moves)."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class RuntimeStateError(TaskbenchError):
    """A command does not fit the runtime's current state (e.g. a run is already active)."""


class SweepSpecError(ConfigurationError):
    """A sweep specification is invalid; ``field`` is the dotted path of the offending field
    (e.g. ``grid.stiffness.2``)."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class SynthesisError(TaskbenchError):
    """A controller synthesis could not produce a certified controller."""


class SynthesisInputError(SynthesisError, ValueError):
    """A synthesis input (model, bound, box, region, rate) is invalid."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class SynthesisInfeasibleError(SynthesisError):
    """The LMIs have no solution; ``culprits`` are the constraint families whose removal alone
    makes them feasible (relax the matching input), ``hint`` says which inputs those are."""

    def __init__(self, message: str, culprits: tuple[str, ...], hint: str) -> None:
        self.culprits = culprits
        self.hint = hint
        super().__init__(f"{message}; {hint}")


class SynthesisCancelledError(SynthesisError):
    """The synthesis was cancelled or ran out of its time limit before a result."""
