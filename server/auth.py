"""Who may do what: one policy table, applied to every route by one app-wide dependency.

Routes never check roles themselves. A request to ``/api/v1`` (or ``/metrics``) needs a bearer
token whose role is at least the one the first matching rule of :data:`POLICY` names; a route
nobody listed falls under the defaults (reads: viewer, anything else: engineer), so a new
mutating route is never open by accident. WebSockets authenticate with ``?token=`` or the
``bearer`` subprotocol (browsers cannot set headers on a WebSocket) and are closed with 1008
when refused.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI, HTTPException, status
from starlette.exceptions import WebSocketException
from starlette.requests import HTTPConnection

from server.tokens import Role, TokenInfo, TokenStore

API_PREFIX = "/api/v1"
PROTECTED = (API_PREFIX, "/metrics")  # path prefixes the policy applies to
READ_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})
WS_PROTOCOL = "bearer"  # Sec-WebSocket-Protocol: bearer, <token>
WS_POLICY_VIOLATION = 1008


@dataclass(frozen=True)
class Rule:
    """``methods`` (None: any) on ``prefix`` (a path below /api/v1, matched by whole segments)
    need ``role``; None means open, no token needed."""

    methods: frozenset[str] | None
    prefix: str
    role: Role | None

    def matches(self, method: str, path: str) -> bool:
        if self.methods is not None and method not in self.methods:
            return False
        return path == self.prefix or path.startswith(self.prefix.rstrip("/") + "/")


_MUTATING = frozenset({"POST", "PUT", "PATCH", "DELETE"})
_READ = READ_METHODS | {"WEBSOCKET"}

POLICY: tuple[Rule, ...] = (
    Rule(frozenset({"GET", "HEAD"}), "/health", None),
    Rule(None, "/tokens", Role.ADMIN),
    Rule(_READ, "/", Role.VIEWER),
    *(Rule(_MUTATING, p, Role.OPERATOR) for p in ("/runs", "/jobs", "/estop")),
    *(
        Rule(_MUTATING, p, Role.ENGINEER)
        for p in ("/programs", "/skills", "/cell", "/identifications", "/syntheses", "/sweeps")
    ),
)
DEFAULT_READ = Role.VIEWER
DEFAULT_MUTATING = Role.ENGINEER


def required_role(method: str, path: str) -> Role | None:
    """The least role for ``method`` on ``path`` (relative to /api/v1); None: open."""
    for rule in POLICY:
        if rule.matches(method, path):
            return rule.role
    return DEFAULT_READ if method in _READ else DEFAULT_MUTATING


def _relative(path: str) -> str | None:
    """``path`` relative to the API prefix ("/metrics" stays), or None if unprotected."""
    if path == API_PREFIX or path.startswith(API_PREFIX + "/"):
        return path[len(API_PREFIX) :] or "/"
    if any(path == p or path.startswith(p + "/") for p in PROTECTED[1:]):
        return path
    return None


ANONYMOUS_ADMIN = TokenInfo(name="local", role=Role.ADMIN, created=0.0)  # auth switched off


def _offered_protocols(connection: HTTPConnection) -> list[str]:
    header = connection.headers.get("sec-websocket-protocol", "")
    return [p.strip() for p in header.split(",")]


def _secret(connection: HTTPConnection) -> str | None:
    """The bearer secret: the Authorization header; on a WebSocket also ``?token=`` or the
    protocol after ``bearer`` in Sec-WebSocket-Protocol."""
    scheme, _, value = connection.headers.get("authorization", "").partition(" ")
    if scheme.lower() == "bearer" and value.strip():
        return value.strip()
    if connection.scope["type"] != "websocket":
        return None
    token = connection.query_params.get("token")
    if token:
        return token
    offered = _offered_protocols(connection)
    if WS_PROTOCOL in offered:
        at = offered.index(WS_PROTOCOL)
        if at + 1 < len(offered) and offered[at + 1]:
            return offered[at + 1]
    return None


def ws_subprotocol(connection: HTTPConnection) -> str | None:
    """The subprotocol to accept: ``bearer`` when the client authenticated with it (a browser
    fails the connection unless the server answers one of the protocols it offered)."""
    return WS_PROTOCOL if WS_PROTOCOL in _offered_protocols(connection) else None


def _refuse(connection: HTTPConnection, code: int, detail: str) -> Exception:
    if connection.scope["type"] == "websocket":
        return WebSocketException(WS_POLICY_VIOLATION, detail[:120])  # close reason <= 123 bytes
    headers = {"WWW-Authenticate": "Bearer"} if code == status.HTTP_401_UNAUTHORIZED else None
    return HTTPException(code, detail, headers=headers)


def authorize(connection: HTTPConnection) -> TokenInfo | None:
    """The app-wide dependency: checks the caller's token against :data:`POLICY` and keeps
    it as ``connection.state.principal`` for the route (who started a run, ...)."""
    relative = _relative(connection.url.path)
    if relative is None:
        return None
    settings = connection.app.state.settings
    if not settings.auth:
        connection.state.principal = ANONYMOUS_ADMIN
        return ANONYMOUS_ADMIN
    is_ws = connection.scope["type"] == "websocket"
    method = "WEBSOCKET" if is_ws else connection.scope["method"]
    needed = required_role(method, relative)
    if needed is None:
        return None
    if is_ws:
        _check_origin(connection)
    secret = _secret(connection)
    if not secret:
        raise _refuse(connection, 401, f"a bearer token is required (role {needed.value})")
    store: TokenStore = connection.app.state.tokens
    token = store.authenticate(secret)
    if token is None:
        raise _refuse(connection, 401, "unknown or revoked token")
    if not token.role.allows(needed):
        raise _refuse(
            connection,
            status.HTTP_403_FORBIDDEN,
            f"{method} {connection.url.path} requires role {needed.value!r}; "
            f"token {token.name!r} has {token.role.value!r}",
        )
    connection.state.principal = token
    return token


def _check_origin(connection: HTTPConnection) -> None:
    """Browsers send Origin on a WebSocket handshake and apply no CORS to it: only the page's
    own origin and the configured ``allowed_origins`` may open one."""
    origin = connection.headers.get("origin")
    if origin is None:
        return  # not a browser
    host = connection.headers.get("host", "")
    own = {f"http://{host}", f"https://{host}"}
    if origin not in own and origin not in connection.app.state.settings.allowed_origins:
        raise _refuse(connection, 403, f"origin {origin} is not allowed")


def get_principal(connection: HTTPConnection) -> TokenInfo:
    """The caller's token, for routes that record who did something."""
    principal: TokenInfo = getattr(connection.state, "principal", ANONYMOUS_ADMIN)
    return principal


def document_security(app: FastAPI) -> None:
    """Declare the bearer scheme in the OpenAPI document: every operation needs it except the
    open ones of :data:`POLICY` (so /docs offers "Authorize" and clients see the rule)."""
    build = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is not None:
            return app.openapi_schema
        schema = build()
        schemes = schema.setdefault("components", {}).setdefault("securitySchemes", {})
        schemes["bearer"] = {"type": "http", "scheme": "bearer",
                             "description": "an API token (taskbench token create)"}  # fmt: skip
        for path, operations in schema.get("paths", {}).items():
            relative = _relative(path)
            for method, operation in operations.items():
                if relative is not None and required_role(method.upper(), relative) is not None:
                    operation["security"] = [{"bearer": []}]
        app.openapi_schema = schema
        return schema

    app.openapi = openapi  # type: ignore[method-assign]
