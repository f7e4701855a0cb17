"""The synthesized ARF against the robot's native trapezoidal profile: a 0.3 m step along z.

For each robot profile in the MuJoCo cell: identify the z velocity response from the
excitation program (an identification job, until the model error is below 2 % of the speed),
synthesize the ARF from that model (u_max = 0.2 m/s, X0 = [0.35 m, 0.2 m/s, 10 m/s^2,
100 m/s^3], rho = 150, theta_max = 300), then move the tool 0.3 m up with the ARF and with the
trapezoid (v_max 0.2 m/s, a_max 2 m/s^2), both along the straight line by the move-to skill.
Settle time: from the start of the move until the position stays within 2 % of the step;
overshoot beyond the target, in % of the step; the time-optimal bound: distance / u_max plus
the identified mean lag of the velocity response (at constant speed the tool trails its
command by u_max times that lag).

    python benchmarks/arf_step.py [--robots ur5,panda,xarm7] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

from controlcore.identification.job import IdentificationJob, IdentificationSpec
from controlcore.identification.modal import ModalModel
from controlcore.robots import available_profiles
from controlcore.runtime import RunStatus, Runtime
from controlcore.skills.document import ProgramDocument
from controlcore.synthesis.simulation import StepResponse
from controlcore.synthesis.synthesize import synthesize

STEP, U_MAX, A_MAX = 0.3, 0.2, 2.0
X0, RHO, THETA_MAX = (0.35, 0.2, 10.0, 100.0), 150.0, 300.0
LOW, HIGH = [0.40, 0.0, 0.15], [0.40, 0.0, 0.45]
EXCITE = {"name": "excite_z", "kind": "concurrency", "children": [
    {"skill": "excite", "priority": 0, "values": {"axis": "z", "speed": 0.05}},
    {"skill": "hold_pose", "priority": 1}],
    "monitors": [{"kind": "model_error_below", "event": "model_ok", "model": "z",
                  "threshold": 0.001},
                 {"kind": "duration", "event": "too_long", "seconds": 300.0}],
    "ends_on": ["model_ok"], "fails_on": ["too_long"]}  # fmt: skip


def mean_lag(model: ModalModel) -> float:
    """First moment of the velocity impulse response over its static gain [s]."""
    a, b, c = model.matrices()
    return float(c @ np.linalg.solve(a, np.linalg.solve(a, b))) / model.dc_gain()


def move(position: list[float], controller: str) -> ProgramDocument:
    values = {"position": position, "controller": controller, "arf": "z", "max_speed": U_MAX,
              "acceleration": A_MAX, "tolerance": 0.0005}  # fmt: skip
    return ProgramDocument.model_validate(
        {"name": "step", "root": {"skill": "move_to", "values": values}, "timeout": 30.0}
    )


def step_response(runtime: Runtime, controller: str) -> dict[str, float]:
    start = runtime.run_until_finished(runtime.submit(move(LOW, "proportional")).id, 20.0)
    assert start.status is RunStatus.SUCCEEDED, start.reason
    count = runtime.telemetry.count
    record = runtime.run_until_finished(runtime.submit(move(HIGH, controller)).id, 30.0)
    rows, _ = runtime.telemetry.since(count)
    response = StepResponse(rows["t"] - rows["t"][0], rows["tcp_position"][:, 2],
                            rows["twist_cmd"][:, 2], HIGH[2], LOW[2])  # fmt: skip
    settle = response.settle_time()  # infinity if it never settles: no value (nan) here
    settled = record.status is RunStatus.SUCCEEDED and math.isfinite(settle)
    return {"settle_s": settle if settled else math.nan,
            "overshoot_pct": response.overshoot() * 100.0}  # fmt: skip


def robot_row(robot: str) -> dict[str, Any]:
    runtime = Runtime(robot, telemetry_capacity=1 << 16)
    runtime.watch("excite_z")
    job = IdentificationJob(IdentificationSpec(model="z", window=1.0), runtime.dt)
    doc = {"name": "identify", "skills": [EXCITE], "root": {"skill": "excite_z"}, "timeout": 400}
    run_id = runtime.submit(ProgramDocument.model_validate(doc)).id
    while not runtime.run(run_id).status.final:
        for _ in range(max(1, round(0.1 / runtime.dt))):
            runtime.step()
        job.poll(runtime)
    identified = runtime.run(run_id)
    model = job.result_model()
    started = time.perf_counter()
    result = synthesize(model, U_MAX, X0, RHO, THETA_MAX, runtime.profile.control_rate_hz)
    synthesis_s = time.perf_counter() - started
    runtime.board.publish_controller("z", result.to_dict())
    arf = step_response(runtime, "arf")
    trapezoid = step_response(runtime, "trapezoid")
    lag = mean_lag(model)
    return {
        "robot": robot, "identified_in_s": identified.duration, "synthesis_s": synthesis_s,
        "delta": result.delta, "lag_s": lag, "bound_s": STEP / U_MAX + lag,
        "arf_settle_s": arf["settle_s"], "arf_overshoot_pct": arf["overshoot_pct"],
        "trapezoid_settle_s": trapezoid["settle_s"],
        "trapezoid_overshoot_pct": trapezoid["overshoot_pct"],
    }  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--robots", default=",".join(available_profiles()))
    parser.add_argument("--json", type=Path, help="write the results here")
    args = parser.parse_args()
    rows = [robot_row(r) for r in args.robots.split(",")]
    print(f"0.3 m step along z, u_max {U_MAX} m/s; trapezoid v_max {U_MAX} m/s, a_max {A_MAX}")
    print(f"{'robot':8} {'bound [s]':>9} {'ARF [s]':>8} {'x bound':>8} {'overshoot':>10} "
          f"{'trapezoid [s]':>14} {'overshoot':>10} {'synthesis [s]':>14} "
          f"{'delta':>6}")  # fmt: skip
    for r in rows:
        print(f"{r['robot']:8} {r['bound_s']:9.3f} {r['arf_settle_s']:8.3f} "
              f"{r['arf_settle_s'] / r['bound_s']:8.2f} {r['arf_overshoot_pct']:9.2f}% "
              f"{r['trapezoid_settle_s']:14.3f} {r['trapezoid_overshoot_pct']:9.2f}% "
              f"{r['synthesis_s']:14.2f} {r['delta']:6.1f}")  # fmt: skip
    median = statistics.median(r["synthesis_s"] for r in rows)
    print(f"synthesis wall time, median: {median:.2f} s")
    if args.json:
        keys = ("robot", "arf_settle_s", "trapezoid_settle_s", "bound_s", "arf_overshoot_pct")
        out = {"synthesis_s_median": median, "rows": [{k: r[k] for k in keys} for r in rows],
               "details": rows}  # fmt: skip
        args.json.write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
