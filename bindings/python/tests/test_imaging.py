import numpy as np
import pytest

import robossis as rb


def test_projection_isocenter_and_magnification():
    c = rb.CArm(source_to_detector=1.0, source_to_isocenter=0.6, detector_size=0.3, pixels=512)
    u, v, depth = c.project([0, 0, 0])
    assert (u, v) == pytest.approx((256, 256), abs=1e-9) and depth == pytest.approx(0.6)
    assert c.magnification == pytest.approx(1.0 / 0.6)
    # A point 10 mm off the central ray at the isocenter plane lands SID/SOD * 10 mm away on the detector.
    d = 0.01 * np.cross(c.beam_direction, [1, 0, 0] if abs(c.beam_direction[0]) < 0.9 else [0, 1, 0])
    d *= 0.01 / np.linalg.norm(d)
    u2, v2, _ = c.project(d)
    pitch = 0.3 / 512
    assert np.hypot(u2 - 256, v2 - 256) * pitch == pytest.approx(0.01 / 0.6, rel=1e-9)


def test_single_box_center_pixel_beer_lambert():
    c = rb.CArm(pixels=64)
    c.set_view("ap")
    scene = rb.XrayScene()
    mu, half = 50.0, 0.02
    scene.add_box([0, 0, 0], np.eye(3), [half, half, half], mu)
    img = rb.render_fluoroscopy(scene, c)
    assert img.shape == (64, 64) and img.dtype == np.float32
    # The central ray crosses the cube along one axis (AP: beam along y): chord = 2 * half.
    center = img[31:33, 31:33].mean()
    assert center == pytest.approx(np.exp(-mu * 2 * half), rel=1e-3)
    assert img[0, 0] == pytest.approx(1.0) and np.all((img > 0) & (img <= 1))


def test_robossis_scene_and_png(tmp_path, robot):
    scene = rb.robossis_xray_scene(robot)
    assert len(scene) > 5
    c = rb.CArm(pixels=128)
    img = rb.render_fluoroscopy(scene, c)
    assert img.min() < 0.5 < img.max()
    p = tmp_path / "ap.png"
    rb.write_png(p, img, bit_depth=16)
    back = rb.read_png(p)
    np.testing.assert_allclose(back, img, atol=1.0 / 65535)
    with pytest.raises(ValueError, match="bit_depth"):
        rb.write_png(p, img, bit_depth=12)
    with pytest.raises(FileNotFoundError):
        rb.read_png(tmp_path / "missing.png")
    with pytest.raises(ValueError, match="mu"):
        rb.XrayScene().add_box([0, 0, 0], np.eye(3), [1, 1, 1], -1.0)
    with pytest.raises(ValueError, match="view"):
        c.set_view("oblique")
    with pytest.raises(ValueError, match="rotation"):
        rb.robossis_xray_scene(robot, rotation=2 * np.eye(3))
