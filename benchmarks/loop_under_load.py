"""Timing of the paced control loop while the server is under WebSocket and REST load.

The server (this process) runs the cell at ``--rate`` Hz, paced to wall clock, holding a pose
(the solver runs every tick). A second process on loopback opens ``--clients`` WebSocket
streams (every topic, ``--ws-rate`` frames/s each) and sends ``--rps`` REST requests per
second (status, run list, metrics) for ``--seconds``, after as long a stretch without load
for comparison (the machine may be shared). Reported: the loop's period error
|period - target| (p50, p99, max) and overruns, from every period the loop measured; the
stream latency from the start of the tick that made a sample to the frame's receipt, p50 /
p95 / max: the server records the wall-clock start of every tick by its sample number
(``seq``), the client the receipt of every frame (both on this machine's clock), and the part
after the frame's ``sent_at`` (socket and client) is given apart.

    python benchmarks/loop_under_load.py [--seconds 20] [--rate 500] [--json PATH]
"""

from __future__ import annotations

import argparse
import asyncio
import gc
import json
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
    url: str, token: str, until: float, frames: list[tuple[int, float, float]]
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
                frames.append((frame["seq"], frame["sent_at"], received))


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
    streams: list[list[tuple[int, float, float]]] = [[] for _ in range(args.clients)]
    clients = [ws_client(url, args.token, until, frames) for frames in streams]
    rest = rest_load(f"http://127.0.0.1:{args.port}", args.token, args.rps, until)
    *_, rest_result = await asyncio.gather(*clients, rest)
    return {"streams": streams, "rest": rest_result}


# --- the server (this process) ------------------------------------------------------------------
def latencies_ms(
    streams: list[list[list[float]]], tick_wall: dict[int, float]
) -> tuple[np.ndarray, np.ndarray]:
    """Tick-to-receipt latency of every frame, and its part after ``sent_at`` [ms]."""
    frames = [f for s in streams for f in s if int(f[0]) in tick_wall]
    total = [(received - tick_wall[int(seq)]) * 1e3 for seq, _, received in frames]
    delivery = [(received - sent_at) * 1e3 for _, sent_at, received in frames]
    return np.array(total), np.array(delivery)


