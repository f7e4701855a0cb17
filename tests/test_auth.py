"""Access control: every route of the app, whoever added it, is covered by the one policy."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.routing import APIRoute, APIWebSocketRoute, iter_route_contexts
from fastapi.testclient import TestClient

from server.app import create_app, open_tokens
from server.auth import POLICY, PROTECTED, required_role
from server.tokens import Role, TokenStore
from tests.serving import ADMIN, admin_client, app_settings, bearer, refusal

MUTATING = {"POST", "PUT", "PATCH", "DELETE"}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with admin_client(app_settings(tmp_path_factory.mktemp("data"))) as c:
        yield c


@pytest.fixture(scope="module")
def tokens(client: TestClient) -> dict[Role, str]:
    """A token of every role."""
    store: TokenStore = client.app.state.tokens  # type: ignore[attr-defined]
    return {role: store.create(f"matrix-{role.value}", role)[1] for role in Role}


def concrete(path: str) -> str:
    """A request path for a route template: every parameter becomes ``x``."""
    return re.sub(r"\{[^}]+\}", "x", path)


def api_routes(client: TestClient) -> list[tuple[str, str]]:
    """(method, path template) of every HTTP route the policy applies to."""
    routes: list[tuple[str, str]] = []
    for context in iter_route_contexts(client.app.routes):  # type: ignore[attr-defined]
        path = context.path or ""
        if isinstance(context.original_route, APIRoute) and path.startswith(PROTECTED):
            routes.extend((method, path) for method in sorted(context.methods or ()))
    return routes


def websocket_routes(client: TestClient) -> list[str]:
    contexts = iter_route_contexts(client.app.routes)  # type: ignore[attr-defined]
    return [c.path or "" for c in contexts if isinstance(c.original_route, APIWebSocketRoute)]


def test_the_matrix_sees_every_kind_of_route(client: TestClient) -> None:
    routes = api_routes(client)
    assert ("POST", "/api/v1/runs") in routes and ("DELETE", "/api/v1/tokens/{name}") in routes
    assert ("GET", "/metrics") in routes
    assert sum(m in MUTATING for m, _ in routes) >= 4


def test_every_mutating_route_refuses_anonymous_and_viewer(
    client: TestClient, tokens: dict[Role, str]
) -> None:
    for method, template in api_routes(client):
        if method not in MUTATING:
            continue
        path = concrete(template)
        anonymous = client.request(method, path, headers={"Authorization": ""})
        assert anonymous.status_code == 401, (method, template, anonymous.text)
        assert anonymous.headers["www-authenticate"] == "Bearer"
        viewer = client.request(method, path, headers=bearer(tokens[Role.VIEWER]))
        assert viewer.status_code == 403, (method, template, viewer.text)
        needed = required_role(method, template.removeprefix("/api/v1"))
        assert needed is not None and repr(needed.value) in viewer.json()["detail"]


def test_every_route_admits_its_role_and_refuses_the_one_below(
    client: TestClient, tokens: dict[Role, str]
) -> None:
    for method, template in api_routes(client):
        relative = template.removeprefix("/api/v1")
        needed = required_role(method, relative)
        path = concrete(template)
        if needed is None:  # open: no token needed
            assert client.request(method, path, headers={"Authorization": ""}).status_code < 400
            continue
        admitted = client.request(method, path, headers=bearer(tokens[needed]))
        assert admitted.status_code not in (401, 403), (method, template, admitted.text)
        if needed is not Role.VIEWER:
            below = list(Role)[needed.rank - 1]
            refused = client.request(method, path, headers=bearer(tokens[below]))
            assert refused.status_code == 403, (method, template, below)
        else:
            assert client.request(method, path, headers={"Authorization": ""}).status_code == 401


def test_reads_need_a_viewer_token_but_health_is_open(
    client: TestClient, tokens: dict[Role, str]
) -> None:
    assert client.get("/api/v1/health", headers={"Authorization": ""}).status_code == 200
    assert client.get("/api/v1/status", headers={"Authorization": ""}).status_code == 401
    assert client.get("/api/v1/status", headers=bearer("not-a-token")).status_code == 401
    assert client.get("/api/v1/status", headers=bearer(tokens[Role.VIEWER])).status_code == 200
    assert client.get("/api/v1/tokens", headers=bearer(tokens[Role.ENGINEER])).status_code == 403
    assert client.get("/", headers={"Authorization": ""}).status_code == 200  # the page itself


def test_the_policy_table_has_the_documented_rules() -> None:
    assert required_role("GET", "/programs/x") is Role.VIEWER
    assert required_role("POST", "/runs") is Role.OPERATOR
    assert required_role("POST", "/runs/r1/stop") is Role.OPERATOR
    assert required_role("POST", "/jobs") is Role.OPERATOR
    assert required_role("POST", "/estop") is Role.OPERATOR
    assert required_role("PUT", "/programs/p") is Role.ENGINEER
    assert required_role("DELETE", "/skills/s") is Role.ENGINEER
    assert required_role("POST", "/syntheses") is Role.ENGINEER
    assert required_role("GET", "/tokens") is Role.ADMIN
    assert required_role("POST", "/runsx") is Role.ENGINEER  # prefixes match whole segments
    assert required_role("PATCH", "/something/new") is Role.ENGINEER  # default for mutations
    assert required_role("GET", "/health") is None
    assert required_role("POST", "/health") is Role.ENGINEER
    assert all(rule.prefix.startswith("/") for rule in POLICY)


def test_websockets_are_refused_without_a_valid_token(
    client: TestClient, tokens: dict[Role, str]
) -> None:
    ws_routes = websocket_routes(client)
    assert "/api/v1/stream" in ws_routes
    for path in ws_routes:
        for headers in ({"Authorization": ""}, bearer("wrong")):
            assert refusal(client, path, headers).code == 1008
    viewer = tokens[Role.VIEWER]
    with client.websocket_connect(
        f"/api/v1/stream?token={viewer}", headers={"Authorization": ""}
    ) as ws:
        assert ws.receive_json()["sent_at"] > 0
    with client.websocket_connect(
        "/api/v1/stream", headers={"Authorization": ""}, subprotocols=["bearer", viewer]
    ) as ws:
        assert ws.accepted_subprotocol == "bearer"
        assert ws.receive_json()["sent_at"] > 0


def test_a_websocket_from_a_foreign_page_is_refused(
    client: TestClient, tokens: dict[Role, str]
) -> None:
    assert refusal(client, "/api/v1/stream", {"origin": "http://evil.example"}).code == 1008


def test_token_lifecycle_over_the_api(client: TestClient) -> None:
    created = client.post("/api/v1/tokens", json={"name": "mes-line-3", "role": "operator"})
    assert created.status_code == 201
    secret = created.json()["token"]
    assert created.json()["role"] == "operator" and len(secret) >= 40
    listed = {t["name"]: t for t in client.get("/api/v1/tokens").json()}
    assert listed["mes-line-3"]["last_used"] is None and "token" not in listed["mes-line-3"]
    body = {"program": {"target": {"position": [0.45, 0.1, 0.25], "rpy": [3.14159, 0, 0]}}}
    assert client.post("/api/v1/runs", json=body, headers=bearer(secret)).status_code == 201
    assert client.get("/api/v1/tokens", headers=bearer(secret)).status_code == 403
    listed = {t["name"]: t for t in client.get("/api/v1/tokens").json()}
    assert listed["mes-line-3"]["last_used"] is not None
    again = client.post("/api/v1/tokens", json={"name": "mes-line-3", "role": "viewer"})
    assert again.status_code == 409
    bad = client.post("/api/v1/tokens", json={"name": "no spaces", "role": "boss"})
    assert bad.status_code == 422
    assert {tuple(e["loc"]) for e in bad.json()["detail"]} == {("body", "name"), ("body", "role")}
    assert client.delete("/api/v1/tokens/mes-line-3").status_code == 204
    assert client.get("/api/v1/status", headers=bearer(secret)).status_code == 401
    assert client.delete("/api/v1/tokens/mes-line-3").status_code == 404


def test_the_last_admin_token_cannot_be_revoked(tmp_path: Path) -> None:
    store = TokenStore(tmp_path / "auth.db")
    store.create("admin", Role.ADMIN)
    with pytest.raises(Exception, match="last admin token"):
        store.revoke("admin")
    store.create("second", Role.ADMIN)
    store.revoke("admin")
    assert [t.name for t in store.list()] == ["second"]


def test_first_start_creates_an_admin_token_and_prints_a_login_address(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    settings = app_settings(tmp_path, admin_token=None, port=8123)
    store = open_tokens(settings)
    out = capsys.readouterr().out
    match = re.search(r"http://127\.0\.0\.1:8123/\?token=([A-Za-z0-9_-]+)", out)
    assert match is not None, out
    token = store.authenticate(match[1])
    assert token is not None and token.role is Role.ADMIN
    open_tokens(settings)  # not the first start any more: nothing new, nothing printed
    assert "token=" not in capsys.readouterr().out and store.count() == 1
    open_tokens(app_settings(tmp_path, admin_token="from-the-environment"))
    assert store.authenticate("from-the-environment") is not None
    assert store.authenticate(match[1]) is None  # the environment's secret replaced it


def test_tokens_are_stored_hashed(tmp_path: Path) -> None:
    store = TokenStore(tmp_path / "auth.db")
    _, secret = store.create("a", Role.VIEWER)
    assert secret.encode() not in (tmp_path / "auth.db").read_bytes()


def test_auth_can_be_switched_off_for_local_development(tmp_path: Path) -> None:
    with TestClient(create_app(app_settings(tmp_path, auth=False))) as anonymous:
        assert anonymous.get("/api/v1/status").status_code == 200
        assert anonymous.post("/api/v1/runs", json={}).status_code == 422  # past auth
    assert app_settings(tmp_path).auth is True  # the default


def test_cors_allows_only_configured_origins(tmp_path: Path) -> None:
    with admin_client(app_settings(tmp_path)) as same_origin_only:
        preflight = same_origin_only.options(
            "/api/v1/status",
            headers={"origin": "http://dash.example", "access-control-request-method": "GET"},
        )
        assert "access-control-allow-origin" not in preflight.headers
    settings = app_settings(tmp_path, allowed_origins="http://dash.example, http://b.example/")
    assert settings.allowed_origins == ["http://dash.example", "http://b.example"]
    with TestClient(create_app(settings), headers=ADMIN) as configured:
        ok = configured.get("/api/v1/status", headers={"origin": "http://dash.example"})
        assert ok.headers["access-control-allow-origin"] == "http://dash.example"
        other = configured.get("/api/v1/status", headers={"origin": "http://evil.example"})
        assert "access-control-allow-origin" not in other.headers
