"""A real ``taskbench serve`` and Debian's Chromium driven by Playwright, for the browser tests.

Playwright's own browser downloads are never used: the browser is the ``chromium`` executable
on the PATH (``python3 bootstrap.py test`` installs it with apt-get when it is missing).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from tests.test_serve import ROOT, TASKBENCH, free_port

ARTIFACTS = ROOT / "tests" / "artifacts" / "browser"
LOGIN_URL = re.compile(r"https?://\S+[?&]token=\S+")


@dataclass
class Workbench:
    """A running server: its address, the login address it printed (if it has auth) and its
    output so far."""

    url: str
    viewer_port: int
    process: subprocess.Popen[str]
    output: list[str] = field(default_factory=list)

    @property
    def login_url(self) -> str | None:
        for line in self.output:
            match = LOGIN_URL.search(line)
            if match:
                return match.group(0)
        return None

    def page_url(self) -> str:
        """Where a new user starts: the login address when the server prints one."""
        return self.login_url or f"{self.url}/"

    def api(self, path: str, body: object = None) -> object:
        """GET ``path`` of the REST API, or POST ``body`` as JSON to it."""
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(f"{self.url}/api/v1{path}", data=data)
        if data is not None:
            request.add_header("Content-Type", "application/json")
        token = self.token()
        if token:
            request.add_header("Authorization", f"Bearer {token}")
        with urllib.request.urlopen(request, timeout=5) as response:
            return json.loads(response.read())

    def token(self) -> str | None:
        login = self.login_url
        return login.split("token=", 1)[1].split("&")[0] if login else None


def _answers(url: str) -> bool:
    try:
        with urllib.request.urlopen(url, timeout=2) as response:
            return bool(response.status == 200)
    except (OSError, urllib.error.URLError):
        return False


@contextmanager
def serve(data_dir: Path, realtime_factor: float = 6.0) -> Iterator[Workbench]:
    """``taskbench serve`` on free ports with its own data directory, until the block ends."""
    api, viewer = free_port(), free_port()
    env = dict(os.environ, TASKBENCH_DATA_DIR=str(data_dir))
    process = subprocess.Popen(
        [*TASKBENCH, "serve", "--port", str(api), "--viser-port", str(viewer),
         "--realtime-factor", str(realtime_factor)],
        cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )  # fmt: skip
    bench = Workbench(f"http://127.0.0.1:{api}", viewer, process)

    def collect() -> None:
        assert process.stdout is not None
        for line in process.stdout:
            bench.output.append(line)

    threading.Thread(target=collect, daemon=True).start()
    try:
        deadline = time.monotonic() + 120.0  # a first start compiles the solver kernels
        while not _answers(f"{bench.url}/api/v1/health"):
            if process.poll() is not None or time.monotonic() > deadline:
                raise AssertionError("taskbench serve did not start:\n" + "".join(bench.output))
            time.sleep(0.2)
        yield bench
    finally:
        process.terminate()
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(10)


def chromium_path() -> str:
    path = shutil.which("chromium")
    if path is None:
        raise AssertionError(
            "the browser tests need Debian's chromium: run 'python3 bootstrap.py test' as root "
            "(it installs it) or 'apt-get install -y chromium'"
        )
    return path
