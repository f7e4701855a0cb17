"""Timing of the paced control loop while the server is under WebSocket and REST load.

The server (this process, and the control process it starts for the cell) runs the cell at
``--rate`` Hz, paced to wall clock, holding a pose (the solver runs every tick). A second
process on loopback opens ``--clients`` WebSocket streams (every topic, ``--ws-rate``
frames/s each) and sends ``--rps`` REST requests per second (status, run list, metrics) for
``--seconds``, after as long a stretch without load for comparison (the machine may be
shared). Reported: the loop's period error |period - target| (p50, p99, max) over every tick,
from the wall-clock start each tick stamps into the telemetry, and the loop's overrun count;
the stream latency from the start of the tick that made a sample (the frame's ``wall``) to
the frame's receipt by the client, p50 / p95 / max (one machine, one clock), and the part
after the frame's ``sent_at`` (socket and client) apart. As the baseline, the same control loop
(same period and policy) pacing an empty tick runs first in a process of its own, for as
long: the best this machine's scheduler allows.

    python benchmarks/loop_under_load.py [--seconds 20] [--rate 500] [--json PATH]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

HOLD_SECONDS = 600.0  # longer than any measurement; the run is held throughout


def hold_program(seconds: float) -> dict[str, Any]:
    hold = {"name": "hold", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
            "monitors": [{"kind": "duration", "event": "t", "seconds": seconds}],
            "ends_on": ["t"]}  # fmt: skip
    return {"kind": "program", "name": "hold", "skills": [hold], "root": {"skill": "hold"},
            "timeout": seconds + 10.0}  # fmt: skip


# --- the load (second process) ------------------------------------------------------------------
async def ws_client(
    url: str, token: str, until: float, frames: list[tuple[int, float, float, float]]
) -> None:
    import websockets.asyncio.client

    async with websockets.asyncio.client.connect(url, subprotocols=["bearer", token]) as ws:  # type: ignore[list-item]
        while time.time() < until:
            try:
                raw = await asyncio.wait_for(ws.recv(), timeout=max(until - time.time(), 0.01))
            except TimeoutError:
                break
            received = time.time()
            frame = json.loads(raw)
            if frame["type"] == "sample":
                frames.append((frame["seq"], frame["wall"], frame["sent_at"], received))


async def rest_load(base: str, token: str, rps: float, until: float) -> dict[str, Any]:
    import httpx

    paths = ("/api/v1/status", "/api/v1/runs", "/metrics", "/api/v1/health")
    latencies: list[float] = []
    errors = 0
    async with httpx.AsyncClient(base_url=base, headers={"Authorization": f"Bearer {token}"},
                                 timeout=10.0) as client:  # fmt: skip
        pending: set[asyncio.Task[None]] = set()

        async def one(path: str) -> None:
            nonlocal errors
            started = time.perf_counter()
            try:
                response = await client.get(path)
                if response.status_code != 200:
                    errors += 1
            except httpx.HTTPError:
                errors += 1
            latencies.append(time.perf_counter() - started)

        k, start = 0, time.time()
        while time.time() < until:
            task = asyncio.create_task(one(paths[k % len(paths)]))
            pending.add(task)
            task.add_done_callback(pending.discard)
            k += 1
            await asyncio.sleep(max(start + k / rps - time.time(), 0.0))
        await asyncio.gather(*pending)
    return {"sent": k, "errors": errors, "latency_ms": [x * 1e3 for x in latencies]}


async def load(args: argparse.Namespace) -> dict[str, Any]:
    until = time.time() + args.seconds
    url = f"ws://127.0.0.1:{args.port}/api/v1/stream?rate={args.ws_rate}"
    streams: list[list[tuple[int, float, float, float]]] = [[] for _ in range(args.clients)]
    clients = [ws_client(url, args.token, until, frames) for frames in streams]
    rest = rest_load(f"http://127.0.0.1:{args.port}", args.token, args.rps, until)
    *_, rest_result = await asyncio.gather(*clients, rest)
    return {"streams": streams, "rest": rest_result}


# --- the machine's floor (a third process) ------------------------------------------------------
class _Idle:
    """A runtime whose tick does nothing: what ``ControlLoop`` paces in the bare loop."""

    def __init__(self, period: float) -> None:
        self.dt = period

    def step(self) -> None:
        pass

    def report_stall(self, seconds: float) -> None:
        pass

    def fault(self, reason: str) -> None:
        pass


def bare_loop(period: float, seconds: float, priority: int | None) -> dict[str, Any]:
    """The control loop (``server/loop.py``, same period and policy) pacing a tick that does
    nothing: what the machine and its scheduler allow at best."""
    from server.loop import ControlLoop

    periods: list[float] = []
    loop = ControlLoop(_Idle(period), on_period=periods.append, priority=priority)  # type: ignore[arg-type]
    loop.start()
    time.sleep(seconds)
    loop.stop()
    error_ms = np.abs(np.array(periods) - period) * 1e3
    return {"p99_period_error_ms": float(np.percentile(error_ms, 99)),
            "max_period_error_ms": float(error_ms.max()), "overruns": loop.overruns}  # fmt: skip


# --- the server (this process) ------------------------------------------------------------------
class PeriodLog:
    """Every tick's wall-clock start, read from the shared telemetry ring while it runs (the
    ring holds 16 s at 500 Hz; it is read every 0.2 s)."""

    def __init__(self, telemetry: Any) -> None:
        self.telemetry = telemetry
        self.count = telemetry.count
        self.seq: list[np.ndarray] = []
        self.wall: list[np.ndarray] = []

    def read(self) -> None:
        rows, self.count = self.telemetry.since(self.count)
        self.seq.append(rows["seq"])
        self.wall.append(rows["wall"])

    def take(self) -> tuple[np.ndarray, dict[int, float]]:
        """Periods between consecutive ticks [s], and the wall-clock start of each tick by its
        sample number; the log starts afresh."""
        self.read()
        seq, wall = np.concatenate(self.seq), np.concatenate(self.wall)
        self.seq, self.wall = [], []
        contiguous = np.diff(seq) == 1
        return np.diff(wall)[contiguous], dict(zip(seq.tolist(), wall.tolist(), strict=True))

    def follow(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            time.sleep(0.2)
            self.read()


def cpu_seconds(pid: int) -> float:
    """User and system CPU time of process ``pid`` so far (Linux /proc) [s]."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def latencies_ms(
    streams: list[list[list[float]]], tick_wall: dict[int, float]
) -> tuple[np.ndarray, np.ndarray]:
    """Tick-to-receipt latency of every frame (from the frame's ``wall``, checked against the
    ring's), and its part after ``sent_at`` [ms]."""
    frames = [f for s in streams for f in s]
    for seq, wall, _, _ in frames:
        if int(seq) in tick_wall and abs(tick_wall[int(seq)] - wall) > 1e-6:
            raise AssertionError(f"frame {seq}: wall {wall} differs from the ring's")
    total = [(received - wall) * 1e3 for _, wall, _, received in frames]
    delivery = [(received - sent_at) * 1e3 for _, _, sent_at, received in frames]
    return np.array(total), np.array(delivery)


