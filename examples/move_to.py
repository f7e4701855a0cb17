"""Move the tool of each robot to the same pose, headless and as fast as the CPU allows.

Shows the library without the server: build a Runtime for a robot profile, submit a program,
step the control loop unpaced, and read the run record and the telemetry. The same program runs
on the UR5, the Panda and the xArm7; only the robot profile changes.

    python examples/move_to.py
"""

from __future__ import annotations

import time

import numpy as np

from controlcore.robots import available_profiles
from controlcore.runtime import Runtime
from controlcore.skills import MoveToProgram

PROGRAM = MoveToProgram.model_validate(
    {"target": {"position": [0.45, 0.0, 0.15], "rpy": [np.pi, 0.0, 0.0]}, "max_speed": 0.25}
)


def main() -> None:
    widths = (-8, -10, 9, 11, 8, 12)  # negative: left-aligned
    header = ("robot", "status", "time [s]", "error [mm]", "peak qd", "x real time")
    print(
        " ".join(
            f"{h:{'<' if w < 0 else '>'}{abs(w)}}" for h, w in zip(header, widths, strict=True)
        )
    )
    for name in available_profiles():
        runtime = Runtime(name)
        started = time.perf_counter()
        record = runtime.run_until_finished(runtime.submit(PROGRAM).id, max_time=30.0)
        wall = time.perf_counter() - started
        rows, _ = runtime.telemetry.since(0)
        peak = float(np.abs(rows["qd_cmd"]).max())
        error_mm = (record.position_error or float("nan")) * 1e3
        print(
            f"{name:8s} {record.status.value:10s} {record.duration or 0.0:9.2f} {error_mm:11.3f} "
            f"{peak:8.3f} {runtime.time / wall:12.1f}"
        )


if __name__ == "__main__":
    main()
