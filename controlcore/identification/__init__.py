"""Online identification of linear models: modal form and the identifying EKF."""

from controlcore.identification.convergence import Convergence, ConvergenceMonitor
from controlcore.identification.iekf import IdentifyingEKF, IEKFSettings, damping_ratio
from controlcore.identification.modal import ModalModel, pair_step, real_step

__all__ = [
    "Convergence",
    "ConvergenceMonitor",
    "IEKFSettings",
    "IdentifyingEKF",
    "ModalModel",
    "damping_ratio",
    "pair_step",
    "real_step",
]
