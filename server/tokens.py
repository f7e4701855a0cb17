"""API tokens: random bearer secrets with a role, stored hashed in a small SQLite file.

The secret is shown once, when it is created; the store keeps only its SHA-256. The file is
``auth.db`` in the data directory, apart from the application database, so the command line
(``taskbench token ...``) can manage tokens while the server runs.
"""

from __future__ import annotations

import enum
import hashlib
import re
import secrets
import sqlite3
import time
from collections.abc import Iterator
from contextlib import closing, contextmanager
from pathlib import Path

from pydantic import BaseModel, ConfigDict

from controlcore.errors import TaskbenchError, UnknownNameError

TOKEN_NAME = r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$"
ADMIN_NAME = "admin"  # the token created at first start (or given by TASKBENCH_ADMIN_TOKEN)
LAST_USED_RESOLUTION = 10.0  # last_used is written at most this often per token [s]

_SCHEMA = """
CREATE TABLE IF NOT EXISTS tokens (
    name TEXT PRIMARY KEY,
    role TEXT NOT NULL,
    hash TEXT NOT NULL UNIQUE,
    created REAL NOT NULL,
    last_used REAL
)
"""


class Role(enum.StrEnum):
    """Roles in increasing order of what they may do; each includes the ones before it."""

    VIEWER = "viewer"
    OPERATOR = "operator"
    ENGINEER = "engineer"
    ADMIN = "admin"

    @property
    def rank(self) -> int:
        return list(Role).index(self)

    def allows(self, required: Role) -> bool:
        return self.rank >= required.rank


class TokenError(TaskbenchError):
    """A token cannot be created or revoked (duplicate name, bad name, last admin)."""


class TokenInfo(BaseModel):
    """A token as listed: everything but the secret."""

    model_config = ConfigDict(frozen=True)

    name: str
    role: Role
    created: float  # wall clock [s since epoch]
    last_used: float | None = None  # wall clock [s since epoch], to LAST_USED_RESOLUTION


def new_secret() -> str:
    return secrets.token_urlsafe(32)


def _digest(secret: str) -> str:
    return hashlib.sha256(secret.encode()).hexdigest()


class TokenStore:
    """Tokens in ``path`` (SQLite). Each call opens its own connection, so the store is safe to
    use from any thread and from several processes at once."""

    def __init__(self, path: Path) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        with self._connect() as db:
            db.execute(_SCHEMA)

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        with closing(sqlite3.connect(self.path, timeout=5.0)) as db, db:
            yield db

    def create(self, name: str, role: Role, secret: str | None = None) -> tuple[TokenInfo, str]:
        """A new token ``name`` with ``role``; returns it and its secret (random unless given).
        Raises TokenError for a bad or taken name."""
        if re.fullmatch(TOKEN_NAME, name) is None:
            raise TokenError(f"token name {name!r} must match {TOKEN_NAME}")
        secret = secret if secret is not None else new_secret()
        info = TokenInfo(name=name, role=Role(role), created=time.time())
        try:
            with self._connect() as db:
                db.execute(
                    "INSERT INTO tokens (name, role, hash, created) VALUES (?, ?, ?, ?)",
                    (info.name, info.role.value, _digest(secret), info.created),
                )
        except sqlite3.IntegrityError as exc:
            taken = "name" if self._exists(name) else "secret"
            raise TokenError(f"a token with this {taken} exists already ({name!r})") from exc
        return info, secret

    def _exists(self, name: str) -> bool:
        with self._connect() as db:
            return db.execute("SELECT 1 FROM tokens WHERE name = ?", (name,)).fetchone() is not None

    def list(self) -> list[TokenInfo]:
        with self._connect() as db:
            rows = db.execute(
                "SELECT name, role, created, last_used FROM tokens ORDER BY created, name"
            ).fetchall()
        return [TokenInfo(name=n, role=Role(r), created=c, last_used=u) for n, r, c, u in rows]

    def count(self) -> int:
        with self._connect() as db:
            count: int = db.execute("SELECT COUNT(*) FROM tokens").fetchone()[0]
        return count

    def revoke(self, name: str) -> None:
        """Delete token ``name``. Raises UnknownNameError, or TokenError for the last admin
        token (nobody could manage tokens over the API any more)."""
        with self._connect() as db:
            row = db.execute("SELECT role FROM tokens WHERE name = ?", (name,)).fetchone()
            if row is None:
                known = [r[0] for r in db.execute("SELECT name FROM tokens ORDER BY name")]
                raise UnknownNameError("token", name, known)
            if row[0] == Role.ADMIN.value:
                admins = db.execute(
                    "SELECT COUNT(*) FROM tokens WHERE role = ?", (Role.ADMIN.value,)
                ).fetchone()[0]
                if admins <= 1:
                    raise TokenError(f"{name!r} is the last admin token; create another first")
            db.execute("DELETE FROM tokens WHERE name = ?", (name,))

    def authenticate(self, secret: str) -> TokenInfo | None:
        """The token whose secret this is, or None; records when it was last used."""
        now = time.time()
        with self._connect() as db:
            row = db.execute(
                "SELECT name, role, created, last_used FROM tokens WHERE hash = ?",
                (_digest(secret),),
            ).fetchone()
            if row is None:
                return None
            name, role, created, last_used = row
            if last_used is None or now - last_used > LAST_USED_RESOLUTION:
                db.execute("UPDATE tokens SET last_used = ? WHERE name = ?", (now, name))
                last_used = now
        return TokenInfo(name=name, role=Role(role), created=created, last_used=last_used)

    def ensure_admin(self, secret: str | None) -> str | None:
        """Make sure an administrator can log in. With ``secret`` (TASKBENCH_ADMIN_TOKEN), the
        token ``admin`` gets that secret; without it, an admin token is created only when the
        store is empty. Returns a newly generated secret to show, else None."""
        if secret is not None:
            with self._connect() as db:
                db.execute(
                    "INSERT INTO tokens (name, role, hash, created) VALUES (?, ?, ?, ?) "
                    "ON CONFLICT(name) DO UPDATE SET role = excluded.role, hash = excluded.hash",
                    (ADMIN_NAME, Role.ADMIN.value, _digest(secret), time.time()),
                )
            return None
        if self.count() > 0:
            return None
        return self.create(ADMIN_NAME, Role.ADMIN)[1]
