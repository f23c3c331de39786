"""Scene: the robot and the bones it holds; what the haptic loop and the X-ray scene take."""
import numpy as np
import pytest

import robossis as rb


def test_default_scene_is_the_bundled_scene(robot_scene):
    d = rb.default_scene()
    assert d.robot.name == robot_scene.robot.name
    np.testing.assert_allclose(d.robot.home_position, robot_scene.robot.home_position, atol=1e-15)
    assert d.bones.pair_count == robot_scene.bones.pair_count == 4
    assert rb.default_scene("tangent").robot.name == "robossis_tangent_axes"
    with pytest.raises(ValueError, match="layout"):
        rb.default_scene("diagonal")
    assert "2 proximal boxes" in repr(d)


def test_scene_from_parts_and_loop_access(robot, robot_scene):
    s = rb.Scene(robot, rb.BoneModel.default_femur())
    assert s.bones.pair_count == 4
    loop = rb.HapticLoop(s, rb.NullDevice(), rb.TeleopMapper(0.05, 1.0))
    assert loop.scene.bones.pair_count == 4
    np.testing.assert_allclose(loop.model.home_position, robot.home_position)
    with pytest.raises(TypeError):
        rb.HapticLoop(robot, rb.NullDevice(), rb.TeleopMapper(0.05, 1.0))  # the robot alone has no bones


def test_scene_loader_names_a_missing_bone_link():
    text = open(rb.default_robossis_urdf_path()).read()
    start = text.index('<link name="distal_bone">')
    text = text[:start] + text[text.index("</link>", start) + len("</link>"):]
    start = text.index('<joint name="distal_bone_mount"')
    text = text[:start] + text[text.index("</joint>", start) + len("</joint>"):]
    assert rb.load_robossis_from_string(text).name == "robossis"  # the robot needs no bones
    with pytest.raises(ValueError, match="distal_bone"):
        rb.load_robossis_scene_from_string(text)
    with pytest.raises(FileNotFoundError):
        rb.load_robossis_scene("/no/such/robossis.urdf")
