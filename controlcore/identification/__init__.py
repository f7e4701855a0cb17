"""Online identification of linear models: modal form and the identifying EKF."""

from controlcore.identification.convergence import Convergence, ConvergenceMonitor
from controlcore.identification.iekf import IdentifyingEKF, IEKFSettings, damping_ratio
from controlcore.identification.modal import ModalModel, pair_step, real_step
from controlcore.identification.step_fit import StepFit, fit_step

__all__ = [
    "Convergence",
    "ConvergenceMonitor",
    "IEKFSettings",
    "IdentifyingEKF",
    "ModalModel",
    "StepFit",
    "damping_ratio",
    "fit_step",
    "pair_step",
    "real_step",
]