def serve_and_measure(args: argparse.Namespace) -> dict[str, Any]:
    from server.app import create_app
    from server.settings import Settings
    from server.threaded import serve_in_thread

    if args.switch_interval_ms is not None:
        sys.setswitchinterval(args.switch_interval_ms / 1e3)
    token = "benchmark-admin-token-0123456789"
    settings = Settings(
        data_dir=Path(tempfile.mkdtemp()), robot=args.robot, control_rate_hz=args.rate,
        viewer=False, admin_token=token, access_log=False, loop_priority=args.priority,
    )  # fmt: skip
    app = create_app(settings)
    periods: list[float] = []
    gc_pauses: list[float] = []  # cyclic GC passes while measuring [s]; they hold the GIL
    gc_started = [0.0]

    def on_gc(phase: str, info: dict[str, int]) -> None:
        if phase == "start":
            gc_started[0] = time.perf_counter()
        else:
            gc_pauses.append(time.perf_counter() - gc_started[0])

    with serve_in_thread(app) as port:
        services = app.state.services
        loop = services.loop
        import httpx

        posted = httpx.post(f"http://127.0.0.1:{port}/api/v1/runs",
                            json={"program": hold_program(HOLD_SECONDS)},
                            headers={"Authorization": f"Bearer {token}"})  # fmt: skip
        posted.raise_for_status()
        time.sleep(1.0)  # the run has started
        observe = loop.on_period

        telemetry = services.runtime.telemetry
        tick_wall: dict[int, float] = {}

        def record(period: float) -> None:  # called as a tick starts, before its step
            tick_wall[telemetry.count + 1] = time.time()  # the sample number it will write
            periods.append(period)
            if observe is not None:
                observe(period)

        loop.on_period = record
        gc.callbacks.append(on_gc)
        overruns_before, cpu_before = loop.overruns, time.process_time()
        time.sleep(args.seconds)  # the same loop without load, for comparison
        idle_periods, periods = periods, []
        idle_overruns = loop.overruns - overruns_before
        idle_cpu = (time.process_time() - cpu_before) / args.seconds
        idle_gc, gc_pauses = gc_pauses, []
        overruns_before, cpu_before = loop.overruns, time.process_time()
        child = subprocess.run(
            [sys.executable, __file__, "--load", "--port", str(port), "--token", token,
             "--seconds", str(args.seconds), "--clients", str(args.clients),
             "--ws-rate", str(args.ws_rate), "--rps", str(args.rps)],
            capture_output=True, text=True, check=True,
        )  # fmt: skip
        loop.on_period = observe
        gc.callbacks.remove(on_gc)
        overruns = loop.overruns - overruns_before
        cpu = (time.process_time() - cpu_before) / args.seconds
    result = json.loads(child.stdout)
    error_ms = np.abs(np.array(periods) - loop.period) * 1e3
    idle_ms = np.abs(np.array(idle_periods) - loop.period) * 1e3
    latency, delivery = latencies_ms(result["streams"], tick_wall)
    rest = result["rest"]
    rest_ms = np.array(rest["latency_ms"]) if rest["latency_ms"] else np.zeros(1)
    return {
        "rate_hz": args.rate,
        "robot": args.robot,
        "seconds": args.seconds,
        "switch_interval_ms": sys.getswitchinterval() * 1e3,
        "loop_priority": args.priority,
        "ticks": len(periods),
        "p50_period_error_ms": float(np.percentile(error_ms, 50)),
        "p99_period_error_ms": float(np.percentile(error_ms, 99)),
        "max_period_error_ms": float(error_ms.max()),
        "overruns": overruns,
        "idle_ticks": len(idle_periods),
        "idle_p50_period_error_ms": float(np.percentile(idle_ms, 50)),
        "idle_p99_period_error_ms": float(np.percentile(idle_ms, 99)),
        "idle_max_period_error_ms": float(idle_ms.max()),
        "idle_overruns": idle_overruns,
        "server_cpu_pct": 100.0 * cpu,
        "gc_max_pause_ms": 1e3 * max(gc_pauses, default=0.0),
        "idle_gc_max_pause_ms": 1e3 * max(idle_gc, default=0.0),
        "idle_server_cpu_pct": 100.0 * idle_cpu,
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


def print_table(r: dict[str, Any]) -> None:
    rows = [
        ("control rate", f"{r['rate_hz']:.0f} Hz ({r['robot']}), {r['seconds']:.0f} s each"),
        ("GIL switch interval", f"{r['switch_interval_ms']:.2f} ms"),
        ("control thread policy", "normal" if r["loop_priority"] is None
         else f"SCHED_FIFO {r['loop_priority']}"),
        ("", "under load | without load (same process, before)"),
        ("ticks", f"{r['ticks']} | {r['idle_ticks']}"),
        ("period error p50 / p99 / max", f"{r['p50_period_error_ms']:.3f} / "
         f"{r['p99_period_error_ms']:.3f} / {r['max_period_error_ms']:.3f} ms | "
         f"{r['idle_p50_period_error_ms']:.3f} / {r['idle_p99_period_error_ms']:.3f} / "
         f"{r['idle_max_period_error_ms']:.3f} ms"),
        ("overruns", f"{r['overruns']} | {r['idle_overruns']}"),
        ("longest cyclic GC pass", f"{r['gc_max_pause_ms']:.1f} | "
         f"{r['idle_gc_max_pause_ms']:.1f} ms"),
        ("server CPU (all its threads)", f"{r['server_cpu_pct']:.0f} % | "
         f"{r['idle_server_cpu_pct']:.0f} % of one core"),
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
        "--switch-interval-ms",
        type=float,
        help="set the interpreter's GIL switch interval (default: Python's)",
    )
    parser.add_argument(
        "--priority", type=int, help="SCHED_FIFO priority of the control thread (loop_priority)"
    )
    parser.add_argument("--json", type=Path, help="write the results to this file")
    parser.add_argument("--load", action="store_true", help=argparse.SUPPRESS)  # the child
    parser.add_argument("--port", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--token", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.load:
        print(json.dumps(asyncio.run(load(args))))
        return
    result = serve_and_measure(args)
    print_table(result)
    if args.json:
        keys = ("rate_hz", "p99_period_error_ms", "overruns", "ws_latency_p95_ms")
        args.json.write_text(json.dumps({k: result[k] for k in keys} | {"details": result}))


if __name__ == "__main__":
    main()
