"""Skill parameters: a type, a unit, a visibility level for the editor, and a value check."""

from __future__ import annotations

import enum
import math
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from controlcore.errors import ProgramError

LINEAR_AXES = ("x", "y", "z")
ROTATION_AXES = ("rx", "ry", "rz")


class Visibility(enum.StrEnum):
    """Who sees a parameter in the editor: a process expert sets required and basic ones."""

    REQUIRED = "required"
    BASIC = "basic"
    EXPERT = "expert"


class ParameterType(enum.StrEnum):
    NUMBER = "number"
    AXIS = "axis"  # a signed linear axis of a frame: x, -y, +z ...
    ROTATION_AXIS = "rotation_axis"  # a signed rotation axis: rx, -ry ...
    FRAME = "frame"  # an object frame name: world, plate, entry, user frames
    VECTOR3 = "vector3"  # three numbers, e.g. a position [m]
    RPY = "rpy"  # roll, pitch, yaw [rad]
    TEXT = "text"


class Axis(tuple[str, float]):
    """A signed axis: (name, +1 or -1)."""

    @staticmethod
    def parse(value: str, known: tuple[str, ...]) -> Axis | None:
        text = value.strip()
        sign = -1.0 if text[:1] == "-" else 1.0
        name = text[1:] if text[:1] in "+-" and text else text
        return Axis((name, sign)) if name in known else None


class ParameterSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    type: ParameterType
    unit: str = ""
    visibility: Visibility = Visibility.BASIC
    default: Any = None
    minimum: float | None = None
    maximum: float | None = None
    description: str = ""
    choices: list[str] | None = Field(None, description="allowed values of a text parameter")

    def check(self, value: Any, path: str) -> Any:
        """Validate ``value`` for this parameter; returns it normalized (floats, Axis).
        Raises ProgramError naming ``path``."""
        t = self.type
        if t is ParameterType.NUMBER:
            number = _number(value, path)
            if self.minimum is not None and number < self.minimum:
                raise ProgramError(
                    path, f"{number:g} {self.unit} is below the minimum {self.minimum:g}"
                )
            if self.maximum is not None and number > self.maximum:
                raise ProgramError(
                    path, f"{number:g} {self.unit} is above the maximum {self.maximum:g}"
                )
            return number
        if t in (ParameterType.AXIS, ParameterType.ROTATION_AXIS):
            known = LINEAR_AXES if t is ParameterType.AXIS else ROTATION_AXES
            axis = Axis.parse(value, known) if isinstance(value, str) else None
            if axis is None:
                raise ProgramError(
                    path,
                    f"{value!r} is not an axis; use one of {', '.join(known)} "
                    "with an optional - sign",
                )
            return axis
        if t in (ParameterType.VECTOR3, ParameterType.RPY):
            if not isinstance(value, list | tuple) or len(value) != 3:
                raise ProgramError(path, f"needs three numbers, got {value!r}")
            return tuple(_number(v, f"{path}[{i}]") for i, v in enumerate(value))
        if not isinstance(value, str) or not value:
            raise ProgramError(path, f"needs a name, got {value!r}")
        if self.choices is not None and value not in self.choices:
            raise ProgramError(path, f"{value!r} is not one of {', '.join(self.choices)}")
        return value


def _number(value: Any, path: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ProgramError(path, f"needs a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise ProgramError(path, f"needs a finite number, got {value!r}")
    return number
