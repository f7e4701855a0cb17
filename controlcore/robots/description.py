"""URDF loading: one processed description feeds Pinocchio, MuJoCo and the 3D view alike."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache
from importlib import metadata
from pathlib import Path

from controlcore.errors import RobotDescriptionError, UnknownNameError
from controlcore.robots.profile import RobotProfile

_PACKAGE_PREFIX = "package://"


@dataclass(frozen=True)
class RobotDescription:
    """A URDF with the gripper links removed and every mesh path absolute."""

    name: str
    urdf_xml: str
    link_names: tuple[str, ...]


@cache
def share_dir() -> Path:
    """The ``share`` folder of the installed ``example-robot-data`` package."""
    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError as exc:
        raise RobotDescriptionError("the example-robot-data package is not installed") from exc
    path = Path(str(dist.locate_file("cmeel.prefix/share")))
    if not (path / "example-robot-data").is_dir():
        raise RobotDescriptionError(f"example-robot-data has no share folder at {path}")
    return path


def resolve_package_uri(uri: str) -> Path:
    """``package://example-robot-data/robots/...`` -> absolute path of the file."""
    if not uri.startswith(_PACKAGE_PREFIX):
        return Path(uri)
    path = share_dir() / uri[len(_PACKAGE_PREFIX) :]
    if not path.is_file():
        raise RobotDescriptionError(f"mesh {uri} not found at {path}")
    return path


def _descendants(root: ET.Element, links: set[str]) -> set[str]:
    """The links in ``links`` and every link below them in the kinematic tree."""
    children: dict[str, list[str]] = {}
    for joint in root.findall("joint"):
        parent, child = joint.find("parent"), joint.find("child")
        if parent is not None and child is not None:
            children.setdefault(parent.get("link", ""), []).append(child.get("link", ""))
    out, stack = set(), list(links)
    while stack:
        link = stack.pop()
        if link not in out:
            out.add(link)
            stack.extend(children.get(link, []))
    return out


def load_description(profile: RobotProfile) -> RobotDescription:
    """Read the profile's URDF, drop the profile's ``drop_links`` and resolve mesh paths."""
    path = share_dir() / "example-robot-data" / profile.urdf
    if not path.is_file():
        raise RobotDescriptionError(f"URDF {profile.urdf} not found in example-robot-data")
    root = ET.parse(path).getroot()
    link_names = [link.get("name", "") for link in root.findall("link")]
    for name in profile.drop_links:
        if name not in link_names:
            raise UnknownNameError("link in drop_links", name, link_names)
    dropped = _descendants(root, set(profile.drop_links))
    for link in root.findall("link"):
        if link.get("name") in dropped:
            root.remove(link)
    for joint in root.findall("joint"):
        child = joint.find("child")
        if child is not None and child.get("link") in dropped:
            root.remove(joint)
    for tag in ("transmission", "gazebo"):
        for element in root.findall(tag):
            root.remove(element)
    for mesh in root.iter("mesh"):
        mesh.set("filename", str(resolve_package_uri(mesh.get("filename", ""))))
    kept = tuple(n for n in link_names if n not in dropped)
    if profile.flange_frame not in kept:
        raise UnknownNameError("flange frame", profile.flange_frame, kept)
    return RobotDescription(profile.name, ET.tostring(root, encoding="unicode"), kept)
