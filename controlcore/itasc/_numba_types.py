"""Array aliases for the type hints of the compiled kernels."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Arr = NDArray[np.float64]
IArr = NDArray[np.int64]
