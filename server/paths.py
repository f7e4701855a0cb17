"""Client-supplied file names that cannot leave their directory (uploads, recordings)."""

from __future__ import annotations

import re
from pathlib import Path, PurePosixPath, PureWindowsPath

from controlcore.errors import TaskbenchError

MAX_NAME = 255  # bytes of one path component on common file systems
_CONTROL = re.compile(r"[\x00-\x1f\x7f]")


class UnsafePathError(TaskbenchError, ValueError):
    """A client-supplied name would point outside its directory, or is not a plain name."""

    def __init__(self, name: str, reason: str) -> None:
        self.name = name
        self.reason = reason
        super().__init__(f"file name {name!r}: {reason}")


def safe_child(base: Path, name: str) -> Path:
    """``base / name`` resolved, for a ``name`` from a client. Relative sub-folders are
    allowed (``runs/r1.csv``); raises UnsafePathError for an empty name, NUL or control
    characters, an absolute or drive path, backslashes, ``..`` or ``.`` parts, an over-long
    component, or a path that leaves ``base`` through a symbolic link."""
    if not name:
        raise UnsafePathError(name, "is empty")
    if _CONTROL.search(name):
        raise UnsafePathError(name, "contains NUL or control characters")
    if "\\" in name:
        raise UnsafePathError(name, "contains a backslash")
    posix = PurePosixPath(name)
    if posix.is_absolute() or PureWindowsPath(name).drive:
        raise UnsafePathError(name, "is an absolute path")
    parts = name.split("/")
    if any(p in ("", ".", "..") for p in parts):
        raise UnsafePathError(name, "has an empty, '.' or '..' component")
    if any(len(p.encode()) > MAX_NAME for p in parts):
        raise UnsafePathError(name, f"has a component longer than {MAX_NAME} bytes")
    root = base.resolve()
    target = (root / posix).resolve()
    if not target.is_relative_to(root):
        raise UnsafePathError(name, f"leaves {base} (through a symbolic link)")
    return target
