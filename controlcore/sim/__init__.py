"""MuJoCo simulation of the robot cell."""

from controlcore.sim.cell import Measurement, SimCell
from controlcore.sim.delay_line import DelayLine
from controlcore.sim.scene import CellSpec, PlateSpec, TableSpec

__all__ = ["CellSpec", "DelayLine", "Measurement", "PlateSpec", "SimCell", "TableSpec"]
