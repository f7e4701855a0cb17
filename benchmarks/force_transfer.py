"""One force controller on robots of different dynamics and surfaces of different stiffness.

For each robot and plate stiffness: approach the plate at constant speed until 2 N, then
regulate 45 N for a fixed time, once with PPC (one parameter set for every cell) and once with
the impedance baseline (tuned once, on the UR5 and the 18,200 N/m plate). The force is the
plate spring's (its deflection times its stiffness), so it is what the part feels. Settle
time: from the contact until the error enters +-D and stays there.

    python benchmarks/force_transfer.py [--seconds 25] [--json PATH]
    python benchmarks/force_transfer.py --sweep [--seconds 10]   # delay, noise, rate
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path
from typing import Any

from controlcore.robots import RobotProfile, available_profiles, load_profile
from controlcore.runtime import RunStatus, Runtime
from controlcore.sim.scene import CellSpec, PlateSpec
from controlcore.skills.document import ProgramDocument
from controlcore.sweep.metrics import BandTracker

STIFFNESSES = (260.0, 10800.0, 18200.0, 25584.0, 54600.0)  # [N/m] the dissertation's plates
TARGET = 45.0  # [N]
BAND = 3.0  # D [N]
CONTACT = 2.0  # [N] contact detection
APPROACH_SPEED = 0.01  # [m/s]
PLATE_TOP = 0.25  # [m] high enough that the softest plate can give 17 cm
IMPEDANCE_COMPLIANCE = 2e-5  # [m/N] tuned once on ur5 + 18,200 N/m (0.46 s there)


def program(controller: str, seconds: float) -> ProgramDocument:
    values: dict[str, Any] = {"axis": "-z", "force": TARGET, "controller": controller,
                              "band": BAND, "max_speed": 0.2}  # fmt: skip
    if controller == "impedance":
        values["compliance"] = IMPEDANCE_COMPLIANCE
    press = {
        "name": "press",
        "kind": "concurrency",
        "children": [{"skill": "push", "values": values}, {"skill": "hold_pose", "priority": 1}],
        "monitors": [{"kind": "duration", "event": "t", "seconds": seconds}],
        "ends_on": ["t"],
    }
    job = {"name": "job", "kind": "sequence", "children": [
        {"skill": "move_to", "values": {"position": [0.45, 0.0, PLATE_TOP + 0.02]}},
        {"skill": "move_into_contact", "values": {"direction": "-z", "speed": APPROACH_SPEED,
                                                  "contact_force": CONTACT}},
        {"skill": "press"}]}  # fmt: skip
    return ProgramDocument.model_validate(
        {"name": f"press {controller}", "skills": [press, job], "root": {"skill": "job"}}
    )


def measure(robot: str | RobotProfile, stiffness: float, controller: str,
            seconds: float) -> dict[str, Any]:  # fmt: skip
    profile = load_profile(robot) if isinstance(robot, str) else robot
    cell = CellSpec(plate=PlateSpec(stiffness=stiffness, top_height=PLATE_TOP))
    history = int(profile.control_rate_hz * (seconds + 30.0))  # keep every sample
    runtime = Runtime(profile, cell, telemetry_capacity=history)
    robot = profile.name
    record = runtime.run_until_finished(runtime.submit(program(controller, seconds)).id, 60.0)
    rows, _ = runtime.telemetry.since(0)
    out: dict[str, Any] = {"robot": robot, "stiffness": stiffness, "controller": controller}
    if record.status is not RunStatus.SUCCEEDED:
        return {**out, "settle_s": None, "overshoot_n": None, "contact_lost": None,
                "band_violations": None, "failure": record.reason}  # fmt: skip
    contact = next(e["t"] for e in record.events if e["event"] == "contact") + record.started_at
    after = rows["t"] >= contact
    t = rows["t"][after] - contact
    force = rows["plate_deflection"][after] * stiffness
    band = BandTracker(TARGET, BAND)
    for ti, fi in zip(t.tolist(), force.tolist(), strict=True):
        band.update(ti, fi)
    m = band.metrics()
    return {
        **out,
        "settle_s": m.settle_time,
        "overshoot_n": m.overshoot,
        "contact_lost": bool((force[t > 0.05] <= 0.0).any()),
        "band_violations": m.violations,  # re-exits of the band
    }


def table(rows: list[dict[str, Any]], controller: str, robots: list[str]) -> str:
    header = f"{'robot':8s}" + "".join(f"{k:>10.0f}" for k in STIFFNESSES)
    lines = [
        f"{controller}: settle time [s] (- = not settled)",
        header + f"{'mean':>8s}{'std':>7s}",
    ]
    by = {
        (r["robot"], r["stiffness"]): r["settle_s"] for r in rows if r["controller"] == controller
    }
    for robot in robots:
        values = [by[(robot, k)] for k in STIFFNESSES]
        ok = [v for v in values if v is not None]
        cells = "".join(f"{v:10.2f}" if v is not None else f"{'-':>10s}" for v in values)
        stats = f"{statistics.mean(ok):8.2f}{statistics.pstdev(ok):7.2f}" if ok else ""
        lines.append(f"{robot:8s}{cells}{stats}")
    means, stds = [], []
    for k in STIFFNESSES:
        ok = [by[(robot, k)] for robot in robots if by[(robot, k)] is not None]
        means.append(f"{statistics.mean(ok):10.2f}" if ok else f"{'-':>10s}")
        stds.append(f"{statistics.pstdev(ok):10.2f}" if ok else f"{'-':>10s}")
    lines.append(f"{'mean':8s}" + "".join(means))
    lines.append(f"{'std':8s}" + "".join(stds))
    return "\n".join(lines)


def summary(rows: list[dict[str, Any]], controller: str) -> dict[str, float | None]:
    settle = [r["settle_s"] for r in rows if r["controller"] == controller]
    ok = [s for s in settle if s is not None]
    return {
        "mean_s": statistics.mean(ok) if ok else None,
        "std_s": statistics.pstdev(ok) if ok else None,
        "unsettled": float(len(settle) - len(ok)),
    }


def sweep(seconds: float) -> list[dict[str, Any]]:
    """SPEC section 5's scenario (UR5, 5000 N/m) over input delay, force noise and rate."""
    base = load_profile("ur5")
    rows = []
    for rate in (125.0, 250.0):
        for delay_ms in (0.0, 33.0, 66.0, 99.0, 132.0):
            for variance in (0.0, 0.5, 2.0, 5.0):  # [N^2]
                cycles = round(delay_ms / 1000.0 * rate)
                sensor = base.ft_sensor.model_copy(update={"noise_force": variance**0.5})
                profile = base.model_copy(update={"control_rate_hz": rate,
                                                  "command_delay_cycles": cycles,
                                                  "ft_sensor": sensor})  # fmt: skip
                r = measure(profile, 5000.0, "ppc", seconds)
                rows.append({**r, "rate_hz": rate, "delay_ms": delay_ms, "noise_var": variance})
    return rows


