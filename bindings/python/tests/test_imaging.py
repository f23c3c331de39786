import numpy as np
import pytest

import robossis as rb
from conftest import rodrigues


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


def test_robossis_scene_and_png(tmp_path, robot_scene):
    scene = rb.robossis_xray_scene(robot_scene)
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
        rb.robossis_xray_scene(robot_scene, rotation=2 * np.eye(3))


# ---- Closed-form references: the pinhole geometry of a C-arm and exact chords through primitives ---------

def carm_rays(pixels, sid, sod, size, centre, x_c, y_c, z_c):
    """Source point and ray directions (pixels, pixels, 3), source -> pixel centre on the detector, for a C-arm
    rotating about `centre` with detector axes x_c (u), y_c (v) and central ray z_c; row i = v, column j = u."""
    pitch = size / pixels
    source = centre - sod * z_c
    a = (np.arange(pixels) + 0.5 - pixels / 2) * pitch
    dv, du = np.meshgrid(a, a, indexing="ij")
    detector = centre + (sid - sod) * z_c + du[..., None] * x_c + dv[..., None] * y_c
    return source, detector - source


def interval_sphere(o, d, c, r):
    """Parameter interval [t0, t1] of the ray o + t d inside the ball |x - c| <= r (t0 > t1: missed)."""
    oc = o - c
    a, b, q = np.sum(d * d, -1), np.sum(oc * d, -1), np.sum(oc * oc, -1) - r * r
    disc = np.maximum(b * b - a * q, 0.0)
    hit = b * b - a * q > 0
    s = np.sqrt(disc)
    return np.where(hit, (-b - s) / a, 1.0), np.where(hit, (-b + s) / a, 0.0)


def interval_cylinder(o, d, c, axis, r, h):
    """Interval of the ray inside {|(x - c) . axis| <= h, distance to the axis line <= r}."""
    oc = o - c
    oa, da = oc @ axis, d @ axis
    op, dp = oc - oa[..., None] * axis, d - da[..., None] * axis
    a, b, q = np.sum(dp * dp, -1), np.sum(op * dp, -1), np.sum(op * op, -1) - r * r
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.sqrt(np.maximum(b * b - a * q, 0.0))
        t0 = np.where(a > 0, (-b - s) / a, np.where(q <= 0, -np.inf, 1.0))
        t1 = np.where(a > 0, (-b + s) / a, np.where(q <= 0, np.inf, 0.0))
        t0 = np.where((a > 0) & (b * b - a * q <= 0), 1.0, t0)
        t1 = np.where((a > 0) & (b * b - a * q <= 0), 0.0, t1)
        z0, z1 = (-h - oa) / da, (h - oa) / da
    zlo = np.where(da != 0, np.minimum(z0, z1), np.where(np.abs(oa) <= h, -np.inf, 1.0))
    zhi = np.where(da != 0, np.maximum(z0, z1), np.where(np.abs(oa) <= h, np.inf, 0.0))
    return np.maximum(t0, zlo), np.minimum(t1, zhi)


def chord(o, d, interval):
    t0, t1 = interval
    return np.maximum(t1 - t0, 0.0) * np.linalg.norm(d, axis=-1)


def capsule_chord(o, d, c, axis, r, h):
    # A capsule is convex: the ray's interval inside it is the hull of the intervals inside its three parts.
    parts = [interval_cylinder(o, d, c, axis, r, h), interval_sphere(o, d, c + h * axis, r),
             interval_sphere(o, d, c - h * axis, r)]
    lo = np.min([np.where(t0 <= t1, t0, np.inf) for t0, t1 in parts], axis=0)
    hi = np.max([np.where(t0 <= t1, t1, -np.inf) for t0, t1 in parts], axis=0)
    return chord(o, d, (lo, hi))


def ellipsoid_chord(o, d, c, R, radii):
    # In the frame x' = diag(1/radii) R^T (x - c) the ellipsoid is the unit ball; t is unchanged by that map.
    ol, dl = ((o - c) @ R) / radii, (d @ R) / radii
    return chord(o, d, interval_sphere(ol, dl, np.zeros(3), 1.0))


def optical_depth(img):
    return -np.log(img.astype(np.float64))


AP_AXES = (np.array([-1.0, 0, 0]), np.array([0, 0, 1.0]), np.array([0, 1.0, 0]))  # x_C, y_C, z_C in {W}


