"""Sweep specification: one program over a grid of robots and environments.

A sweep is a YAML document (see ``skill_library/sweeps/``)::

    kind: sweep
    name: push transfer
    program:
      name: press_on_plate            # a program of skill_library/programs, or
      # document: {kind: program, ...}  an inline program document
      overrides: {press_and_hold: {seconds: 6.0}}   # skill -> parameter values, every cell
    grid:
      robots: [ur5, panda, xarm7]     # robot profiles
      stiffness: [260, 10800, 18200]  # plate spring [N/m]
      latency_cycles: [0, 2]          # command delay cycles added to the profile's
      noise_force: [null, 0.5]        # F/T force noise std [N]; null: the profile's own
      variants:                       # named program overrides, e.g. the push controller
        ppc: {push: {controller: ppc}}
        impedance: {push: {controller: impedance, compliance: 2.0e-5}}
    repetitions: 1                    # repetition r of every cell runs with seed + r
    seed: 0
    max_time: 30.0                    # simulated seconds per cell, then the cell fails
    stop_when_settled: null           # [s] end a cell once every push has held its band

Errors raise :class:`SweepSpecError` naming the field (``grid.stiffness.2``,
``grid.variants.impedance.push``, ``program.name``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    model_validator,
)

from controlcore.errors import SweepSpecError
from controlcore.robots.profile import available_profiles
from controlcore.sim.scene import CellSpec
from controlcore.skills.document import ProgramDocument
from controlcore.sweep.program import check_program, load_program, with_overrides


def _known_robot(name: str) -> str:
    known = available_profiles()
    if name not in known:
        raise ValueError(f"unknown robot profile {name!r}; known: {', '.join(known)}")
    return name


def _unique(values: list[Any]) -> list[Any]:
    if len(set(values)) != len(values):
        raise ValueError(f"values repeat: {values}")
    return values


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


SkillValues = dict[str, dict[str, Any]]  # skill name -> parameter -> value
RobotName = Annotated[str, AfterValidator(_known_robot)]
Stiffness = Annotated[float, Field(gt=0.0, le=1e7)]
Latency = Annotated[int, Field(ge=0, le=50)]
Noise = Annotated[float, Field(ge=0.0, le=100.0)] | None


class ProgramSource(_Model):
    name: str | None = Field(None, description="a program of skill_library/programs")
    document: ProgramDocument | None = Field(None, description="an inline program document")
    overrides: SkillValues = Field(
        default_factory=dict, description="skill -> parameter values, for every cell"
    )

    @model_validator(mode="after")
    def _one_source(self) -> ProgramSource:
        if (self.name is None) == (self.document is None):
            raise ValueError("give exactly one of name and document")
        return self


def _profile_noise() -> list[float | None]:
    return [None]


def _no_variants() -> dict[str, SkillValues]:
    return {"default": {}}


class Grid(_Model):
    robots: Annotated[list[RobotName], AfterValidator(_unique)] = Field(
        default_factory=lambda: ["ur5"], min_length=1
    )
    stiffness: Annotated[list[Stiffness], AfterValidator(_unique)] = Field(
        default_factory=lambda: [18200.0], min_length=1, description="plate spring [N/m]"
    )
    latency_cycles: Annotated[list[Latency], AfterValidator(_unique)] = Field(
        default_factory=lambda: [0], min_length=1, description="extra command delay cycles"
    )
    noise_force: Annotated[list[Noise], AfterValidator(_unique)] = Field(
        default_factory=_profile_noise, min_length=1, description="F/T force noise std [N]"
    )
    variants: dict[str, SkillValues] = Field(
        default_factory=_no_variants,
        min_length=1,
        description="name -> skill -> parameter values (e.g. the push controller)",
    )

    @property
    def size(self) -> int:
        return (
            len(self.robots) * len(self.stiffness) * len(self.latency_cycles)
            * len(self.noise_force) * len(self.variants)
        )  # fmt: skip


MAX_CELLS = 10000


class SweepSpec(_Model):
    kind: Literal["sweep"] = "sweep"
    name: str = Field(min_length=1, max_length=200)
    description: str = ""
    program: ProgramSource
    grid: Grid = Field(default_factory=Grid)
    cell: CellSpec = Field(
        default_factory=CellSpec,
        description="the cell; the grid sets the plate's stiffness and the seed of each cell",
    )
    repetitions: int = Field(1, ge=1, le=100)
    seed: int = Field(0, ge=0, le=2**31 - 1, description="repetition r runs with seed + r")
    max_time: float = Field(60.0, gt=0.0, le=3600.0, description="simulated s per cell")
    stop_when_settled: float | None = Field(
        None,
        gt=0.0,
        le=60.0,
        description="end a cell once every active push has kept its band this long [s]; "
        "the cell then has no cycle time",
    )

    @model_validator(mode="after")
    def _programs_check(self, info: ValidationInfo) -> SweepSpec:
        if self.grid.size * self.repetitions > MAX_CELLS:
            raise SweepSpecError(
                "grid", f"{self.grid.size * self.repetitions} cells; at most {MAX_CELLS}"
            )
        if info.context is not None and info.context.get("stored"):
            return self  # checked when it was started; the library may have changed since
        source = self.program
        field = "program.name" if source.document is None else "program.document"
        field = "program.overrides" if source.overrides else field
        base = self.base_program()
        base_error: SweepSpecError | None = None
        try:  # the program alone may lack values that every variant gives
            check_program(base, self.cell, field)
        except SweepSpecError as exc:
            base_error = exc
        for variant in self.grid.variants:
            try:
                check_program(self.program_for(variant, base), self.cell,
                              f"grid.variants.{variant}")  # fmt: skip
            except SweepSpecError:
                if base_error is not None:  # the program's fault, not the variant's
                    raise base_error from None
                raise
        return self

    def base_program(self) -> ProgramDocument:
        """The program with the sweep-wide overrides (read from the library on each call)."""
        source = self.program
        doc = source.document or load_program(source.name or "", "program.name")
        return with_overrides(doc, source.overrides, "program.overrides")

    def program_for(self, variant: str, base: ProgramDocument | None = None) -> ProgramDocument:
        """The program a cell of ``variant`` runs; ``base``: :meth:`base_program`, if the
        caller has it already."""
        field = f"grid.variants.{variant}"
        if variant not in self.grid.variants:
            raise SweepSpecError(field, f"no such variant; known: {', '.join(self.grid.variants)}")
        doc = self.base_program() if base is None else base
        return with_overrides(doc, self.grid.variants[variant], field)

    @property
    def cell_count(self) -> int:
        return self.grid.size * self.repetitions

    @staticmethod
    def from_dict(data: Any, *, stored: bool = False) -> SweepSpec:
        """Validate ``data``; SweepSpecError naming the first invalid field (all in the
        message). stored: a spec read back with its result, not planned against today's
        library again (a program may have changed or gone since it ran)."""
        try:
            return SweepSpec.model_validate(data, context={"stored": stored})
        except ValidationError as exc:
            errors = exc.errors()
            fields = [".".join(map(str, e["loc"])) or "spec" for e in errors]
            first = errors[0]["msg"]
            rest = "; ".join(
                f"{f}: {e['msg']}" for f, e in zip(fields[1:], errors[1:], strict=True)
            )
            raise SweepSpecError(fields[0], first + (f" (also {rest})" if rest else "")) from exc

    @staticmethod
    def from_yaml(source: str | Path) -> SweepSpec:
        """A spec from a YAML file path or YAML text."""
        text = source.read_text() if isinstance(source, Path) else source
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise SweepSpecError("spec", f"not YAML: {exc}") from exc
        if not isinstance(data, dict):
            raise SweepSpecError("spec", "needs a mapping with kind: sweep")
        return SweepSpec.from_dict(data)
