"""taskbench's prioritized solver against pink (weighted QP, daqp) on the same task sets.

Both run in this process on the same Pinocchio model and configurations, and both include
what one control tick needs: kinematics update, task construction, solve, joint limits.

    (a) pose:   a 6-D pose task on the tcp + a posture task
    (b) levels: a force axis (velocity-resolved, 1 row) above a pose hold (6 rows) above a
                posture task; the force axis conflicts with the hold in z. taskbench solves
                them with strict priorities, pink with weights (10 : 1 : 1e-3).

The top-priority residual is ``|Psi qd - yd|`` of the highest task for both solvers, against
the same task rate.

    python benchmarks/itasc_vs_pink.py [--configs 40] [--repeats 20] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pink
import pinocchio as pin
from pink.tasks import FrameTask, PostureTask

from controlcore.controllers import ProportionalController
from controlcore.itasc import Constraint, FrameRegistry, TaskSpaceResolver
from controlcore.itasc.features import ForceFeature, PoseFeature
from controlcore.robots import TCP_FRAME, RobotKinematics, load_description, load_profile
from controlcore.sim import Measurement

DT = 0.01  # [s] horizon of one step for both solvers
PUSH_GAIN = 0.002  # [m/s per N]
PUSH_FORCE = -10.0  # [N] along world z: press down


class Setup:
    def __init__(self, robot: str, configs: int, seed: int) -> None:
        profile = load_profile(robot)
        self.kin = RobotKinematics(load_description(profile), profile)
        self.home = np.asarray(profile.home)
        rng = np.random.default_rng(seed)
        self.qs = [self.home + rng.normal(0.0, 0.3, size=self.kin.nq) for _ in range(configs)]
        self.qs = [np.clip(q, self.kin.lower + 0.1, self.kin.upper - 0.1) for q in self.qs]
        self.targets = []
        for q in self.qs:  # a target one step of a random twist away
            pose = self.kin.forward(q, TCP_FRAME)
            twist = np.concatenate([rng.normal(0, 0.1, 3), rng.normal(0, 0.3, 3)]) * DT
            local = pin.Motion(pose.rotation.T @ twist[:3], pose.rotation.T @ twist[3:])
            self.targets.append(pose * pin.exp6(local))
        self.velocity_limits = np.asarray(self.kin.model.velocityLimit)
        zeros = np.zeros(self.kin.nv)  # what the robot reports: at rest, no contact
        self.measurements = [Measurement(0.0, q, zeros, np.zeros(6)) for q in self.qs]


def world_twist(kin: RobotKinematics, qd: np.ndarray) -> np.ndarray:
    return kin.jacobian(TCP_FRAME) @ qd


def taskbench_solvers(s: Setup) -> dict[str, Callable[[int], tuple[np.ndarray, float]]]:
    kin = s.kin
    frames = FrameRegistry()
    world = frames.resolve("world", TCP_FRAME)
    resolver = TaskSpaceResolver(  # joint limits as in pink: not crossed within one step
        kin, s.velocity_limits, TCP_FRAME, 10.0, limit_margin=0.0, limit_horizon=DT,
        posture=s.home, posture_gain=1.0,
    )  # fmt: skip
    gain = ProportionalController(1.0 / DT)
    pose_feature = PoseFeature(TCP_FRAME, world)
    pose_task = Constraint("pose", pose_feature, gain)
    push = Constraint(
        "force axis", ForceFeature(TCP_FRAME, world, ("fz",)), ProportionalController(PUSH_GAIN),
        reference=PUSH_FORCE,
    )  # fmt: skip
    hold_feature = PoseFeature(TCP_FRAME, world)
    hold = Constraint("hold", hold_feature, gain, priority=1)

    def pose(i: int) -> tuple[np.ndarray, float]:
        q = s.qs[i]
        kin.update(q)
        target = s.targets[i]
        pose_task.set_reference(np.concatenate([target.translation, np.zeros(3)]))
        pose_feature.set_target(target.rotation)
        result = resolver.resolve_constraints([pose_task], s.measurements[i], DT)
        return result.qd, result.report.top_residual

    def levels(i: int) -> tuple[np.ndarray, float]:
        q = s.qs[i]
        kin.update(q)
        p, r = kin.placement(TCP_FRAME)
        hold.set_reference(np.concatenate([p, np.zeros(3)]))
        hold_feature.set_target(r)
        constraints = [push, hold]
        result = resolver.resolve_constraints(constraints, s.measurements[i], DT)
        return result.qd, result.report.top_residual

    return {"pose": pose, "levels": levels}


def pink_solvers(s: Setup) -> dict[str, Callable[[int], tuple[np.ndarray, float]]]:
    model = s.kin.model
    configuration = pink.Configuration(model, model.createData(), s.home)
    frame = FrameTask(TCP_FRAME, position_cost=1.0, orientation_cost=1.0)
    posture = PostureTask(cost=1e-3)
    posture.set_target(s.home)
    axis = FrameTask(TCP_FRAME, position_cost=10.0, orientation_cost=10.0)
    hold = FrameTask(TCP_FRAME, position_cost=1.0, orientation_cost=1.0)

    def pose(i: int) -> tuple[np.ndarray, float]:
        configuration.update(s.qs[i])
        frame.set_target(s.targets[i])
        v = pink.solve_ik(configuration, [frame, posture], DT, solver="daqp")
        return v, float("nan")

    def levels(i: int) -> tuple[np.ndarray, float]:
        configuration.update(s.qs[i])
        current = configuration.get_transform_frame_to_world(TCP_FRAME)
        step = np.array([0.0, 0.0, PUSH_GAIN * PUSH_FORCE * DT])
        axis.set_target(pin.SE3(current.rotation, current.translation + step))
        hold.set_target(current)
        v = pink.solve_ik(configuration, [axis, hold, posture], DT, solver="daqp")
        return v, float("nan")

    return {"pose": pose, "levels": levels}


def top_residual(s: Setup, case: str, i: int, qd: np.ndarray) -> float:
    """|Psi qd - yd| of the highest-priority task, the same definition for both solvers."""
    s.kin.update(s.qs[i])
    twist = world_twist(s.kin, qd)
    if case == "levels":
        return abs(twist[2] - PUSH_GAIN * PUSH_FORCE)
    pose = s.kin.pose(TCP_FRAME)
    target = s.targets[i]
    wanted = np.concatenate(
        [
            (target.translation - pose.translation) / DT,
            pin.log3(target.rotation @ pose.rotation.T) / DT,
        ]
    )
    return float(np.linalg.norm(twist - wanted))


def time_solver(solve: Callable[[int], tuple[np.ndarray, float]], n: int, repeats: int) -> float:
    """Median time of one solve [us]."""
    samples = []
    for _ in range(repeats):
        for i in range(n):
            t0 = time.perf_counter()
            solve(i)
            samples.append(time.perf_counter() - t0)
    return float(np.median(samples) * 1e6)


def run(configs: int, repeats: int, seed: int) -> list[dict[str, object]]:
    rows: list[dict[str, object]] = []
    for robot in ("ur5", "panda"):
        s = Setup(robot, configs, seed)
        ours, theirs = taskbench_solvers(s), pink_solvers(s)
        for case in ("pose", "levels"):
            for solve in (ours[case], theirs[case]):  # warm up both
                solve(0)
            pink_us = time_solver(theirs[case], configs, repeats)
            taskbench_us = time_solver(ours[case], configs, repeats)
            ours_res = max(top_residual(s, case, i, ours[case](i)[0]) for i in range(configs))
            pink_res = max(top_residual(s, case, i, theirs[case](i)[0]) for i in range(configs))
            rows.append(
                {
                    "robot": robot,
                    "case": case,
                    "taskbench_us": taskbench_us,
                    "pink_us": pink_us,
                    "ratio": taskbench_us / pink_us,
                    "taskbench_top_residual": ours_res,
                    "pink_top_residual": pink_res,
                }
            )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configs", type=int, default=40, help="random configurations")
    parser.add_argument("--repeats", type=int, default=20, help="timed passes over them")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", type=Path, help="write the results to this file")
    args = parser.parse_args()
    rows = run(args.configs, args.repeats, args.seed)
    head = (
        "robot",
        "case",
        "taskbench [us]",
        "pink [us]",
        "ratio",
        "top res. ours",
        "top res. pink",
    )
    widths = (-6, -7, 15, 10, 6, 14, 14)  # negative: left-aligned
    print(
        " ".join(f"{h:{'<' if w < 0 else '>'}{abs(w)}}" for h, w in zip(head, widths, strict=True))
    )
    for r in rows:
        print(
            f"{r['robot']!s:6s} {r['case']!s:7s} {r['taskbench_us']:15.1f} {r['pink_us']:10.1f} "
            f"{r['ratio']:6.2f} {r['taskbench_top_residual']:14.2e} {r['pink_top_residual']:14.2e}"
        )
    if args.json:
        args.json.write_text(json.dumps({"cases": rows}, indent=2))


if __name__ == "__main__":
    main()
