"""The cell configuration over REST: read it, rebuild the cell with another environment or
robot while idle, refuse while a run is open, name invalid fields, restore it at restart."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from controlcore.robots.profile import load_profile
from tests.data_client import API, RUN_DONE, data_client, wait_for


def test_the_cell_shows_robot_environment_and_effective_profile(api: TestClient) -> None:
    cell = api.get(f"{API}/cell").json()
    assert cell["config"]["robot"] == "ur5" and cell["control_rate_hz"] == 125.0
    assert cell["config"]["environment"]["plate"]["stiffness"] == 18200.0
    assert cell["profile"] == load_profile("ur5").model_dump(mode="json")  # no overrides
    assert cell["config"]["overrides"]["noise_force"] is None


@pytest.mark.parametrize(
    ("change", "loc"),
    [
        ({"robot": "kuka"}, ["body", "robot"]),
        ({"environment": {"plate": {"stiffness": -5.0}}}, ["body", "environment", "plate",
                                                           "stiffness"]),
        ({"overrides": {"command_delay_cycles": 99}}, ["body", "overrides",
                                                       "command_delay_cycles"]),
        ({"overrides": {"latency": 3}}, ["body", "overrides", "latency"]),
    ],
)  # fmt: skip
def test_an_invalid_cell_is_refused_naming_the_field(
    api: TestClient, change: dict[str, Any], loc: list[Any]
) -> None:
    response = api.put(f"{API}/cell", json={"robot": "ur5", **change})
    assert response.status_code == 422
    assert loc in [e["loc"] for e in response.json()["detail"]]


def test_the_cell_cannot_change_while_a_run_is_open(api: TestClient) -> None:
    slow = {"program": {"target": {"position": [0.3, 0.35, 0.4]}, "max_speed": 0.02}}
    run_id = api.post(f"{API}/runs", json=slow).json()["id"]
    response = api.put(f"{API}/cell", json={"robot": "ur5"})
    assert response.status_code == 409 and run_id in response.json()["detail"]
    api.post(f"{API}/runs/{run_id}/stop")
    wait_for(api, f"{API}/runs/{run_id}", RUN_DONE)


def test_the_cell_cannot_change_while_the_estop_is_engaged(api: TestClient) -> None:
    assert api.post(f"{API}/estop", json={"reason": "guard door"}).status_code == 202
    response = api.put(f"{API}/cell", json={"robot": "ur5"})
    assert response.status_code == 409 and "e-stop" in response.json()["detail"]
    assert api.post(f"{API}/estop/reset").status_code == 200


def test_a_new_environment_and_interface_take_effect_and_persist(
    api: TestClient, data_dir: Path
) -> None:
    before = api.get(f"{API}/runs").json()
    config = {"robot": "panda", "environment": {"plate": {"stiffness": 2600.0}},
              "overrides": {"command_delay_cycles": 4, "noise_force": 0.2}}  # fmt: skip
    response = api.put(f"{API}/cell", json=config)
    assert response.status_code == 200, response.text
    cell = response.json()
    assert cell["control_rate_hz"] == 1000.0 and cell["robot_name"] == "Franka Panda"
    assert cell["profile"]["command_delay_cycles"] == 4
    assert cell["profile"]["ft_sensor"]["noise_force"] == 0.2
    status = api.get(f"{API}/status").json()
    assert status["robot"] == "panda" and status["loop"]["running"]
    assert status["loop"]["period_target_ms"] == pytest.approx(1.0 / 10.0)
    run = api.post(f"{API}/runs", json={"program_name": "approach plate"}).json()
    assert run["robot"] == "panda"
    assert wait_for(api, f"{API}/runs/{run['id']}", RUN_DONE)["status"] == "succeeded"
    # the runs of the earlier cell are still there
    assert {r["id"] for r in before} <= {r["id"] for r in api.get(f"{API}/runs").json()}
    with data_client(data_dir, robot="panda") as again:
        restored = again.get(f"{API}/cell").json()
        assert restored["config"]["environment"]["plate"]["stiffness"] == 2600.0
        assert restored["profile"]["command_delay_cycles"] == 4
