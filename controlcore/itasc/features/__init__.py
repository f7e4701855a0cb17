"""Feature spaces a constraint can be expressed in."""

from controlcore.itasc.features.base import Feature, select_axes
from controlcore.itasc.features.joint import JointPositionFeature
from controlcore.itasc.features.orientation import ORIENTATION_AXES, OrientationFeature, rpy_matrix
from controlcore.itasc.features.pose import POSE_AXES, PoseFeature
from controlcore.itasc.features.position import POSITION_AXES, PositionFeature
from controlcore.itasc.features.velocity import (
    ANGULAR_AXES,
    LINEAR_AXES,
    AngularVelocityFeature,
    LinearVelocityFeature,
)
from controlcore.itasc.features.wrench import (
    FORCE_AXES,
    TORQUE_AXES,
    ForceFeature,
    TorqueFeature,
    force_on_environment,
    moment_on_environment,
)

__all__ = [
    "ANGULAR_AXES",
    "FORCE_AXES",
    "LINEAR_AXES",
    "ORIENTATION_AXES",
    "POSE_AXES",
    "POSITION_AXES",
    "TORQUE_AXES",
    "AngularVelocityFeature",
    "Feature",
    "ForceFeature",
    "JointPositionFeature",
    "LinearVelocityFeature",
    "OrientationFeature",
    "PoseFeature",
    "PositionFeature",
    "TorqueFeature",
    "force_on_environment",
    "moment_on_environment",
    "rpy_matrix",
    "select_axes",
]
