"""Small sweeps for the sweep tests: the press on the plate, held half a second, on the UR5
(the fastest robot to simulate)."""

from __future__ import annotations

from typing import Any

from controlcore.sweep import SweepSpec


def short_press(**changes: Any) -> SweepSpec:
    """``press_on_plate`` for 0.5 s; ``changes`` replace top-level fields of the spec."""
    data: dict[str, Any] = {
        "kind": "sweep",
        "name": "short press",
        "program": {"name": "press_on_plate", "overrides": {"press_and_hold": {"seconds": 0.5}}},
        "grid": {"robots": ["ur5"], "stiffness": [10800.0]},
        "max_time": 15.0,
    }
    data.update(changes)
    return SweepSpec.from_dict(data)
