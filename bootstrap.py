#!/usr/bin/env python3
"""Set up taskbench in a virtual environment and run it.

    python3 bootstrap.py serve [taskbench serve flags]   set up, then start the workbench
    python3 bootstrap.py test  [pytest args]             set up, then lint, type-check, test

Needs only Python >= 3.11 with pip; on Debian/Ubuntu a missing ``venv`` module is installed
with apt-get when run as root. Dependencies are pinned in ``constraints.txt``; the virtual
environment is reinstalled whenever ``pyproject.toml`` or ``constraints.txt`` change.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / "bin"
STAMP = VENV / ".taskbench-install"


def say(message: str) -> None:
    print(f"bootstrap: {message}", flush=True)


def run(*cmd: str | Path) -> None:
    subprocess.run([str(c) for c in cmd], check=True, cwd=ROOT)


def create_venv() -> None:
    try:
        run(sys.executable, "-m", "venv", VENV)
        return
    except subprocess.CalledProcessError:
        shutil.rmtree(VENV, ignore_errors=True)
    if shutil.which("apt-get") and os.geteuid() == 0:
        version = f"{sys.version_info.major}.{sys.version_info.minor}"
        say(f"installing python{version}-venv with apt-get")
        run("apt-get", "update", "-q")
        run("apt-get", "install", "-y", "-q", f"python{version}-venv")
        run(sys.executable, "-m", "venv", VENV)
    else:
        sys.exit("bootstrap: 'python3 -m venv' failed; install the venv module (python3-venv)")


def ensure_environment() -> None:
    if sys.version_info < (3, 11):  # noqa: UP036 - bootstrap runs before any version check
        sys.exit(f"bootstrap: taskbench needs Python >= 3.11, this is {sys.version.split()[0]}")
    digest = hashlib.sha256()
    for name in ("pyproject.toml", "constraints.txt"):
        digest.update((ROOT / name).read_bytes())
    wanted = digest.hexdigest()
    if not (BIN / "python").exists():
        say("creating .venv")
        create_venv()
    if STAMP.exists() and STAMP.read_text() == wanted:
        return
    say("installing dependencies (pinned by constraints.txt)")
    pip = [BIN / "python", "-m", "pip", "--disable-pip-version-check", "-q"]
    run(*pip, "install", "-c", "constraints.txt", "-e", ".[dev,bench,ray]")
    say("compiling the solver kernels (once; cached for every later start)")
    run(
        BIN / "python",
        "-c",
        "from controlcore.runtime import Runtime; Runtime('ur5').step(); "
        "from controlcore.identification.kernel import warm_up; warm_up()",
    )
    STAMP.write_text(wanted)


def ensure_chromium() -> None:
    """The browser tests drive Debian's ``chromium`` (Playwright's own browsers are never
    downloaded); installed with apt-get when missing, as root or with sudo."""
    if shutil.which("chromium"):
        return
    sudo = [] if os.geteuid() == 0 else (["sudo", "-n"] if shutil.which("sudo") else None)
    message = (
        "bootstrap: the browser tests need the 'chromium' executable: apt-get install chromium"
    )
    if shutil.which("apt-get") is None or sudo is None:
        sys.exit(message)
    say("installing chromium with apt-get (for the browser tests)")
    try:
        run(*sudo, "apt-get", "update", "-q")
        run(*sudo, "apt-get", "install", "-y", "-q", "chromium")
    except subprocess.CalledProcessError:
        sys.exit(message)


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in ("serve", "test"):
        print(__doc__)
        return 2
    ensure_environment()
    command, rest = argv[0], argv[1:]
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    if command == "serve":
        os.execve(BIN / "taskbench", [str(BIN / "taskbench"), "serve", *rest], env)
    ensure_chromium()
    steps = [
        [BIN / "ruff", "check", "."],
        [BIN / "ruff", "format", "--check", "."],
        [BIN / "mypy"],
        [BIN / "python", "-m", "pytest", *rest],
    ]
    for step in steps:
        say(" ".join(str(s.name) if isinstance(s, Path) else s for s in step))
        code = subprocess.run([str(s) for s in step], cwd=ROOT, env=env).returncode
        if code != 0:
            return code
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