def serve_and_measure(args: argparse.Namespace) -> dict[str, Any]:
    bare = subprocess.run(
        [sys.executable, __file__, "--bare", "--rate", str(args.rate), "--seconds",
         str(args.seconds), *(["--priority", str(args.priority)] if args.priority else [])],
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    floor = json.loads(bare.stdout)
    from server.app import create_app
    from server.settings import Settings
    from server.threaded import serve_in_thread

    token = "benchmark-admin-token-0123456789"
    settings = Settings(
        data_dir=Path(tempfile.mkdtemp()), robot=args.robot, control_rate_hz=args.rate,
        viewer=False, admin_token=token, access_log=False, loop_priority=args.priority,
    )  # fmt: skip
    app = create_app(settings)
    with serve_in_thread(app) as port:
        services = app.state.services
        loop = services.loop
        control_pid = services.runtime.process.pid
        assert control_pid is not None
        import httpx

        posted = httpx.post(f"http://127.0.0.1:{port}/api/v1/runs",
                            json={"program": hold_program(HOLD_SECONDS)},
                            headers={"Authorization": f"Bearer {token}"})  # fmt: skip
        posted.raise_for_status()
        time.sleep(1.0)  # the run has started
        log = PeriodLog(services.runtime.telemetry)
        stamps = time.monotonic(), time.process_time(), cpu_seconds(control_pid)
        overruns_before = loop.overruns
        log.follow(args.seconds)  # the same loop without load, for comparison
        idle_periods, _ = log.take()
        idle_overruns = loop.overruns - overruns_before
        idle_web, idle_control = cpu_share(stamps, control_pid)
        stamps = time.monotonic(), time.process_time(), cpu_seconds(control_pid)
        overruns_before = loop.overruns
        with tempfile.TemporaryFile("w+") as out:  # the frames: more than a pipe holds
            child = subprocess.Popen(
                [sys.executable, __file__, "--load", "--port", str(port), "--token", token,
                 "--seconds", str(args.seconds), "--clients", str(args.clients),
                 "--ws-rate", str(args.ws_rate), "--rps", str(args.rps)],
                stdout=out, text=True,
            )  # fmt: skip
            while child.poll() is None:
                time.sleep(0.2)
                log.read()
            periods, tick_wall = log.take()
            overruns = loop.overruns - overruns_before
            web_cpu, control_cpu = cpu_share(stamps, control_pid)
            if child.returncode != 0:
                raise RuntimeError(f"the load process failed with exit code {child.returncode}")
            out.seek(0)
            result = json.load(out)
    error_ms = np.abs(periods - loop.period) * 1e3
    idle_ms = np.abs(idle_periods - loop.period) * 1e3
    latency, delivery = latencies_ms(result["streams"], tick_wall)
    rest = result["rest"]
    rest_ms = np.array(rest["latency_ms"]) if rest["latency_ms"] else np.full(1, np.nan)
    return {
        "rate_hz": args.rate,
        "robot": args.robot,
        "seconds": args.seconds,
        "loop_priority": args.priority,
        "ticks": int(periods.size),
        "p50_period_error_ms": float(np.percentile(error_ms, 50)),
        "p99_period_error_ms": float(np.percentile(error_ms, 99)),
        "max_period_error_ms": float(error_ms.max()),
        "overruns": overruns,
        "idle_ticks": int(idle_periods.size),
        "idle_p50_period_error_ms": float(np.percentile(idle_ms, 50)),
        "idle_p99_period_error_ms": float(np.percentile(idle_ms, 99)),
        "idle_max_period_error_ms": float(idle_ms.max()),
        "idle_overruns": idle_overruns,
        "bare_p99_period_error_ms": floor["p99_period_error_ms"],
        "bare_max_period_error_ms": floor["max_period_error_ms"],
        "bare_overruns": floor["overruns"],
        "web_cpu_pct": web_cpu,
        "control_cpu_pct": control_cpu,
        "idle_web_cpu_pct": idle_web,
        "idle_control_cpu_pct": idle_control,
        "ws_clients": args.clients,
        "ws_frames": int(latency.size),
        "ws_latency_p50_ms": float(np.percentile(latency, 50)),
        "ws_latency_p95_ms": float(np.percentile(latency, 95)),
        "ws_latency_max_ms": float(latency.max()),
        "ws_delivery_p50_ms": float(np.percentile(delivery, 50)),
        "ws_delivery_p95_ms": float(np.percentile(delivery, 95)),
        "rest_requests": rest["sent"],
        "rest_errors": rest["errors"],
        "rest_rps": rest["sent"] / args.seconds,
        "rest_latency_p50_ms": float(np.percentile(rest_ms, 50)),
        "rest_latency_p99_ms": float(np.percentile(rest_ms, 99)),
    }


def cpu_share(stamps: tuple[float, float, float], control_pid: int) -> tuple[float, float]:
    """CPU of this (the web) process and of the control process since ``stamps``, in % of
    one core."""
    wall = time.monotonic() - stamps[0]
    web = (time.process_time() - stamps[1]) / wall
    control = (cpu_seconds(control_pid) - stamps[2]) / wall
    return 100.0 * web, 100.0 * control


def print_table(r: dict[str, Any]) -> None:
    rows = [
        ("control rate", f"{r['rate_hz']:.0f} Hz ({r['robot']}), {r['seconds']:.0f} s each"),
        ("control thread policy", "normal" if r["loop_priority"] is None
         else f"SCHED_FIFO {r['loop_priority']}"),
        ("", "under load | without load (same process, before)"),
        ("ticks", f"{r['ticks']} | {r['idle_ticks']}"),
        ("period error p50 / p99 / max", f"{r['p50_period_error_ms']:.3f} / "
         f"{r['p99_period_error_ms']:.3f} / {r['max_period_error_ms']:.3f} ms | "
         f"{r['idle_p50_period_error_ms']:.3f} / {r['idle_p99_period_error_ms']:.3f} / "
         f"{r['idle_max_period_error_ms']:.3f} ms"),
        ("overruns", f"{r['overruns']} | {r['idle_overruns']}"),
        ("bare paced loop p99 / max, overruns", f"{r['bare_p99_period_error_ms']:.3f} / "
         f"{r['bare_max_period_error_ms']:.3f} ms, {r['bare_overruns']} (the machine's floor, "
         "same period and policy, before)"),
        ("web process CPU", f"{r['web_cpu_pct']:.0f} % | "
         f"{r['idle_web_cpu_pct']:.0f} % of one core"),
        ("control process CPU", f"{r['control_cpu_pct']:.0f} % | "
         f"{r['idle_control_cpu_pct']:.0f} % of one core"),
        ("WebSocket", f"{r['ws_clients']} clients, {r['ws_frames']} frames"),
        ("stream latency p50 / p95 / max", f"{r['ws_latency_p50_ms']:.1f} / "
         f"{r['ws_latency_p95_ms']:.1f} / {r['ws_latency_max_ms']:.1f} ms"),
        ("  of it after sent_at p50 / p95", f"{r['ws_delivery_p50_ms']:.1f} / "
         f"{r['ws_delivery_p95_ms']:.1f} ms (socket and client)"),
        ("REST", f"{r['rest_rps']:.0f} requests/s, {r['rest_errors']} errors"),
        ("REST latency p50 / p99", f"{r['rest_latency_p50_ms']:.1f} / "
         f"{r['rest_latency_p99_ms']:.1f} ms"),
    ]  # fmt: skip
    for name, value in rows:
        print(f"{name:32s} {value}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0, help="duration of the load")
    parser.add_argument("--rate", type=float, default=500.0, help="control rate [Hz]")
    parser.add_argument("--robot", default="ur5")
    parser.add_argument("--clients", type=int, default=10, help="WebSocket clients")
    parser.add_argument("--ws-rate", type=float, default=30.0, help="frames/s per client")
    parser.add_argument("--rps", type=float, default=100.0, help="REST requests per second")
    parser.add_argument(
        "--priority", type=int, help="SCHED_FIFO priority of the control thread (loop_priority)"
    )
    parser.add_argument("--json", type=Path, help="write the results to this file")
    parser.add_argument("--load", action="store_true", help=argparse.SUPPRESS)  # the child
    parser.add_argument("--bare", action="store_true", help=argparse.SUPPRESS)  # the floor
    parser.add_argument("--port", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--token", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.load:
        print(json.dumps(asyncio.run(load(args))))
        return
    if args.bare:
        print(json.dumps(bare_loop(1.0 / args.rate, args.seconds, args.priority)))
        return
    result = serve_and_measure(args)
    print_table(result)
    if args.json:
        keys = ("rate_hz", "p99_period_error_ms", "overruns", "ws_latency_p95_ms")
        args.json.write_text(json.dumps({k: result[k] for k in keys} | {"details": result}))


if __name__ == "__main__":
    main()
