"""F/T signal processing between the sensor and the constraints."""

from controlcore.sensing.bias import estimate_bias
from controlcore.sensing.filters import FilteredDerivative, LowPass
from controlcore.sensing.tool_gravity import GRAVITY, ToolGravity

__all__ = ["GRAVITY", "FilteredDerivative", "LowPass", "ToolGravity", "estimate_bias"]
