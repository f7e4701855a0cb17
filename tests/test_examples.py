"""Examples and the headless command run as documented."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_move_to_example_succeeds_on_every_robot() -> None:
    out = subprocess.run(
        [sys.executable, "examples/move_to.py"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    rows = [line.split() for line in out.stdout.splitlines()[1:]]
    assert sorted(r[0] for r in rows) == ["panda", "ur5", "xarm7"]
    assert all(r[1] == "succeeded" for r in rows)
    assert all(float(r[3]) < 1.0 for r in rows)  # final error below 1 mm


def test_headless_run_of_a_library_program() -> None:
    program = ROOT / "skill_library" / "programs" / "approach_plate.yaml"
    out = subprocess.run(
        [sys.executable, "-m", "server.cli", "run", str(program), "--robot", "xarm7", "--json"],
        cwd=ROOT, capture_output=True, text=True,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    record = json.loads(out.stdout)
    assert record["status"] == "succeeded" and record["position_error_m"] < 1e-3


def headless(program: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "server.cli", "run", str(program)], cwd=ROOT, capture_output=True,
        text=True,
    )  # fmt: skip


def test_headless_run_names_a_bad_field(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("kind: move_to\ntarget: {position: [0.4, 0.0]}\n")
    out = headless(bad)
    assert out.returncode == 2
    assert "program.target.position.2" in out.stderr and "Traceback" not in out.stderr


def test_headless_run_rejects_a_binary_file(tmp_path: Path) -> None:
    garbage = tmp_path / "program.yaml"
    garbage.write_bytes(b"\xff\xfe\x00binary")
    out = headless(garbage)
    assert out.returncode == 2
    assert "cannot read" in out.stderr and "Traceback" not in out.stderr


def test_headless_run_prints_the_event_sequence_of_a_program() -> None:
    program = ROOT / "skill_library" / "programs" / "press_on_plate.yaml"
    out = headless(program)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert [line.split()[-1] for line in lines[:-1]] == ["done", "contact", "done", "held", "done",
                                                         "done"]  # fmt: skip
    assert lines[-1].startswith("succeeded after")
