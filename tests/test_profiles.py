"""Robot profiles load, differ as documented, and reject bad data with the field named."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from controlcore.errors import ConfigurationError, UnknownNameError
from controlcore.robots import available_profiles, load_description, load_profile
from controlcore.robots.profile import PROFILE_DIR, profile_from_file


def test_the_three_profiles_exist_with_their_control_rates() -> None:
    assert available_profiles() == ["panda", "ur5", "xarm7"]
    rates = {name: load_profile(name).control_rate_hz for name in available_profiles()}
    assert rates == {"ur5": 125.0, "panda": 1000.0, "xarm7": 250.0}


def test_unknown_profile_names_the_known_ones() -> None:
    with pytest.raises(UnknownNameError, match="unknown robot profile 'kuka'; known: panda, ur5"):
        load_profile("kuka")


def test_profile_with_mismatched_joint_lists_is_rejected(tmp_path: Path) -> None:
    data = yaml.safe_load((PROFILE_DIR / "ur5.yaml").read_text())
    data["joint_velocity_limits"] = [1.0, 1.0]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigurationError, match="joint_velocity_limits has 2 entries"):
        profile_from_file(path)


def test_gripper_links_are_dropped_from_the_panda_description() -> None:
    description = load_description(load_profile("panda"))
    assert "panda_leftfinger" not in description.urdf_xml
    assert "panda_link8" in description.link_names
    assert "package://" not in description.urdf_xml
