"""A program: a hierarchical state machine of skills, as data (YAML or JSON).

The root is a use of a skill (from the library or defined in the program's own ``skills``)
with parameter values; composites nest to any depth.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from controlcore.skills.prototypes import SkillPrototype, SkillRef


class ProgramDocument(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    kind: Literal["program"] = "program"
    name: str = Field(min_length=1, max_length=200)
    description: str = ""
    root: SkillRef = Field(description="the skill the program runs")
    skills: list[SkillPrototype] = Field(
        default_factory=list, description="the program's own skill prototypes"
    )
    timeout: float = Field(120.0, gt=0.0, le=3600.0, description="[s] of simulated time")
