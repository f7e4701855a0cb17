"""One control tick, telemetry and run bookkeeping; usable without the server."""

from controlcore.runtime.run import RunRecord, RunStatus
from controlcore.runtime.runtime import Runtime
from controlcore.runtime.telemetry import Sample, TelemetryRing

__all__ = ["RunRecord", "RunStatus", "Runtime", "Sample", "TelemetryRing"]
