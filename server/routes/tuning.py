"""Identification jobs and controller syntheses: start, follow, stop or cancel, apply.

An identification learns the tool's velocity response on one axis from the robot's own
motion while a watched skill runs; a synthesis turns an identified model into a certified ARF
position controller in a worker process; applying it publishes the controller under a name
that move-to skills load (``controller: arf``, ``arf: NAME``).
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, Query, status
from pydantic import BaseModel, ConfigDict, Field

from controlcore.errors import (
    ConfigurationError,
    RuntimeStateError,
    SynthesisInputError,
    UnknownNameError,
)
from controlcore.identification.job import IdentificationSpec
from controlcore.identification.modal import ModalModel
from server.routes.problems import field_error, http_error
from server.services import Services, get_services
from server.tuning import synthesis_dict

router = APIRouter(tags=["identification and synthesis"])

ServicesDep = Annotated[Services, Depends(get_services)]
NAME = r"^[a-z][a-z0-9_]{0,63}$"


class IdentificationCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    model: str = Field("z", pattern=NAME, description="name the model is published under")
    axis: Literal["x", "y", "z", "rx", "ry", "rz"] = Field(
        "z", description="tool velocity axis (world axes; rx, ry, rz: angular)"
    )
    watch: str = Field(
        "*", min_length=1, max_length=200,
        description="skill name or node path prefix whose samples are used; '*': every run",
    )  # fmt: skip
    pairs: int = Field(1, ge=0, le=3, description="complex pole pairs of the model")
    reals: int = Field(1, ge=0, le=3, description="real poles of the model")
    speed_scale: float = Field(0.05, gt=0.0, le=5.0, description="typical speed [m/s, rad/s]")
    time_scale: float = Field(0.05, gt=0.0, le=10.0, description="typical time constant [s]")
    window: float = Field(1.0, gt=0.0, le=60.0, description="model error window [s]")
    rho: float = Field(0.5, gt=0.0, le=100.0, description="parameter process noise")
    seed: int = Field(0, ge=0, le=1_000_000, description="seed of the random start model")


class ModelIn(BaseModel):
    model_config = ConfigDict(extra="forbid")

    pairs: list[tuple[float, float]] = Field(description="(s, w) of each pole pair s +- j w")
    reals: list[float] = Field(description="real poles [1/s]")
    b: list[float] = Field(description="input vector, 2 per pair and 1 per real pole")
    d: float = 0.0


class SynthesisCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    identification: str | None = Field(None, description="use this identification's best model")
    model: ModelIn | None = Field(None, description="or this velocity model")
    u_max: float = Field(0.2, gt=0.0, le=2.0, description="speed limit [m/s]")
    x0_box: list[float] = Field(
        [0.35, 0.2, 10.0, 100.0], min_length=2, max_length=8,
        description="initial-state box: position [m], velocity [m/s], acceleration, jerk ...",
    )  # fmt: skip
    rho: float = Field(150.0, gt=0.0, le=2000.0, description="poles: Re >= -rho / 2 [1/s]")
    theta_max: float = Field(300.0, gt=0.0, le=5000.0, description="cone: |Im| <= |Re| theta/rho")


class Apply(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(pattern=NAME, description="the name move-to skills use (arf: NAME)")


@router.post("/identifications", status_code=status.HTTP_201_CREATED)
def start_identification(body: IdentificationCreate, services: ServicesDep) -> dict[str, Any]:
    """Start identifying; 409 while another identification runs."""
    try:
        spec = IdentificationSpec(
            model=body.model, axis=body.axis, pairs=body.pairs, reals=body.reals,
            watch=body.watch, seed=body.seed, time_scale=body.time_scale,
            speed_scale=body.speed_scale, rho=body.rho, window=body.window,
        )  # fmt: skip
    except ConfigurationError as exc:  # what the field checks above cannot see: no pole at all
        raise field_error("pairs", str(exc)) from exc
    try:
        return services.tuning.identify(spec).as_dict()
    except RuntimeStateError as exc:
        raise http_error(exc) from exc


@router.get("/identifications")
def list_identifications(services: ServicesDep) -> list[dict[str, Any]]:
    return [i.as_dict() for i in services.tuning.identifications()]


@router.get("/identifications/{ident_id}")
def get_identification(
    ident_id: str, services: ServicesDep,
    history: Annotated[bool, Query(description="include the readings so far")] = False,
) -> dict[str, Any]:  # fmt: skip
    try:
        return services.tuning.identification(ident_id).as_dict(history)
    except UnknownNameError as exc:
        raise http_error(exc) from exc


@router.post("/identifications/{ident_id}/stop", status_code=status.HTTP_202_ACCEPTED)
def stop_identification(ident_id: str, services: ServicesDep) -> dict[str, Any]:
    try:
        return services.tuning.stop_identification(ident_id).as_dict()
    except (UnknownNameError, RuntimeStateError) as exc:
        raise http_error(exc) from exc


@router.post("/syntheses", status_code=status.HTTP_202_ACCEPTED)
def start_synthesis(body: SynthesisCreate, services: ServicesDep) -> dict[str, Any]:
    """Synthesize an ARF from an identification's best model (or a given model) in a worker
    process; follow it with GET or on the stream's ``synthesis`` topic."""
    service = services.tuning
    if (body.identification is None) == (body.model is None):
        raise field_error("identification", "give either an identification id or a model")
    if body.model is not None:
        m = body.model
        try:
            model = ModalModel(tuple(m.pairs), tuple(m.reals), tuple(m.b), m.d)
        except ValueError as exc:
            raise field_error("model.b", str(exc)) from exc
        source = "model"
    else:
        assert body.identification is not None
        try:
            job = service.identification(body.identification).job
        except UnknownNameError as exc:
            raise http_error(exc) from exc
        model, source = job.result_model(), body.identification
    if not all(math.isfinite(v) and v > 0.0 for v in body.x0_box):
        raise field_error("x0_box", "every half width must be a positive number")
    try:
        synthesis = service.synthesize(source, model, body.u_max, tuple(body.x0_box), body.rho,
                                       body.theta_max)  # fmt: skip
    except SynthesisInputError as exc:  # the box covers fewer states than the plant has
        raise http_error(exc) from exc
    return synthesis_dict(*service.synthesis_state(synthesis.id))


