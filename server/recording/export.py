"""A recording as CSV (one row per control tick) and as MCAP (JSON messages on JSON-schema
channels, which Foxglove opens and plots)."""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from mcap.writer import Writer

from controlcore.robots.kinematics import quat_wxyz
from server.recording.recording import Recording

CSV_CHUNK = 2000  # rows per piece of a streamed CSV


def _quaternions(rows: np.ndarray) -> np.ndarray:
    """(n, 4) w, x, y, z of the tool orientation."""
    return np.array([quat_wxyz(r) for r in rows["tcp_rotation"]]).reshape(len(rows), 4)


def columns(recording: Recording) -> list[tuple[str, np.ndarray]]:
    """(name, values (n,)) of every CSV column, in order."""
    rows = recording.rows
    out: list[tuple[str, np.ndarray]] = [("seq", rows["seq"]), ("t", rows["t"]),
                                         ("tick_us", rows["tick_us"])]  # fmt: skip
    for field in ("q", "qd", "q_true", "qd_cmd"):
        out += [(f"{field}_{j}", rows[field][:, j]) for j in range(rows[field].shape[1])]
    out += [(f"tcp_{a}", rows["tcp_position"][:, i]) for i, a in enumerate("xyz")]
    quats = _quaternions(rows)
    out += [(f"tcp_q{a}", quats[:, i]) for i, a in enumerate("wxyz")]
    names = ("fx", "fy", "fz", "tx", "ty", "tz")
    out += [(f"wrench_{n}", rows["wrench"][:, i]) for i, n in enumerate(names)]
    out += [(f"contact_f{a}", recording.contact_force[:, i]) for i, a in enumerate("xyz")]
    out += [(name, rows[name]) for name in ("limit_scale", "top_residual", "damping",
                                            "plate_deflection")]  # fmt: skip
    return out


def csv_lines(recording: Recording) -> Iterator[str]:
    """The CSV text in pieces: a header, then ``CSV_CHUNK`` rows at a time."""
    cols = columns(recording)
    yield ",".join(name for name, _ in cols) + "\n"
    table = np.column_stack([values.astype(float) for _, values in cols]) if cols else None
    if table is None or len(table) == 0:
        return
    integer = {i for i, (name, _) in enumerate(cols) if name == "seq"}
    formats = ["%d" if i in integer else "%.9g" for i in range(table.shape[1])]
    for start in range(0, len(table), CSV_CHUNK):
        piece = io.StringIO()
        np.savetxt(piece, table[start : start + CSV_CHUNK], fmt=formats, delimiter=",")
        yield piece.getvalue()


def _vector(names: str) -> dict[str, Any]:
    return {"type": "object", "properties": {n: {"type": "number"} for n in names}}


_NUMBERS = {"type": "array", "items": {"type": "number"}}
SCHEMAS: dict[str, dict[str, Any]] = {
    "/joint_state": {"position": _NUMBERS, "velocity": _NUMBERS, "position_true": _NUMBERS,
                     "velocity_command": _NUMBERS},
    "/tcp_pose": {"position": _vector("xyz"), "orientation": _vector("xyzw")},
    "/wrench": {"force": _vector("xyz"), "torque": _vector("xyz"),
                "contact_force": _vector("xyz")},
    "/solver": {"tick_us": {"type": "number"}, "limit_scale": {"type": "number"},
                "top_residual": {"type": "number"}, "damping": {"type": "number"}},
    "/plate": {"deflection": {"type": "number"}},
    "/bands": {"path": {"type": "string"}, "error": {"type": "number"},
               "lower": {"type": "number"}, "upper": {"type": "number"}},
    "/events": {"path": {"type": "string"}, "event": {"type": "string"}},
}  # fmt: skip


def _xyz(v: np.ndarray, names: str = "xyz") -> dict[str, float]:
    return {n: float(x) for n, x in zip(names, v, strict=True)}


def _tick_messages(recording: Recording) -> Iterator[tuple[str, float, dict[str, Any]]]:
    rows, quats = recording.rows, _quaternions(recording.rows)
    for i, row in enumerate(rows):
        t = float(row["t"])
        yield "/joint_state", t, {"position": row["q"].tolist(), "velocity": row["qd"].tolist(),
                                  "position_true": row["q_true"].tolist(),
                                  "velocity_command": row["qd_cmd"].tolist()}  # fmt: skip
        w, x, y, z = quats[i]
        yield "/tcp_pose", t, {"position": _xyz(row["tcp_position"]),
                               "orientation": {"x": x, "y": y, "z": z, "w": w}}  # fmt: skip
        yield "/wrench", t, {"force": _xyz(row["wrench"][:3]), "torque": _xyz(row["wrench"][3:]),
                             "contact_force": _xyz(recording.contact_force[i])}  # fmt: skip
        yield "/solver", t, {k: float(row[k]) for k in ("tick_us", "limit_scale", "top_residual",
                                                         "damping")}  # fmt: skip
        yield "/plate", t, {"deflection": float(row["plate_deflection"])}


def write_mcap(
    recording: Recording, events: list[dict[str, Any]], started_at: float, path: Path
) -> None:
    """Write ``recording`` and the run's ``events`` (times since ``started_at``) to ``path``;
    log times are simulated time."""
    tmp = path.with_suffix(".tmp.mcap")
    with tmp.open("wb") as f:
        writer = Writer(f)
        writer.start(profile="", library="taskbench")
        channels = {}
        for topic, properties in SCHEMAS.items():
            schema = {"type": "object", "properties": {"t": {"type": "number"}, **properties}}
            schema_id = writer.register_schema(topic.strip("/"), "jsonschema",
                                               json.dumps(schema).encode())  # fmt: skip
            channels[topic] = writer.register_channel(topic, "json", schema_id)
        messages = list(_tick_messages(recording))
        b = recording.bands
        messages += [("/bands", float(t), {"path": str(p), "error": float(e), "lower": float(lo),
                                           "upper": float(up)})
                     for t, p, e, lo, up in zip(b.t, b.path, b.error, b.lower, b.upper,
                                                strict=True)]  # fmt: skip
        messages += [
            ("/events", started_at + float(e["t"]), {"path": e["path"], "event": e["event"]})
            for e in events
        ]
        messages.sort(key=lambda m: m[1])
        for seq, (topic, t, message) in enumerate(messages):
            stamp = max(0, round(t * 1e9))
            writer.add_message(channels[topic], stamp, json.dumps({"t": t, **message}).encode(),
                               stamp, seq)  # fmt: skip
        writer.finish()
    tmp.replace(path)
