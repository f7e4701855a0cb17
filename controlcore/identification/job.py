"""An identification job: the identifying EKF on one axis of the tool's velocity, fed from the
runtime's telemetry while an observed skill is active.

The input is the commanded tool velocity along the axis, the output the measured one (both
``J(q) qd`` in world axes), so the model holds the servo, the interface and the round-trip
delay. The filter works in scaled units: time in ``time_scale`` seconds and velocity in
``speed_scale`` m/s (or rad/s), so poles and gains are of order one whatever the robot; the
published model is in physical units. Samples outside the observed skill are skipped; the gap
this leaves resets the model states when the skill is entered again.

``poll(runtime)`` reads what the ring gained since the last call; the server calls it from its
own thread a few times a second, headless callers between ticks. Nothing here runs in the
control tick.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from controlcore.errors import ConfigurationError
from controlcore.identification.convergence import Convergence, ConvergenceMonitor
from controlcore.identification.iekf import IdentifyingEKF, IEKFSettings
from controlcore.identification.modal import ModalModel

if TYPE_CHECKING:
    from controlcore.runtime.access import RuntimeAccess

AXES = {"x": 0, "y": 1, "z": 2, "rx": 3, "ry": 4, "rz": 5}
HISTORY = 2000  # evaluations kept for plots


@dataclass(frozen=True)
class IdentificationSpec:
    """What to identify and how.

    model: the name the result is published under (monitors ``model_error_below`` read it);
    axis: the tool velocity axis (world ``x``, ``y``, ``z``, or ``rx``, ``ry``, ``rz``);
    pairs, reals: the model's pole shape; watch: skill name or node path prefix whose samples
    are used (``*``: every run); initial: model to start from (physical units; default a slow
    generic model with seeded random input gains); time_scale [s], speed_scale [m/s or rad/s]:
    the filter's units; window: seconds of the error window; evaluate_every: seconds between
    convergence readings (simulated time).
    """

    model: str = "default"
    axis: str = "z"
    pairs: int = 1
    reals: int = 1
    watch: str | None = "*"
    initial: ModalModel | None = None
    seed: int = 0
    time_scale: float = 0.05
    speed_scale: float = 0.05
    rho: float = 0.5
    measurement_noise: float = 1.0
    window: float = 5.0
    evaluate_every: float = 0.2

    def __post_init__(self) -> None:
        if self.axis not in AXES:
            raise ConfigurationError(
                f"identification.axis: {self.axis!r} is not one of {list(AXES)}"
            )
        if self.pairs < 0 or self.reals < 0 or self.pairs + self.reals == 0:
            raise ConfigurationError("identification.pairs/reals: the model needs a pole")
        for name in ("time_scale", "speed_scale", "rho", "measurement_noise", "window",
                     "evaluate_every"):  # fmt: skip
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigurationError(f"identification.{name} must be > 0, got {value}")
        shape = (self.pairs, self.reals)
        if self.initial is not None and (len(self.initial.pairs), len(self.initial.reals)) != shape:
            raise ConfigurationError(
                "identification.initial: its pole shape differs from pairs/reals"
            )

    def initial_scaled(self) -> ModalModel:
        """The start model in the filter's units."""
        if self.initial is None:
            rng = np.random.default_rng(self.seed)
            n = 2 * self.pairs + self.reals
            pairs = tuple((-2.0, 3.0 * (i + 1)) for i in range(self.pairs))
            reals = tuple(-2.0 * (j + 1) for j in range(self.reals))
            return ModalModel(pairs, reals, tuple(rng.normal(size=n)))
        return scale_model(self.initial, self.time_scale)


def scale_model(model: ModalModel, time_scale: float) -> ModalModel:
    """Poles and input gains in units of ``time_scale`` seconds (inverse: 1 / time_scale)."""
    ts = time_scale
    return ModalModel(
        tuple((s * ts, w * ts) for s, w in model.pairs),
        tuple(r * ts for r in model.reals),
        tuple(b * ts for b in model.b),
        model.d,
    )


def model_dict(model: ModalModel) -> dict[str, Any]:
    return {
        "pairs": [list(p) for p in model.pairs],
        "reals": list(model.reals),
        "b": list(model.b),
        "d": model.d,
        "poles": [[p.real, p.imag] for p in model.poles],
        "dc_gain": model.dc_gain(),
    }


@dataclass(frozen=True)
class Reading:
    """One convergence reading, physical units (error in m/s or rad/s)."""

    t: float  # simulated time [s]
    samples: int
    error: float  # windowed mean absolute output error
    simulation_error: float  # mean |y - y_model| of the model run from rest over the last
    # window (after a window of warm-up): what the model predicts without the filter's help
    signal: float  # the simulation error as a convergence signal: the last one counted (full
    # window, informative data), infinite before the first
    best_error: float  # the lowest counted simulation error
    trace: float
    frobenius: float
    informative: bool
    poles: tuple[complex, ...]


