"""The synthesis service's ``ControllerStore`` on the database: results are kept in the
``synthesized_controllers`` table with the robot and axis they were made for."""

from __future__ import annotations

from collections.abc import Callable

from controlcore.synthesis.result import SynthesisResult
from server.store.artifacts import ArtifactStore


class DatabaseControllerStore:
    """``controlcore.synthesis.store.ControllerStore`` for one robot and axis::

    SynthesisService(DatabaseControllerStore(data.store.controllers, "ur5", "z"))

    ``robot`` may be a callable that names the cell's current robot (the cell can change).
    """

    def __init__(
        self, controllers: ArtifactStore, robot: str | Callable[[], str], axis: str
    ) -> None:
        self.controllers = controllers
        self._robot = robot
        self.axis = axis

    @property
    def robot(self) -> str:
        return self._robot if isinstance(self._robot, str) else self._robot()

    def save(self, result: SynthesisResult, controller_id: str | None = None) -> str:
        metadata = {"control_rate_hz": result.control_rate_hz, "delta": result.delta}
        stored = self.controllers.put(self.robot, self.axis, result.to_dict(), metadata,
                                      controller_id)  # fmt: skip
        return stored.id

    def load(self, controller_id: str) -> SynthesisResult:
        """UnknownNameError for an unknown id."""
        return SynthesisResult.from_dict(self.controllers.get(controller_id).data)

    def list(self) -> list[str]:
        """Ids of this robot's and axis's controllers."""
        found = self.controllers.find(self.robot, self.axis, limit=100000)
        return sorted(a.id for a in found)
