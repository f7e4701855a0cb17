"""How much faster than real time the unpaced cell + control loop runs, per robot.

Each robot moves its tool back and forth between two poses above the plate for a fixed span of
simulated time; the table gives simulated seconds per wall-clock second and the compute cost of
one control tick (controller, solver, physics substeps, telemetry).

    python benchmarks/sim_speed.py [--seconds 10] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from controlcore.robots import available_profiles
from controlcore.runtime import Runtime
from controlcore.skills import MoveToProgram

POSES = (
    {"position": [0.45, 0.10, 0.25], "rpy": [np.pi, 0.0, 0.0]},
    {"position": [0.40, -0.10, 0.35], "rpy": [np.pi, 0.2, 0.3]},
)


def measure(robot: str, seconds: float) -> dict[str, float]:
    runtime = Runtime(robot, telemetry_capacity=1 << 17)
    programs = [MoveToProgram.model_validate({"target": p, "max_speed": 0.5}) for p in POSES]
    start_count = runtime.telemetry.count
    sim_start = runtime.time
    wall_start = time.perf_counter()
    k = 0
    while runtime.time - sim_start < seconds:
        record = runtime.submit(programs[k % 2])
        runtime.run_until_finished(record.id, max_time=seconds - (runtime.time - sim_start))
        k += 1
    wall = time.perf_counter() - wall_start
    rows, _ = runtime.telemetry.since(start_count)
    ticks = rows["tick_us"]
    return {
        "realtime_factor": (runtime.time - sim_start) / wall,
        "tick_us_p50": float(np.percentile(ticks, 50)),
        "tick_us_p99": float(np.percentile(ticks, 99)),
        "rate_hz": runtime.profile.control_rate_hz,
        "moves": float(k),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per robot")
    parser.add_argument("--json", type=Path, help="write the results to this file")
    args = parser.parse_args()
    results = {robot: measure(robot, args.seconds) for robot in available_profiles()}
    header = ("robot", "rate [Hz]", "x real time", "tick p50 [us]", "tick p99 [us]")
    print(f"{header[0]:8s} {header[1]:>9s} {header[2]:>12s} {header[3]:>14s} {header[4]:>14s}")
    for robot, r in results.items():
        print(
            f"{robot:8s} {r['rate_hz']:9.0f} {r['realtime_factor']:12.1f} "
            f"{r['tick_us_p50']:14.1f} {r['tick_us_p99']:14.1f}"
        )
    if args.json:
        args.json.write_text(
            json.dumps(
                {
                    "realtime_factor": {k: v["realtime_factor"] for k, v in results.items()},
                    "tick_us_p99": {k: v["tick_us_p99"] for k, v in results.items()},
                },
                indent=2,
            )
        )


if __name__ == "__main__":
    main()
