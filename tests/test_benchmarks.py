"""The benchmarks run and report what they claim (timings are printed, never asserted)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(script: str, *args: str, tmp: Path) -> dict[str, object]:
    out = tmp / "result.json"
    subprocess.run(
        [sys.executable, f"benchmarks/{script}", *args, "--json", str(out)],
        cwd=ROOT, check=True, capture_output=True, text=True,
    )  # fmt: skip
    result: dict[str, object] = json.loads(out.read_text())
    return result


def test_itasc_vs_pink_writes_every_case_and_meets_the_top_priority_exactly(tmp_path: Path) -> None:
    result = run("itasc_vs_pink.py", "--configs", "3", "--repeats", "1", tmp=tmp_path)
    cases = result["cases"]
    assert isinstance(cases, list)
    assert {(c["robot"], c["case"]) for c in cases} == {
        (r, k) for r in ("ur5", "panda") for k in ("pose", "levels")
    }
    for c in cases:
        assert set(c) == {"robot", "case", "taskbench_us", "pink_us", "ratio",
                          "taskbench_top_residual", "pink_top_residual"}  # fmt: skip
        assert c["taskbench_top_residual"] < 1e-9
    levels = [c for c in cases if c["case"] == "levels"]
    assert all(c["pink_top_residual"] > 1e-6 for c in levels)  # weights cannot be strict


def test_sim_speed_writes_every_robot(tmp_path: Path) -> None:
    result = run("sim_speed.py", "--seconds", "0.5", tmp=tmp_path)
    assert set(result) == {"realtime_factor", "tick_us_p99"}
    for key in ("realtime_factor", "tick_us_p99"):
        values = result[key]
        assert isinstance(values, dict) and set(values) == {"ur5", "panda", "xarm7"}
        assert all(v > 0 for v in values.values())


def test_force_transfer_reports_every_cell_in_its_format(tmp_path: Path) -> None:
    result = run("force_transfer.py", "--robots", "ur5", "--seconds", "3", tmp=tmp_path)
    rows = result["rows"]
    assert isinstance(rows, list) and len(rows) == 2 * 5  # 2 controllers x 5 plates
    for row in rows:
        assert {"robot", "stiffness", "controller", "settle_s", "overshoot_n", "contact_lost",
                "band_violations"} <= set(row)  # fmt: skip
    ppc = [r for r in rows if r["controller"] == "ppc"]
    assert not any(r["contact_lost"] for r in ppc)
    assert all(r["overshoot_n"] <= 3.0 for r in ppc)  # never more than D above the target
    summary = result["summary"]
    assert isinstance(summary, dict) and set(summary) == {"ppc", "impedance"}


def test_iekf_identify_reports_the_reference_case_and_every_robot(tmp_path: Path) -> None:
    result = run("iekf_identify.py", "--minutes", "1", "--robots", "ur5", tmp=tmp_path)
    assert isinstance(result["realtime_factor"], float) and result["realtime_factor"] > 0
    cases = result["cases"]
    assert isinstance(cases, list) and [c["robot"] for c in cases] == ["ur5"]
    [case] = cases
    assert {"robot", "converged_after_s", "model_error", "adapt_steps", "overlay"} <= set(case)
    assert case["model_error"] < 0.001  # it converged, below the threshold it reports
    overlay = case["overlay"]
    assert len(overlay["t"]) == len(overlay["measured"]) == len(overlay["model"]) > 100


def test_sweep_speed_reports_each_worker_count_with_the_same_metrics(tmp_path: Path) -> None:
    spec = tmp_path / "tiny.yaml"
    spec.write_text(
        "kind: sweep\nname: tiny\nprogram: {name: press_on_plate, overrides: "
        "{press_and_hold: {seconds: 0.2}}}\ngrid: {robots: [ur5], stiffness: [10800, 54600]}\n"
    )
    result = run("sweep_speed.py", "--spec", str(spec), "--workers", "1", "2", tmp=tmp_path)
    runs = result["runs"]
    assert isinstance(runs, list) and [(r["backend"], r["workers"]) for r in runs] == [
        ("local", 1), ("local", 2)
    ]  # fmt: skip
    assert all(r["same_metrics"] and r["failed"] == 0 for r in runs)
    assert all(r["sim_per_wall"]["ur5"] > 0.0 for r in runs)
