"""The ``taskbench`` command."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from controlcore.errors import TaskbenchError
from controlcore.robots.profile import available_profiles


def _location(root: str, loc: tuple[int | str, ...]) -> str:
    """``program.target.position.2`` from a pydantic error location."""
    return ".".join([root, *map(str, loc)])


def _serve(args: argparse.Namespace) -> int:
    import uvicorn

    from server.app import create_app
    from server.settings import Settings
    from server.store import Store, StoreError
    from server.threaded import without_delay

    overrides: dict[str, Any] = {
        key: value
        for key, value in {
            "host": args.host,
            "port": args.port,
            "viser_port": args.viser_port,
            "data_dir": args.data_dir,
            "robot": args.robot,
            "realtime_factor": args.realtime_factor,
            "viewer": False if args.no_viewer else None,
            "control_rate_hz": args.control_rate,
        }.items()
        if value is not None
    }
    try:
        settings = Settings(**overrides)
    except ValidationError as exc:
        for error in exc.errors():
            print(f"taskbench: {_location('setting', error['loc'])}: {error['msg']}",
                  file=sys.stderr)  # fmt: skip
        return 2
    from server.logs import configure_logging

    try:  # a database this version cannot use is refused before anything starts
        Store.open(settings.data_dir).close()
    except StoreError as exc:
        print(f"taskbench: {exc}", file=sys.stderr)
        return 2
    configure_logging(settings.log_format)
    print(f"taskbench: workbench  http://{settings.host}:{settings.port}/", flush=True)
    print(f"taskbench: API docs   http://{settings.host}:{settings.port}/docs", flush=True)
    if settings.viewer:
        print(f"taskbench: 3D view    http://{settings.host}:{settings.viser_port}/", flush=True)
    config = uvicorn.Config(
        create_app(settings), host=settings.host, port=settings.port, log_level="warning",
        log_config=None,  # keep the handlers configure_logging installed
    )  # fmt: skip
    with contextlib.suppress(KeyboardInterrupt):  # Ctrl+C: uvicorn has shut down by then
        uvicorn.Server(config).run(sockets=[without_delay(config.bind_socket())])
    return 0


def _token_store(args: argparse.Namespace) -> Any:
    from server.settings import Settings
    from server.tokens import TokenStore

    settings = Settings(**({"data_dir": args.data_dir} if args.data_dir else {}))
    return TokenStore(settings.data_dir / "auth.db")


def _token(args: argparse.Namespace) -> int:
    """``token create|list|revoke`` on the data directory's token store (also while the
    server runs: it reads the store on every request)."""
    from server.tokens import TokenError

    store = _token_store(args)
    try:
        if args.action == "create":
            info, secret = store.create(args.name, args.role)
            print(f"created token {info.name!r} ({info.role.value}); it is shown only once:")
            print(secret)
        elif args.action == "list":
            for t in store.list():
                used = "never" if t.last_used is None else _when(t.last_used)
                print(f"{t.name:24s} {t.role.value:9s} created {_when(t.created)}  used {used}")
        else:
            store.revoke(args.name)
            print(f"revoked token {args.name!r}")
    except (TokenError, KeyError) as exc:
        print(f"taskbench: {exc}", file=sys.stderr)
        return 2
    return 0


def _when(seconds: float) -> str:
    import time

    return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(seconds))


def _run(args: argparse.Namespace) -> int:
    """Run a program file headless and unpaced; print the events and the run record."""
    from pydantic import TypeAdapter

    from controlcore.runtime.runtime import Runtime
    from controlcore.skills.program import Program

    try:
        data = yaml.safe_load(Path(args.program).read_text())
        program = TypeAdapter(Program).validate_python(data)
        runtime = Runtime(args.robot)
        record = runtime.submit(program)
        record = runtime.run_until_finished(record.id, max_time=program.timeout + 1.0)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        print(f"taskbench: cannot read {args.program}: {exc}", file=sys.stderr)
        return 2
    except ValidationError as exc:
        from server.errors import untagged

        for error in exc.errors():
            loc = untagged(list(error["loc"]), ())  # the union's tag dropped
            print(f"taskbench: {_location('program', tuple(loc))}: {error['msg']}",
                  file=sys.stderr)  # fmt: skip
        return 2
    except TaskbenchError as exc:
        print(f"taskbench: {exc}", file=sys.stderr)
        return 2
    out = {
        "id": record.id,
        "robot": record.robot,
        "status": record.status.value,
        "duration_s": record.duration,
        "position_error_m": record.position_error,
        "orientation_error_rad": record.orientation_error,
        "reason": record.reason,
        "events": record.events,
    }
    if not args.json:
        for e in record.events:
            print(f"{e['t']:8.3f} s  {e['path']:40s} {e['event']}")
        print(f"{record.status.value} after {record.duration or 0.0:.3f} s on {record.robot}"
              + (f": {record.reason}" if record.reason else ""))  # fmt: skip
    else:
        print(json.dumps(out, indent=2))
    return 0 if record.status.value == "succeeded" else 1


def _sweep(args: argparse.Namespace) -> int:
    """Run a sweep file; progress on stderr, the report table on stdout."""
    from server.sweep_cli import run_sweep_command

    return run_sweep_command(args)


def _robots(_: argparse.Namespace) -> int:
    from controlcore.robots.profile import load_profile

    for name in available_profiles():
        p = load_profile(name)
        print(
            f"{name:8s} {p.display_name:14s} {p.control_rate_hz:6.0f} Hz  {p.interface} interface"
        )
    return 0


def _add_token_parser(sub: Any) -> None:
    from server.tokens import Role

    token = sub.add_parser("token", help="create, list and revoke API tokens")
    where = argparse.ArgumentParser(add_help=False)
    where.add_argument("--data-dir", help="data directory (TASKBENCH_DATA_DIR)")
    actions = token.add_subparsers(dest="action", required=True)
    create = actions.add_parser(
        "create", parents=[where], help="create a token and print its secret once"
    )
    create.add_argument("--name", required=True, help="unique name, e.g. the client's")
    create.add_argument("--role", required=True, choices=[r.value for r in Role])
    actions.add_parser("list", parents=[where], help="list the tokens (names, roles, last use)")
    revoke = actions.add_parser("revoke", parents=[where], help="revoke a token at once")
    revoke.add_argument("name")
    token.set_defaults(func=_token)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="taskbench", description="Task-space robot control workbench."
    )
    sub = parser.add_subparsers(dest="command", required=True)
    serve = sub.add_parser(
        "serve",
        help="start the workbench (API, web page, 3D view) on a simulated cell",
        description="Settings default to TASKBENCH_* environment variables; flags override them.",
    )
    serve.add_argument("--host", help="bind address (TASKBENCH_HOST, default 127.0.0.1)")
    serve.add_argument("--port", type=int, help="API port (TASKBENCH_PORT, default 8000)")
    serve.add_argument("--viser-port", type=int, help="3D view port (TASKBENCH_VISER_PORT, 8080)")
    serve.add_argument("--data-dir", help="data directory (TASKBENCH_DATA_DIR)")
    serve.add_argument("--robot", help=f"robot profile: {', '.join(available_profiles())}")
    serve.add_argument("--realtime-factor", type=float, help="simulated s per wall s (1)")
    serve.add_argument("--no-viewer", action="store_true", help="do not start the 3D view")
    serve.add_argument(
        "--control-rate",
        type=float,
        help="control loop rate [Hz] instead of the profile's (1000 / rate whole)",
    )
    serve.set_defaults(func=_serve)
    run = sub.add_parser("run", help="run a program file headless, as fast as possible")
    run.add_argument("program", help="YAML or JSON program file")
    run.add_argument("--robot", default="ur5", choices=available_profiles())
    run.add_argument("--json", action="store_true", help="print the run record as JSON")
    run.set_defaults(func=_run)
    sweep = sub.add_parser("sweep", help="run a program over a grid of robots and plates")
    sweep.add_argument("spec", help="sweep YAML file (kind: sweep)")
    sweep.add_argument("--workers", type=int, help="cells at once (default: one per CPU)")
    sweep.add_argument("--backend", choices=("local", "ray"), default="local")
    sweep.add_argument("--address", help="Ray cluster address (ray backend; default: local)")
    sweep.add_argument("--metric", default="settle_time", help="the metric of the table")
    sweep.add_argument("--json", type=Path, help="write the report and every cell's result")
    sweep.add_argument("--store", type=Path, help="keep the result as <id>.json in this folder")
    sweep.set_defaults(func=_sweep)
    robots = sub.add_parser("robots", help="list the robot profiles")
    robots.set_defaults(func=_robots)
    _add_token_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    result: int = args.func(args)
    return result


if __name__ == "__main__":
    raise SystemExit(main())
