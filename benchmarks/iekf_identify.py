"""Online identification: how fast, how good, how quickly it adapts.

(a) The reference scenario: the fifth-order plant (lightly damped PT2 + 33 ms delay) identified
    by a third-order model from a poor start, 10 simulated minutes at 125 Hz: compute time and
    realtime factor of the filter, time until the counted model error is below 0.01, final error.
(b) Each robot in the MuJoCo cell: the excitation program along z, the identification job fed
    from telemetry; time until the model error is below 2 % of the excitation speed, the error,
    and the free-run response of the model to the recorded input against the measurement.
(c) Then the robot's speed override drops to 50 %: velocity steps of the excitation until the
    model error is back below the threshold.

    python benchmarks/iekf_identify.py [--minutes 10] [--robots ur5,panda,xarm7] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from controlcore.identification import ConvergenceMonitor, IdentifyingEKF, IEKFSettings
from controlcore.identification import reference as ref
from controlcore.identification.job import IdentificationJob, IdentificationSpec
from controlcore.identification.modal import ModalModel
from controlcore.robots import available_profiles
from controlcore.runtime import Runtime
from controlcore.skills.document import ProgramDocument

SPEED = 0.05  # excitation speed [m/s]
THRESHOLD = 0.02 * SPEED  # model error that counts as converged [m/s]
MAX_SECONDS = 300.0  # give up after five simulated minutes
WINDOW = 1.0  # error window [s], about two excitation steps
EXCITE = {"name": "excite_z", "kind": "concurrency", "children": [
    {"skill": "excite", "priority": 0, "values": {"axis": "z", "speed": SPEED, "min_hold": 0.2,
                                                   "max_hold": 0.8}},
    {"skill": "hold_pose", "priority": 1}],
    "monitors": [{"kind": "duration", "event": "enough", "seconds": MAX_SECONDS + 60.0}],
    "ends_on": ["enough"]}  # fmt: skip


def reference_case(minutes: float) -> dict[str, Any]:
    rate = 125.0
    ekf = IdentifyingEKF(ref.START, 1.0 / rate, IEKFSettings(rho=0.5))
    monitor = ConvergenceMonitor(ekf, window=round(10 * rate))
    data = list(ref.samples(rate, minutes * 60.0))
    converged_at, last = math.nan, math.nan
    every = round(rate)  # a reading per simulated second
    started = time.perf_counter()
    for k, (t, u, y) in enumerate(data):
        monitor.add(ekf.update(u, y, t))
        if k % every == 0:
            c = monitor.evaluate(t)
            if c.informative and monitor.full:
                last = c.error
                if math.isnan(converged_at) and c.error < 0.01:
                    converged_at = t
    wall = time.perf_counter() - started
    s, w = ekf.model().pairs[0]
    s_true, w_true = ref.true_pair()
    return {"seconds": minutes * 60.0, "compute_s": wall, "realtime_factor": minutes * 60 / wall,
            "converged_after_s": converged_at, "final_error": last,
            "pair": [s, w], "true_pair": [s_true, w_true]}  # fmt: skip


def robot_case(robot: str) -> dict[str, Any]:
    runtime = Runtime(robot, telemetry_capacity=1 << 19)
    runtime.watch("excite_z")
    job = IdentificationJob(
        IdentificationSpec(model="z", window=WINDOW, evaluate_every=0.1), runtime.dt
    )
    program = {"name": "excite", "skills": [EXCITE], "timeout": MAX_SECONDS + 120.0,
               "root": {"skill": "excite_z"}}  # fmt: skip
    run_id = runtime.submit(ProgramDocument.model_validate(program)).id
    poll = max(1, round(0.1 / runtime.dt))  # ten readings per simulated second
    converged_at = slowed_at = recovered_at = math.nan
    exceeded = False
    final_error = math.nan
    identified: ModalModel | None = None
    wall = time.perf_counter()
    while not runtime.run(run_id).status.final:
        for _ in range(poll):
            runtime.step()
        reading = job.poll(runtime)
        if reading is None:
            continue
        t = reading.t
        if math.isnan(converged_at):
            if reading.signal < THRESHOLD:
                converged_at = t
                final_error = reading.signal
            elif t > MAX_SECONDS:
                break
        elif math.isnan(slowed_at):
            if t > converged_at + 10.0:  # settle a little, then slow the robot down
                final_error = reading.signal
                identified = job.result_model()
                runtime.cell.speed_scaling = 0.5
                slowed_at = t
        else:
            exceeded = exceeded or reading.signal >= THRESHOLD
            if exceeded and reading.signal < THRESHOLD:
                recovered_at = t
                break
            if t > slowed_at + 60.0:
                break
    runtime.stop(run_id)
    wall = time.perf_counter() - wall
    rows, _ = runtime.telemetry.since(0)
    watched = rows[rows["watched"]]
    u, y, t = watched["twist_cmd"][:, 2], watched["twist"][:, 2], watched["t"]
    steps = np.flatnonzero(np.abs(np.diff(u)) > 0.2 * SPEED) + 1  # excitation step changes
    adapt_steps = (
        int(np.count_nonzero((t[steps] > slowed_at) & (t[steps] <= recovered_at)))
        if exceeded and not math.isnan(recovered_at) else (0 if not exceeded else -1)
    )  # fmt: skip
    best = identified if identified is not None else job.model()
    before = t <= (slowed_at if not math.isnan(slowed_at) else t[-1])
    predicted = best.simulate(u[before], runtime.dt)
    window = slice(max(0, int(before.sum()) - round(2.0 / runtime.dt)), int(before.sum()))
    return {
        "robot": robot, "converged_after_s": converged_at,
        "model_error": final_error if not math.isnan(converged_at) else math.nan,
        "adapt_steps": adapt_steps, "wall_s": wall,
        "free_run_error": float(np.mean(np.abs(predicted - y[before]))),
        "poles": [[p.real, p.imag] for p in best.poles],
        "overlay": {"t": (t[window] - t[window][0]).tolist(), "commanded": u[window].tolist(),
                    "measured": y[window].tolist(), "model": predicted[window].tolist()},
    }  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--minutes", type=float, default=10.0, help="reference scenario length")
    parser.add_argument("--robots", default=",".join(available_profiles()))
    parser.add_argument("--json", type=Path, help="write the results here")
    args = parser.parse_args()
    refcase = reference_case(args.minutes)
    r = refcase
    print(f"(a) reference plant, {r['seconds']:.0f} s at 125 Hz: filter {r['compute_s']:.2f} s "
          f"= {refcase['realtime_factor']:.0f}x real time; error < 0.01 after "
          f"{refcase['converged_after_s']:.1f} s; final error {refcase['final_error']:.2e}; "
          f"pair {np.round(refcase['pair'], 4).tolist()} (true "
          f"{np.round(refcase['true_pair'], 4).tolist()})")  # fmt: skip
    cases = [robot_case(r) for r in args.robots.split(",")]
    print(f"\n(b, c) tool z velocity, excitation {SPEED} m/s, threshold {THRESHOLD} m/s")
    print(f"{'robot':8} {'converged [s]':>14} {'error [m/s]':>12} {'free run [m/s]':>15} "
          f"{'adapt steps':>12} {'wall [s]':>9}  poles [1/s]")  # fmt: skip
    for c in cases:
        poles = ", ".join(f"{p[0]:.1f}{p[1]:+.1f}j" for p in c["poles"] if p[1] >= 0)
        print(f"{c['robot']:8} {c['converged_after_s']:14.1f} {c['model_error']:12.2e} "
              f"{c['free_run_error']:15.2e} {c['adapt_steps']:12d} {c['wall_s']:9.1f}  "
              f"{poles}")  # fmt: skip
    if args.json:
        out = {"realtime_factor": refcase["realtime_factor"], "reference": refcase,
               "cases": cases}  # fmt: skip
        args.json.write_text(json.dumps(out, indent=1, allow_nan=True))


if __name__ == "__main__":
    main()
