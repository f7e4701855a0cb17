"""Controllers: map a feature's measurement and reference to a feature rate."""

from controlcore.controllers.proportional import ProportionalController

__all__ = ["ProportionalController"]