def test_cylinder_capsule_ellipsoid_chords_and_set_mu_set_pose():
    n, sid, sod, size = 41, 1.0, 0.6, 0.3
    c = rb.CArm(sid, sod, size, n)
    o, d = carm_rays(n, sid, sod, size, np.zeros(3), *AP_AXES)
    R_cyl = rodrigues([0.4, 0.0, 0.3])        # axis tilted out of the image plane and across it
    R_cap = rodrigues([np.pi / 2 - 0.2, 0, 0])  # axis close to the beam: long chords through the caps
    R_ell = rodrigues([0.2, -0.5, 0.9])
    prims = [("cylinder", [-0.05, 0.0, 0.04], R_cyl, 0.015, 0.03, 40.0),
             ("capsule", [0.05, 0.01, 0.04], R_cap, 0.012, 0.02, 30.0),
             ("ellipsoid", [0.0, -0.01, -0.045], R_ell, [0.03, 0.02, 0.012], None, 60.0)]
    scene = rb.XrayScene()
    expected = []
    for kind, centre, R, a, b, mu in prims:
        centre = np.array(centre)
        if kind == "cylinder":
            assert scene.add_cylinder(centre, R, a, b, mu) == len(expected)
            expected.append(chord(o, d, interval_cylinder(o, d, centre, R[:, 2], a, b)))
        elif kind == "capsule":
            assert scene.add_capsule(centre, R, a, b, mu) == len(expected)
            expected.append(capsule_chord(o, d, centre, R[:, 2], a, b))
        else:
            assert scene.add_ellipsoid(centre, R, a, mu) == len(expected)
            expected.append(ellipsoid_chord(o, d, centre, R, np.array(a)))
    assert len(scene) == 3
    mus = np.array([p[-1] for p in prims])
    # The three are apart: every ray meets at most one, and each covers a good number of pixels.
    assert np.all(np.sum([e > 0 for e in expected], axis=0) <= 1)
    assert all(np.sum(e > 0.005) > 20 for e in expected)
    # Near the capsule's axis the chord approaches 2 (h + r): the caps count
    # (the cylinder part alone gives at most 2 h / cos(0.2) = 0.64 of that).
    assert expected[1].max() > 2 * (0.02 + 0.012) * 0.8

    def check(img, mus, expected):
        ref = np.sum([m * e for m, e in zip(mus, expected)], axis=0)
        np.testing.assert_allclose(optical_depth(img), ref, rtol=1e-5, atol=2e-5)

    check(rb.render_fluoroscopy(scene, c), mus, expected)
    scene.set_mu(0, 10.0)     # the cylinder 4x more transparent
    scene.set_mu(2, 0.0)      # the ellipsoid invisible
    check(rb.render_fluoroscopy(scene, c), [10.0, 30.0, 0.0], expected)
    # Move the capsule: its chords follow the new pose.
    centre, R = np.array([0.0, 0.0, 0.0]), rodrigues([0, 0.3, 0])
    scene.set_pose(1, centre, R)
    expected[1] = capsule_chord(o, d, centre, R[:, 2], 0.012, 0.02)
    check(rb.render_fluoroscopy(scene, c), [10.0, 30.0, 0.0], expected)
    with pytest.raises(ValueError, match="mu"):
        scene.set_mu(0, -1.0)
    with pytest.raises((ValueError, IndexError), match="3"):
        scene.set_mu(3, 1.0)


def test_cylinder_between_chord():
    n = 33
    c = rb.CArm(pixels=n)
    o, d = carm_rays(n, 1.0, 0.6, 0.3, np.zeros(3), *AP_AXES)
    p0, p1, r, mu = np.array([-0.04, -0.02, -0.03]), np.array([0.03, 0.02, 0.05]), 0.01, 25.0
    scene = rb.XrayScene()
    scene.add_cylinder_between(p0, p1, r, mu)
    axis = (p1 - p0) / np.linalg.norm(p1 - p0)
    ref = mu * chord(o, d, interval_cylinder(o, d, 0.5 * (p0 + p1), axis, r, 0.5 * np.linalg.norm(p1 - p0)))
    assert np.sum(ref > 0) > 30
    np.testing.assert_allclose(optical_depth(rb.render_fluoroscopy(scene, c)), ref, rtol=1e-5, atol=2e-5)


def pinhole(point, centre, x_c, y_c, z_c, sid, sod, size, pixels):
    """Pixel coordinates and depth of a point, by the pinhole model of a C-arm written out by hand."""
    p = np.asarray(point) - centre
    depth = p @ z_c + sod
    k = sid / (depth * size / pixels)
    return pixels / 2 + k * (p @ x_c), pixels / 2 + k * (p @ y_c), depth


