"""``taskbench sweep``: the table on stdout, the JSON file, field errors for a bad spec."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from server.cli import main

TINY = """kind: sweep
name: tiny
program: {name: press_on_plate, overrides: {press_and_hold: {seconds: 0.2}}}
grid: {robots: [ur5], stiffness: [STIFFNESS]}
"""


def test_a_sweep_prints_its_table_and_writes_report_and_cells(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "tiny.yaml"
    spec.write_text(TINY.replace("STIFFNESS", "10800"))
    out = tmp_path / "out.json"
    store = tmp_path / "store"
    code = main(["sweep", str(spec), "--workers", "1", "--json", str(out), "--store", str(store)])
    assert code == 0
    captured = capsys.readouterr()
    assert "tiny: settle_time [s], 1 cells" in captured.out
    assert "0 of 1 cells failed" in captured.out
    assert "1 cells in" in captured.err  # the timing line goes with the progress
    data = json.loads(out.read_text())
    assert data["report"]["tables"][0]["robots"] == ["ur5"]
    (cell,) = data["result"]["cells"]
    assert cell["ok"] and cell["status"] == "succeeded"
    assert [p.stem for p in store.glob("*.json")] == [data["result"]["id"]]


def test_a_bad_spec_names_the_field_and_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "bad.yaml"
    spec.write_text(TINY.replace("STIFFNESS", "-1"))
    assert main(["sweep", str(spec)]) == 2
    assert "grid.stiffness.0: Input should be greater than 0" in capsys.readouterr().err
