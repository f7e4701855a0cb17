"""The viser 3D view: robot meshes from the URDF, table, plate and target, updated from
telemetry at display rate by its own thread (never from inside the control tick). It shows;
it never commands."""

from __future__ import annotations

import io
import logging
import threading

import numpy as np
import viser
import yourdfpy
from viser.extras import ViserUrdf

from controlcore.robots.kinematics import quat_wxyz
from controlcore.sim.scene import LatchFixtureSpec
from server.remote import RemoteRuntime

log = logging.getLogger(__name__)


class SceneViewer:
    def __init__(self, runtime: RemoteRuntime, host: str, port: int, rate_hz: float = 30.0) -> None:
        self.runtime = runtime
        self.host = host
        self.port = port
        self.period = 1.0 / rate_hz
        self.server = viser.ViserServer(host=host, port=port, verbose=False)
        self.server.scene.set_up_direction("+z")
        urdf = yourdfpy.URDF.load(
            io.StringIO(runtime.description.urdf_xml), build_scene_graph=True, load_meshes=True
        )
        self.robot = ViserUrdf(self.server, urdf, root_node_name="/robot")
        self._add_cell()
        self.target = self.server.scene.add_frame(
            "/target", axes_length=0.08, axes_radius=0.004, visible=False
        )
        self.tcp = self.server.scene.add_frame("/tcp", axes_length=0.05, axes_radius=0.003)
        tool = runtime.profile.tool
        probe = tool.probe_length
        self.server.scene.add_cylinder(
            "/tcp/probe", radius=tool.radius, height=probe, color=(50, 50, 60),
            position=(0.0, 0.0, -2 * tool.tip[2] - probe / 2),
        )  # fmt: skip
        self.server.scene.add_box(
            "/tcp/tip", color=(230, 100, 30), dimensions=np.asarray(tool.tip) * 2.0,
            position=(0.0, 0.0, -tool.tip[2]),
        )  # fmt: skip
        self.server.gui.configure_theme(control_layout="collapsible", show_logo=False)
        self.server.initial_camera.position = (1.4, -1.1, 0.9)
        self.server.initial_camera.look_at = (0.35, 0.0, 0.2)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="taskbench-viewer", daemon=True)

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}"

    def _add_cell(self) -> None:
        spec = self.runtime.cell_spec
        table = spec.table
        self.server.scene.add_box(
            "/cell/table",
            color=(140, 115, 90),
            dimensions=np.asarray(table.half_extents) * 2.0,
            position=table.box_center,
        )
        plate = spec.plate
        self.plate = self.server.scene.add_box(
            "/cell/plate",
            color=(150, 165, 180),
            dimensions=(2 * plate.half_size, 2 * plate.half_size, plate.thickness),
            position=(plate.center[0], plate.center[1], plate.top_height - plate.thickness / 2),
        )

        for name, fixture in spec.fixtures().items():
            self._add_fixture(name, fixture)

    def _add_fixture(self, name: str, fixture: LatchFixtureSpec) -> None:
        frame = fixture.frame()
        wxyz = quat_wxyz(frame.rotation)
        group = self.server.scene.add_frame(f"/cell/{name}", show_axes=False, wxyz=wxyz,
                                            position=frame.translation)  # fmt: skip
        del group
        thickness, w = 0.008, fixture.width
        self.server.scene.add_box(
            f"/cell/{name}/rail", color=(190, 190, 180),
            dimensions=(w, fixture.length, thickness), position=(0.0, 0.0, -thickness / 2),
        )  # fmt: skip
        self.server.scene.add_box(
            f"/cell/{name}/stop", color=(170, 170, 160),
            dimensions=(fixture.stop_width, fixture.length, fixture.stop_height),
            position=(w / 2 - fixture.stop_width / 2, 0.0, fixture.stop_height / 2),
        )  # fmt: skip
        self.server.scene.add_box(
            f"/cell/{name}/lip", color=(170, 170, 160),
            dimensions=(fixture.lip_length, fixture.length, 0.003),
            position=(w / 2 - fixture.stop_width - fixture.lip_length / 2, 0.0,
                      fixture.lip_gap + 0.0015),
        )  # fmt: skip

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(2.0)
        self.server.stop()

    def _run(self) -> None:
        while not self._stop.wait(self.period):
            try:
                self.update()
            except Exception:  # a display glitch must not end the view
                log.exception("3D view update failed")

    def update(self) -> None:
        sample = self.runtime.telemetry.latest()
        if sample is None:
            return
        self.robot.update_cfg(sample.q_true)
        self.tcp.position = sample.tcp_position
        self.tcp.wxyz = quat_wxyz(sample.tcp_rotation)
        target = self.runtime.active_target()
        if target is None:
            self.target.visible = False
        else:
            self.target.position = target.translation
            self.target.wxyz = quat_wxyz(target.rotation)
            self.target.visible = True
        plate = self.runtime.cell_spec.plate
        self.plate.position = (
            plate.center[0],
            plate.center[1],
            plate.top_height - plate.thickness / 2 - sample.plate_deflection,
        )