@router.get("/syntheses")
def list_syntheses(services: ServicesDep) -> list[dict[str, Any]]:
    return [synthesis_dict(s, st) for s, st in services.tuning.syntheses()]


@router.get("/syntheses/{synthesis_id}")
def get_synthesis(synthesis_id: str, services: ServicesDep) -> dict[str, Any]:
    """Its state, the bisection steps so far and, once it succeeded, the result with the
    predicted step response on the design model."""
    service = services.tuning
    try:
        synthesis, st = service.synthesis_state(synthesis_id)
    except UnknownNameError as exc:
        raise http_error(exc) from exc
    result = service.result(synthesis_id) if st.state == "succeeded" else None
    return synthesis_dict(synthesis, st, result)


@router.post("/syntheses/{synthesis_id}/cancel", status_code=status.HTTP_202_ACCEPTED)
def cancel_synthesis(synthesis_id: str, services: ServicesDep) -> dict[str, Any]:
    service = services.tuning
    try:
        service.cancel(synthesis_id)
        return synthesis_dict(*service.synthesis_state(synthesis_id))
    except (UnknownNameError, RuntimeStateError) as exc:
        raise http_error(exc) from exc


@router.post("/syntheses/{synthesis_id}/apply")
def apply_synthesis(synthesis_id: str, body: Apply, services: ServicesDep) -> dict[str, Any]:
    """Publish the synthesized controller under ``name`` (409 unless it succeeded)."""
    service = services.tuning
    try:
        result = service.apply(synthesis_id, body.name)
        synthesis, st = service.synthesis_state(synthesis_id)
    except (UnknownNameError, RuntimeStateError) as exc:
        raise http_error(exc) from exc
    return synthesis_dict(synthesis, st, result)