def test_carm_setters_move_the_projection():
    sid, sod, size, n = 1.1, 0.7, 0.4, 256
    iso, shift = np.array([0.01, -0.02, 0.03]), np.array([0.005, 0.002, -0.004])
    c = rb.CArm(sid, sod, size, n)
    c.set_isocenter(iso)
    c.set_translation(shift)
    centre = iso + shift
    pts = [centre, centre + [0.02, -0.01, 0.03], [0.1, 0.05, -0.02]]
    # AP (default): beam along +y, u along -x, v along +z.
    ex, ey, ez = np.eye(3)
    np.testing.assert_allclose(c.source_position, centre - sod * ey, atol=1e-15)
    for p in pts:
        np.testing.assert_allclose(c.project(p), pinhole(p, centre, -ex, ez, ey, sid, sod, size, n), atol=1e-9)
    u, v, depth = c.project(centre + [0.02, 0, 0])  # 20 mm along -u at the rotation centre: magnified SID/SOD
    assert (u, v, depth) == pytest.approx((n / 2 - 0.02 * sid / sod / (size / n), n / 2, sod), abs=1e-9)
    # Lateral: orbital +90 deg about z, beam along -x from a source on the +x side, u along -y.
    c.set_angles(np.pi / 2, 0.0)
    assert c.orbital == pytest.approx(np.pi / 2) and c.angular == 0.0
    np.testing.assert_allclose(c.beam_direction, -ex, atol=1e-15)
    np.testing.assert_allclose(c.source_position, centre + sod * ex, atol=1e-15)
    for p in pts:
        np.testing.assert_allclose(c.project(p), pinhole(p, centre, -ey, ez, -ex, sid, sod, size, n), atol=1e-9)
    # Angular tilt a about x at orbital 0: the beam turns from +y toward +z, v from +z toward -y.
    a = 0.3
    c.set_angles(0.0, a)
    z_c, y_c = np.array([0, np.cos(a), np.sin(a)]), np.array([0, -np.sin(a), np.cos(a)])
    np.testing.assert_allclose(c.beam_direction, z_c, atol=1e-15)
    np.testing.assert_allclose(c.source_position, centre - sod * z_c, atol=1e-15)
    for p in pts:
        np.testing.assert_allclose(c.project(p), pinhole(p, centre, -ex, y_c, z_c, sid, sod, size, n), atol=1e-9)
    # set_view resets both angles.
    c.set_view("ap")
    assert c.orbital == 0.0 and c.angular == 0.0
    with pytest.raises(ValueError, match="isocenter"):
        c.set_isocenter([0, float("nan"), 0])
    with pytest.raises(ValueError, match="translation"):
        c.set_translation([float("inf"), 0, 0])
    with pytest.raises(ValueError, match="orbital"):
        c.set_angles(float("nan"), 0.0)


def test_render_follows_isocenter_translation_and_angles():
    # A ball at the rotation centre of a translated, tilted C-arm: chord 2 sqrt(r^2 - b^2) for a ray passing at
    # distance b from the centre, whatever the angles.
    n, sid, sod, size, r, mu = 31, 1.0, 0.6, 0.3, 0.02, 50.0
    iso, shift = np.array([0.03, 0.01, -0.02]), np.array([-0.01, 0.004, 0.006])
    centre = iso + shift
    scene = rb.XrayScene()
    scene.add_ellipsoid(centre, np.eye(3), [r, r, r], mu)
    c = rb.CArm(sid, sod, size, n, isocenter=iso)
    c.set_translation(shift)
    for o_, a_ in ((0.0, 0.0), (np.pi / 2, 0.0), (0.4, -0.25)):
        c.set_angles(o_, a_)
        # Detector axes Rx(a) Rz(o) applied to the AP axes (-x, z, y), multiplied out by hand.
        x_c = np.array([-np.cos(o_), -np.sin(o_) * np.cos(a_), -np.sin(o_) * np.sin(a_)])
        y_c = np.array([0.0, -np.sin(a_), np.cos(a_)])
        z_c = np.array([-np.sin(o_), np.cos(o_) * np.cos(a_), np.cos(o_) * np.sin(a_)])
        np.testing.assert_allclose(c.beam_direction, z_c, atol=1e-15)
        np.testing.assert_allclose(c.source_position, centre - sod * z_c, atol=1e-15)
        img = rb.render_fluoroscopy(scene, c)
        o, d = carm_rays(n, sid, sod, size, centre, x_c, y_c, z_c)
        ref = mu * chord(o, d, interval_sphere(o, d, centre, r))
        assert img[n // 2, n // 2] == pytest.approx(np.exp(-mu * 2 * r), rel=1e-5)  # the central ray: a diameter
        np.testing.assert_allclose(optical_depth(img), ref, rtol=1e-5, atol=2e-5)
        assert np.sum(ref > 0) > 9
