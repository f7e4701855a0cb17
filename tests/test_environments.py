"""The compliant plates have the stiffness they claim: the F/T sensor's force over the plate's
deflection, pressed slowly, gives the nominal stiffness within 5 %."""

from __future__ import annotations

import numpy as np
import pytest

from controlcore.runtime import RunStatus, Runtime
from controlcore.sim.scene import CellSpec, PlateSpec
from controlcore.skills.document import ProgramDocument

PLATES = (260.0, 10800.0, 18200.0, 25584.0, 54600.0)  # [N/m]


@pytest.mark.parametrize("stiffness", PLATES)
def test_force_over_deflection_matches_the_nominal_stiffness(stiffness: float) -> None:
    speed = min(20.0 / (stiffness * 2.0), 0.01)  # [m/s] about 20 N in 2 s (or 1 cm/s)
    ramp = {
        "name": "ramp",
        "kind": "concurrency",
        "children": [
            {"skill": "move", "values": {"axis": "-z", "speed": speed}},
            {"skill": "hold_pose", "priority": 1},
        ],
        "monitors": [{"kind": "duration", "event": "t", "seconds": 2.0}],
        "ends_on": ["t"],
    }
    job = {"name": "job", "kind": "sequence", "children": [
        {"skill": "move_to", "values": {"position": [0.45, 0.0, 0.27]}},
        {"skill": "move_into_contact", "values": {"direction": "-z", "speed": 0.005,
                                                  "contact_force": 1.0}},
        {"skill": "ramp"}]}  # fmt: skip
    doc = ProgramDocument.model_validate({"name": "k", "skills": [ramp, job],
                                          "root": {"skill": "job"}})  # fmt: skip
    runtime = Runtime("ur5", CellSpec(plate=PlateSpec(stiffness=stiffness, top_height=0.25)))
    record = runtime.run_until_finished(runtime.submit(doc).id, 60.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    rows, _ = runtime.telemetry.since(0)
    start = next(e["t"] for e in record.events if e["event"] == "contact") + record.started_at
    ramp_rows = rows[rows["t"] > start + 0.3]  # past the contact transient
    gravity = runtime.tool_gravity
    force = np.array([-(r["tcp_rotation"] @ gravity.contact(r["wrench"], r["tcp_rotation"])[:3])[2]
                      for r in ramp_rows])  # fmt: skip  # [N] downwards on the plate
    # the measured sample is feedback-delayed; the deflection is the simulator's at that time
    delay = runtime.profile.feedback_delay_cycles
    deflection = rows["plate_deflection"][np.flatnonzero(rows["t"] > start + 0.3) - delay]
    slope = np.polyfit(deflection, -force, 1)[0]  # [N/m]
    assert slope == pytest.approx(stiffness, rel=0.05)
