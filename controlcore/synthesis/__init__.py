"""Automatic position-controller synthesis: saturating dynamic output feedback (ARF) by LMIs."""

from controlcore.synthesis.acceptance import AcceptanceReport, check_acceptance
from controlcore.synthesis.arf_matrices import ContinuousArf, DiscreteArf
from controlcore.synthesis.bisection import (
    DEFAULT_SOLVERS,
    BisectionOutcome,
    BisectionStep,
    bisect_decay,
)
from controlcore.synthesis.lmi import FAMILIES, ArfProblem, build_arf_problem
from controlcore.synthesis.plant import PositionPlant, integrate_velocity_model, plant_from_modal
from controlcore.synthesis.reconstruction import Reconstruction, reconstruct
from controlcore.synthesis.region import PoleRegion
from controlcore.synthesis.result import SolveStats, SynthesisResult
from controlcore.synthesis.scaling import DesignScaling
from controlcore.synthesis.simulation import StepResponse, simulate_step
from controlcore.synthesis.synthesize import synthesize

__all__ = [
    "DEFAULT_SOLVERS",
    "FAMILIES",
    "AcceptanceReport",
    "ArfProblem",
    "BisectionOutcome",
    "BisectionStep",
    "ContinuousArf",
    "DesignScaling",
    "DiscreteArf",
    "PoleRegion",
    "PositionPlant",
    "Reconstruction",
    "SolveStats",
    "StepResponse",
    "SynthesisResult",
    "bisect_decay",
    "build_arf_problem",
    "check_acceptance",
    "integrate_velocity_model",
    "plant_from_modal",
    "reconstruct",
    "simulate_step",
    "synthesize",
]