def print_sweep(rows: list[dict[str, Any]]) -> None:
    print("PPC robustness, UR5 kinematics, 5000 N/m: settle time [s] (- = not settled)")
    for rate in (125.0, 250.0):
        print(f"{rate:.0f} Hz      noise variance [N^2]:  0      0.5      2      5")
        for delay in (0.0, 33.0, 66.0, 99.0, 132.0):
            cells = [r for r in rows if r["rate_hz"] == rate and r["delay_ms"] == delay]
            text = "".join(f"{r['settle_s']:8.2f}" if r["settle_s"] is not None else f"{'-':>8s}"
                           for r in cells)  # fmt: skip
            print(f"  input delay {delay:5.0f} ms       {text}")
    lost = sum(bool(r["contact_lost"]) for r in rows)
    print(
        f"  contact lost in {lost} of {len(rows)} cells, overshoot max "
        f"{max((r['overshoot_n'] or 0.0) for r in rows):.1f} N"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=25.0, help="regulation time per cell")
    parser.add_argument("--robots", nargs="*", default=available_profiles())
    parser.add_argument("--json", type=Path)
    parser.add_argument("--sweep", action="store_true", help="the robustness sweep instead")
    args = parser.parse_args()
    if args.sweep:
        rows = sweep(args.seconds)
        print_sweep(rows)
        if args.json:
            args.json.write_text(json.dumps({"sweep": rows}, indent=2))
        return
    rows = [measure(robot, k, c, args.seconds) for c in ("ppc", "impedance")
            for robot in args.robots for k in STIFFNESSES]  # fmt: skip
    for controller in ("ppc", "impedance"):
        print(table(rows, controller, args.robots))
        worst = [r for r in rows if r["controller"] == controller]
        print(f"  overshoot max {max((r['overshoot_n'] or 0.0) for r in worst):.1f} N, "
              f"contact lost in {sum(bool(r['contact_lost']) for r in worst)} cells, "
              f"band re-exits {sum(r['band_violations'] or 0 for r in worst)}\n")  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(
            {"rows": rows, "summary": {c: summary(rows, c) for c in ("ppc", "impedance")}},
            indent=2))  # fmt: skip


if __name__ == "__main__":
    main()
