"""The deployment files agree with each other and with the server's settings."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
import yaml

from server.settings import Settings

DOCKER = Path(__file__).resolve().parent.parent / "docker"


def compose() -> dict[str, Any]:
    data: dict[str, Any] = yaml.safe_load((DOCKER / "compose.yaml").read_text())
    return data


def test_compose_runs_the_image_with_a_volume_ports_token_and_health_check() -> None:
    service = compose()["services"]["taskbench"]
    assert service["build"] == {"context": "..", "dockerfile": "docker/Dockerfile"}
    env = service["environment"]
    assert env["TASKBENCH_HOST"] == "0.0.0.0" and env["TASKBENCH_DATA_DIR"] == "/data"
    assert env["TASKBENCH_ADMIN_TOKEN"] == "${TASKBENCH_ADMIN_TOKEN:-}"  # from the host's env
    assert [p.rsplit(":", 2)[1:] for p in service["ports"]] == [["8000", "8000"], ["8080", "8080"]]
    assert all(p.startswith("${TASKBENCH_PUBLISH:-127.0.0.1}:") for p in service["ports"])
    assert (
        service["volumes"] == ["taskbench-data:/data"] and "taskbench-data" in compose()["volumes"]
    )
    assert "/api/v1/health" in " ".join(service["healthcheck"]["test"])
    names = {f"TASKBENCH_{n.upper()}" for n in Settings.model_fields}
    assert set(env) <= names, set(env) - names  # every variable is a real setting


def test_the_dockerfile_is_multi_stage_non_root_with_a_health_check() -> None:
    text = (DOCKER / "Dockerfile").read_text()
    assert len(re.findall(r"^FROM ", text, re.M)) == 2 and "COPY --from=build" in text
    assert re.search(r"^USER taskbench$", text, re.M)
    assert "HEALTHCHECK" in text and "/api/v1/health" in text
    assert "TASKBENCH_HOST=0.0.0.0" in text and "TASKBENCH_DATA_DIR=/data" in text
    assert re.search(r"^EXPOSE 8000 8080$", text, re.M)


def test_an_empty_or_short_admin_token_is_handled() -> None:
    assert Settings(admin_token="").admin_token is None  # compose passes unset as ""
    with pytest.raises(ValueError, match="at least 16 characters"):
        Settings(admin_token="short")