@dataclass
class IdentificationState:
    """A snapshot for readers (copied out, never shared)."""

    spec: IdentificationSpec
    samples: int = 0
    resets: int = 0
    recoveries: int = 0
    missed: int = 0  # telemetry rows the ring dropped before the job read them
    latest: Reading | None = None
    model: ModalModel | None = None
    best: ModalModel | None = None
    history: list[Reading] = field(default_factory=list)

    def as_dict(self, history: bool = False) -> dict[str, Any]:
        latest = self.latest
        out: dict[str, Any] = {
            "model_name": self.spec.model,
            "axis": self.spec.axis,
            "samples": self.samples,
            "resets": self.resets,
            "recoveries": self.recoveries,
            "missed": self.missed,
            "t": latest.t if latest else None,
            "error": _finite(latest.error) if latest else None,
            "simulation_error": _finite(latest.simulation_error) if latest else None,
            "signal": _finite(latest.signal) if latest else None,
            "best_error": _finite(latest.best_error) if latest else None,
            "trace": latest.trace if latest else None,
            "frobenius": latest.frobenius if latest else None,
            "informative": latest.informative if latest else None,
            "model": model_dict(self.model) if self.model else None,
            "best": model_dict(self.best) if self.best else None,
        }
        if history:
            out["history"] = [
                {"t": r.t, "error": _finite(r.error), "signal": _finite(r.signal),
                 "frobenius": r.frobenius,
                 "poles": [[p.real, p.imag] for p in r.poles]}
                for r in self.history
            ]  # fmt: skip
        return out


def _finite(value: float) -> float | None:
    return value if math.isfinite(value) else None


class IdentificationJob:
    def __init__(self, spec: IdentificationSpec, period: float) -> None:
        """period: the control period of the samples [s]."""
        self.spec = spec
        self.period = period
        self._axis = AXES[spec.axis]
        settings = IEKFSettings(rho=spec.rho, measurement_noise=spec.measurement_noise)
        self.ekf = IdentifyingEKF(spec.initial_scaled(), period / spec.time_scale, settings)
        window = max(2, round(spec.window / period))
        self.monitor = ConvergenceMonitor(self.ekf, window)
        self._cursor = 0  # telemetry rows consumed
        self._samples = 0
        self._missed = 0
        self._next_reading = -math.inf
        self._history: deque[Reading] = deque(maxlen=HISTORY)
        self._latest: Reading | None = None
        self._signal = math.inf
        self._best: tuple[float, ModalModel] | None = None
        self._io = np.zeros((2 * window, 2))  # the last inputs and outputs, for the simulation
        self._io_count = 0

    def poll(self, runtime: RuntimeAccess) -> Reading | None:
        """Feed the rows the runtime's telemetry gained since the last poll and publish the
        windowed error under the spec's model name; returns the newest reading, if any."""
        if self._cursor == 0:
            self._cursor = max(0, runtime.telemetry.count - 1)  # from now on
        rows, count = runtime.telemetry.since(self._cursor)
        self._missed += (count - self._cursor) - len(rows)
        self._cursor = count
        reading = self.feed(rows)
        if reading is not None:
            runtime.board.publish_model_error(self.spec.model, reading.signal)
        return reading

    def feed(self, rows: np.ndarray) -> Reading | None:
        """Telemetry rows (structured array, oldest first); returns a reading if one was due."""
        watched = rows[rows["watched"]]
        if watched.size == 0:
            return None
        ts, vs = self.spec.time_scale, self.spec.speed_scale
        u = watched["twist_cmd"][:, self._axis] / vs
        y = watched["twist"][:, self._axis] / vs
        t = watched["t"] / ts
        reading = None
        io, size = self._io, len(self._io)
        for k in range(len(t)):
            self.monitor.add(self.ekf.update(float(u[k]), float(y[k]), float(t[k])))
            io[self._io_count % size] = u[k], y[k]
            self._io_count += 1
            now = float(watched["t"][k])
            if now >= self._next_reading:
                self._next_reading = now + self.spec.evaluate_every
                reading = self._read(self.monitor.evaluate(float(t[k])), now)
        self._samples += len(t)
        return reading

    def _read(self, c: Convergence, t: float) -> Reading:
        vs, ts = self.spec.speed_scale, self.spec.time_scale
        model = self.ekf.model()
        simulation = self._simulation_error(model) * vs
        if c.informative and self.monitor.full and math.isfinite(simulation):
            self._signal = simulation
            if self._best is None or simulation < self._best[0]:
                self._best = (simulation, model)
        best_error = self._best[0] if self._best else math.inf
        reading = Reading(
            t, self._samples, c.error * vs, simulation, self._signal, best_error, c.trace,
            c.frobenius,
            c.informative, tuple(p / ts for p in model.poles),
        )  # fmt: skip
        self._history.append(reading)
        self._latest = reading
        return reading

    def model(self) -> ModalModel:
        """The current model, physical units."""
        return scale_model(self.ekf.model(), 1.0 / self.spec.time_scale)

    def best(self) -> ModalModel | None:
        """The model with the lowest counted simulation error so far (physical units)."""
        return (
            None if self._best is None else scale_model(self._best[1], 1.0 / self.spec.time_scale)
        )

    def result_model(self) -> ModalModel:
        """The model to use: the best so far, else the current one (physical units)."""
        return self.best() or self.model()

    def _simulation_error(self, model: ModalModel) -> float:
        """The current ``model`` run from rest over the last stored inputs: the last window
        is scored, after a warm-up of five of the model's slowest time constants (at most a
        window) that lets its initial transient pass (filter units)."""
        size = len(self._io)
        half = size // 2
        if self._io_count < size:
            return math.inf
        period = self.period / self.spec.time_scale
        slowest = min(abs(p.real) for p in model.poles)
        warmup = half if slowest <= 0.0 else min(half, math.ceil(5.0 / slowest / period))
        io = np.roll(self._io, -(self._io_count % size), axis=0)[half - warmup :]
        predicted = model.simulate(io[:, 0], period)
        error = float(np.mean(np.abs(predicted[warmup:] - io[warmup:, 1])))
        return error if math.isfinite(error) else math.inf

    def state(self, history: bool = False) -> IdentificationState:
        return IdentificationState(
            self.spec, self._samples, self.ekf.resets, self.ekf.recoveries, self._missed,
            self._latest, self.model(), self.best(), list(self._history) if history else [],
        )  # fmt: skip
