"""Property-based fuzzing of the whole HTTP API from its live OpenAPI document (schemathesis):
whatever the input, no operation answers with a server error. Routes added later are covered
without touching this file, since the operations are read from the running app."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest
import schemathesis
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from schemathesis.core.result import Err
from schemathesis.schemas import APIOperation

from tests.serving import admin_client, app_settings

EXAMPLES = 12  # per operation: with ~20 operations about 250 requests, well under a minute


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with admin_client(app_settings(tmp_path_factory.mktemp("data"))) as c:
        yield c


def operations(client: TestClient) -> list[APIOperation]:
    """Every operation of the live OpenAPI document (an invalid one fails the test, naming it)."""
    schema = schemathesis.openapi.from_dict(client.get("/openapi.json").json())
    found = []
    for result in schema.get_all_operations():
        if isinstance(result, Err):
            raise AssertionError(f"invalid operation in the OpenAPI document: {result.err()}")
        found.append(result.ok())
    return found


def send(client: TestClient, case: Any) -> int:
    """Send a generated case through the in-process client (with the admin token)."""
    kwargs = case.as_transport_kwargs(base_url="http://testserver")
    headers = {k: v for k, v in kwargs.get("headers", {}).items() if k.lower() != "authorization"}
    body = {"json": kwargs["json"]} if "json" in kwargs else {}
    if "data" in kwargs:
        body = {"content": kwargs["data"]}
    if kwargs.get("cookies"):  # the API reads none; a client-level jar would outlive the case
        headers["cookie"] = "; ".join(f"{k}={v}" for k, v in kwargs["cookies"].items())
    response = client.request(
        kwargs["method"], kwargs["url"], params=kwargs.get("params"), headers=headers, **body
    )
    return response.status_code


def test_the_openapi_document_lists_the_operations(client: TestClient) -> None:
    paths = {(op.method.upper(), op.path) for op in operations(client)}
    assert ("POST", "/api/v1/runs") in paths and ("GET", "/metrics") in paths
    assert len(paths) >= 10


def fuzz(client: TestClient, operation: APIOperation) -> tuple[set[int], list[str]]:
    """Statuses seen for ``operation`` over EXAMPLES generated cases, and the server errors."""
    statuses: set[int] = set()
    errors: list[str] = []
    strategy: st.SearchStrategy[Any] = operation.as_strategy()

    @settings(
        max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
        suppress_health_check=list(HealthCheck),
    )  # fmt: skip
    @given(case=strategy)
    def check(case: Any) -> None:
        status = send(client, case)
        statuses.add(status)
        if status >= 500:
            errors.append(f"{status}: {case.as_curl_command()}")

    check()
    return statuses, errors


def test_no_operation_answers_a_server_error(client: TestClient) -> None:
    seen: dict[tuple[str, str], set[int]] = {}
    failures: list[str] = []
    for operation in operations(client):
        statuses, errors = fuzz(client, operation)
        seen[operation.method.upper(), operation.path] = statuses
        failures.extend(errors)
    assert not failures, "\n".join(failures[:10])
    # the fuzz reached the handlers, not only the validation: some inputs were accepted
    assert 201 in seen["POST", "/api/v1/tokens"] and 200 in seen["GET", "/api/v1/runs"]
