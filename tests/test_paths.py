"""Client-supplied file names stay inside their directory."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from server.paths import UnsafePathError, safe_child


def test_plain_names_and_sub_folders_resolve_inside_the_base(tmp_path: Path) -> None:
    assert safe_child(tmp_path, "run-1.csv") == tmp_path.resolve() / "run-1.csv"
    assert safe_child(tmp_path, "runs/2026/r1.csv") == tmp_path.resolve() / "runs/2026/r1.csv"
    (tmp_path / "inside").mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "inside")  # a link that stays inside is fine
    assert safe_child(tmp_path, "link/x") == (tmp_path / "inside" / "x").resolve()


@pytest.mark.parametrize(
    ("name", "reason"),
    [
        ("", "is empty"),
        ("/etc/passwd", "absolute"),
        ("C:/Windows/win.ini", "absolute"),
        ("..", "'..'"),
        ("../secret", "'..'"),
        ("a/../../secret", "'..'"),
        ("a//b", "empty"),
        ("./a", "'.'"),
        ("a/", "empty"),
        ("a\x00.csv", "NUL"),
        ("a\nb", "control"),
        ("..\\secret", "backslash"),
        ("x" * 256, "longer than 255"),
    ],
)
def test_names_that_could_escape_are_refused_with_the_reason(
    tmp_path: Path, name: str, reason: str
) -> None:
    with pytest.raises(UnsafePathError, match=reason) as refused:
        safe_child(tmp_path, name)
    assert refused.value.name == name and isinstance(refused.value, ValueError)


def test_a_symlink_out_of_the_base_is_refused(tmp_path: Path) -> None:
    base, outside = tmp_path / "uploads", tmp_path / "outside"
    base.mkdir()
    outside.mkdir()
    (base / "escape").symlink_to(outside)
    (base / "passwd").symlink_to("/etc/passwd")
    for name in ("escape/file", "passwd"):
        with pytest.raises(UnsafePathError, match="leaves"):
            safe_child(base, name)
    assert os.path.realpath(base / "escape") == str(outside.resolve())
