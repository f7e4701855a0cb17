"""Controllers: map a feature's measurement and reference to a feature rate."""

from controlcore.controllers.base import Controller
from controlcore.controllers.feedforward import FeedforwardController
from controlcore.controllers.proportional import ProportionalController
from controlcore.controllers.trapezoid import TrapezoidController

__all__ = ["Controller", "FeedforwardController", "ProportionalController", "TrapezoidController"]
