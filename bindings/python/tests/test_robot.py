import numpy as np
import pytest

import robossis as rb
from conftest import random_rotations, rodrigues


def random_poses(robot, rng, n, dp=0.03, da=0.15):
    P = robot.home_position + rng.uniform(-dp, dp, size=(n, 3))
    R = np.stack([rodrigues(rng.uniform(-da, da, size=3)) @ robot.home_rotation for _ in range(n)])
    return P, R


def test_model_properties(robot):
    assert robot.base_anchors.shape == (3, 3) and robot.platform_anchors.shape == (3, 3)
    np.testing.assert_allclose(robot.home_position, [0, 0, 0.25])
    assert robot.length_limits.shape == (3, 2)
    assert "RobossisModel" in repr(robot)


def test_leg_lengths_independent(robot, rng):
    P, R = random_poses(robot, rng, 200)
    A, b = robot.base_anchors, robot.platform_anchors
    for k in range(200):
        r = robot.ik(P[k], R[k])
        expected = np.linalg.norm(P[k] + (R[k] @ b.T).T - A, axis=1)
        np.testing.assert_allclose(r.lengths, expected, atol=1e-14)


def test_ik_fk_round_trip(robot, rng):
    P, R = random_poses(robot, rng, 500)
    n_ok = 0
    for k in range(500):
        r = robot.ik(P[k], R[k])
        if not r.ok:
            continue
        n_ok += 1
        f = robot.fk(r.lengths, r.angles, seed=r.passive_angles)
        assert f.ok, f
        np.testing.assert_allclose(f.position, P[k], atol=1e-9)
        assert np.linalg.norm(rb.so3_log(f.rotation.T @ R[k])) < 1e-9
        f0 = robot.fk(r.lengths, r.angles)  # cold start from zeros: the home branch
        np.testing.assert_allclose(f0.position, P[k], atol=1e-9)
    assert n_ok > 400


def test_ik_batch_equals_per_item(robot, rng):
    P, R = random_poses(robot, rng, 1000, dp=0.08, da=0.5)
    ok, L, A = robot.ik_batch(P, R)
    ok2, L2, A2, Y = robot.ik_batch(P, R, passive=True)
    assert ok.dtype == bool and L.shape == (1000, 3) and A.shape == (1000, 3)
    assert 0 < ok.sum() < 1000
    for k in range(1000):
        r = robot.ik(P[k], R[k])
        assert r.ok == ok[k] == ok2[k]
        np.testing.assert_array_equal(r.lengths, L[k])
        np.testing.assert_array_equal(r.angles, A[k])
        np.testing.assert_array_equal(r.passive_angles, Y[k])


def test_fk_batch_equals_per_item(robot, rng):
    P, R = random_poses(robot, rng, 100)
    ok, L, A = robot.ik_batch(P, R)
    okf, Pf, Rf = robot.fk_batch(L, A)
    for k in range(100):
        f = robot.fk(L[k], A[k])
        assert f.ok == okf[k]
        np.testing.assert_array_equal(f.position, Pf[k])
        np.testing.assert_array_equal(f.rotation, Rf[k])


def test_jacobian_central_differences(robot, rng):
    P, R = random_poses(robot, rng, 20)
    h = 1e-6
    for k in range(20):
        J = robot.jacobian(P[k], R[k])
        Jfd = np.zeros((6, 6))
        for j in range(6):
            t = np.zeros(6)
            t[j] = h
            Pp, Pm = P[k] + t[:3], P[k] - t[:3]
            Rp, Rm = rodrigues(t[3:]) @ R[k], rodrigues(-t[3:]) @ R[k]
            qp, qm = robot.ik(Pp, Rp).q, robot.ik(Pm, Rm).q
            Jfd[:, j] = (qp - qm) / (2 * h)
        np.testing.assert_allclose(J, Jfd, atol=1e-6)


def test_statics_virtual_work(robot, rng):
    P, R = random_poses(robot, rng, 10)
    for k in range(10):
        tau = rng.normal(size=6)
        w = robot.wrench_from_efforts(P[k], R[k], tau)
        t = rng.normal(size=6)
        J = robot.jacobian(P[k], R[k])
        assert tau @ (J @ t) == pytest.approx(w @ t, rel=1e-12, abs=1e-12)
        tau2, ok = robot.efforts_from_wrench(P[k], R[k], w)
        assert ok
        np.testing.assert_allclose(tau2, tau, atol=1e-9)
        tau3, ok3 = robot.efforts_from_wrench(P[k], R[k], rb.Wrench.from_vector(w))
        assert ok3
        np.testing.assert_array_equal(tau3, tau2)


def test_wrench_from_efforts_refuses_an_overflowing_product(robot):
    p, R = robot.home_position, robot.home_rotation
    with pytest.raises(ValueError, match=r"efforts = .*overflow"):
        robot.wrench_from_efforts(p, R, [1e308] * 6)


def test_conditioning_home_regular_tangent_singular(robot):
    c = robot.conditioning(robot.home_position, robot.home_rotation)
    assert not c.singular and c.condition == pytest.approx(c.sigma_max / c.sigma_min)
    tangent = rb.make_robossis_model("tangent")
    assert tangent.is_singular(tangent.home_position, tangent.home_rotation)


def joint_limit_margin(robot, r, P, R):
    """Smallest distance of any joint of the IK result r at (P, R) to its limit (negative: violated); the leg
    lengths recomputed from the anchors (d_i = |P + R b_i - A_i|)."""
    d = np.linalg.norm(P + (R @ robot.platform_anchors.T).T - robot.base_anchors, axis=1)
    margins = [d - robot.length_limits[:, 0], robot.length_limits[:, 1] - d,
               r.angles - robot.active_limits[:, 0], robot.active_limits[:, 1] - r.angles,
               r.passive_angles - robot.passive_limits[:, 0], robot.passive_limits[:, 1] - r.passive_angles,
               robot.cone_limits - r.cone_angles]
    return np.min(margins)


def test_workspace_report_bounds_are_joint_limits(robot):
    rep = robot.workspace_report(samples=2000)
    assert rep.home_reachable and rep.samples == 2000
    assert np.all(rep.lower < 0) and np.all(rep.upper > 0)
    # Every one of the 12 extents ends at a joint limit inside the search box (0.5 m, pi rad): just inside it
    # the pose is reachable, 1e-4 beyond it is not, and at the extent some joint sits on its limit.
    for axis in range(6):
        cap = 0.5 if axis < 3 else np.pi
        for sign, bound in ((1, rep.upper[axis]), (-1, rep.lower[axis])):
            assert 0.01 < abs(bound) < cap - 0.01, (axis, bound)
            off = np.zeros(6)
            off[axis] = bound * 0.99
            X = robot.workspace_pose(off)
            assert robot.reachable(X.position, X.rotation), (axis, bound)
            off[axis] = bound
            X = robot.workspace_pose(off)
            r = robot.ik(X.position, X.rotation)
            assert r.ok and joint_limit_margin(robot, r, X.position, X.rotation) == pytest.approx(0, abs=1e-6), (axis, bound)
            off[axis] = bound + sign * 1e-4
            X = robot.workspace_pose(off)
            r = robot.ik(X.position, X.rotation)
            assert not r.ok and not robot.reachable(X.position, X.rotation), (axis, bound)
            assert joint_limit_margin(robot, r, X.position, X.rotation) < 0, (axis, bound)


def test_assembly_modes_contain_true_pose(robot, rng):
    P, R = random_poses(robot, rng, 3)
    for k in range(3):
        r = robot.ik(P[k], R[k])
        modes, current = robot.assembly_modes(r.lengths, r.angles, reference=r.passive_angles, samples=1024)
        assert 1 <= len(modes) <= 16 and current >= 0
        np.testing.assert_allclose(modes[current].position, P[k], atol=1e-8)


def edit_joint(text, joint, old, new):
    """The URDF text with `old` replaced by `new` inside the element <joint name="joint"> (exactly once)."""
    start = text.index(f'<joint name="{joint}"')
    end = text.index("</joint>", start)
    block = text[start:end]
    assert block.count(old) == 1, (joint, old)
    return text[:start] + block.replace(old, new) + text[end:]


def vertical_pose_reachable(model, z):
    # R = I, P = (0, 0, z): every b_i is straight above A_i (same ring radius and angle), so d_i = z.
    r = model.ik([0, 0, z], np.eye(3))
    if r.ok:
        np.testing.assert_allclose(r.lengths, [z, z, z], atol=1e-14)
    return r


def test_urdf_edit_leg_stroke_propagates(tmp_path):
    text = open(rb.default_robossis_urdf_path()).read()
    edited = edit_joint(text, "leg1_d", 'upper="0.33"', 'upper="0.30"')
    p = tmp_path / "short_leg1.urdf"
    p.write_text(edited)
    default = rb.load_robossis_from_string(text)
    for m in (rb.load_robossis_from_string(edited), rb.load_robossis(p)):
        np.testing.assert_array_equal(m.length_limits, [[0.18, 0.30], [0.18, 0.33], [0.18, 0.33]])
        np.testing.assert_array_equal(m.base_anchors, default.base_anchors)
        # z = 0.31 m: d = 0.31 fits the default 0.33 stroke, not leg 1's 0.30.
        assert vertical_pose_reachable(default, 0.31).ok
        r = vertical_pose_reachable(m, 0.31)
        assert not r.ok and r.failed_leg == 0
        assert vertical_pose_reachable(m, 0.29).ok
        # Straight up from home (z0 = 0.25 m) the stroke is what ends the z range: 0.33 - z0 -> 0.30 - z0; the
        # downward range (0.18 - z0) stays.
        rd, re = default.workspace_report(samples=1), m.workspace_report(samples=1)
        assert rd.upper[2] == pytest.approx(0.33 - 0.25, abs=1e-6)
        assert re.upper[2] == pytest.approx(0.30 - 0.25, abs=1e-6)
        assert re.lower[2] == pytest.approx(rd.lower[2], abs=1e-9) == pytest.approx(0.18 - 0.25, abs=1e-6)


def test_urdf_edit_ring_radius_propagates(tmp_path):
    text = open(rb.default_robossis_urdf_path()).read()
    edited = edit_joint(text, "ring_anchor1_mount", 'xyz="0.15 0 0"', 'xyz="0.14 0 0"')
    p = tmp_path / "ring.urdf"
    p.write_text(edited)
    for m in (rb.load_robossis_from_string(edited), rb.load_robossis(p)):
        np.testing.assert_allclose(m.platform_anchors[0], [0.14, 0, 0], atol=1e-15)
        np.testing.assert_allclose(m.base_anchors[0], [0.15, 0, 0], atol=1e-15)
        np.testing.assert_allclose(m.home_position, [0, 0, 0.25])
        # At home leg 1 now leans 10 mm inward over 250 mm of height: d_1 = hypot(0.01, 0.25); legs 2, 3 vertical.
        r = m.ik(m.home_position, m.home_rotation)
        assert r.ok
        np.testing.assert_allclose(r.lengths, [np.hypot(0.01, 0.25), 0.25, 0.25], atol=1e-14)


def test_ik_spherical_centres_cone_angles_and_leg_excess(robot, rng):
    P, R = random_poses(robot, rng, 50)
    for k in range(50):
        r = robot.ik(P[k], R[k])
        np.testing.assert_allclose(r.spherical_centers, P[k] + (R[k] @ robot.platform_anchors.T).T, atol=1e-15)
    # A sideways shift x from home with R = I tilts every leg by atan(x / z0) in the x-z plane: leg 2 about its
    # radial (actuated) axis, legs 1 and 3 about their tangent (passive) axes; the socket stays vertical, so the
    # cone angle is the tilt as well.
    z0 = robot.home_position[2]
    for x in (0.05, 0.1, 0.15):
        r = robot.ik([x, 0, z0], np.eye(3))
        tilt = np.arctan2(x, z0)
        assert r.ok
        np.testing.assert_allclose(r.cone_angles, tilt, atol=1e-12)
        np.testing.assert_allclose(np.abs(r.angles[1]), tilt, atol=1e-12)
        np.testing.assert_allclose(np.abs(r.passive_angles[[0, 2]]), tilt, atol=1e-12)
        np.testing.assert_allclose(r.lengths, np.hypot(x, z0), atol=1e-15)
    # 200 mm sideways: 38.66 deg, past the 35 deg swing limits by the difference; 100 mm up: 20 mm past the stroke.
    r = robot.ik([0.2, 0, z0], np.eye(3))
    excess = np.arctan2(0.2, z0) - robot.active_limits[0, 1]
    assert not r.ok and r.status == "joint limit" and r.failed_leg == 0
    assert r.legs == [("passive psi", pytest.approx(excess, abs=1e-12)), ("active theta", pytest.approx(excess, abs=1e-12)),
                      ("passive psi", pytest.approx(excess, abs=1e-12))]
    r = robot.ik([0, 0, 0.35], np.eye(3))
    assert [name for name, _ in r.legs] == ["length d"] * 3
    np.testing.assert_allclose([e for _, e in r.legs], 0.35 - robot.length_limits[:, 1], atol=1e-15)


def test_fk_residual_seed_distance_and_centres(robot, rng):
    P, R = random_poses(robot, rng, 20)
    b = robot.platform_anchors
    l = np.linalg.norm(b[:, None, :] - b[None, :, :], axis=2)  # rigid ring: |B_i - B_j| = |b_i - b_j|
    for k in range(20):
        r = robot.ik(P[k], R[k])
        seed = r.passive_angles + [0.02, -0.01, 0.005]
        f = robot.fk(r.lengths, r.angles, seed=seed)
        assert f.ok and f.status == "converged" and f.iterations >= 1
        np.testing.assert_allclose(f.spherical_centers, f.position + (f.rotation @ b.T).T, atol=1e-12)
        B = f.spherical_centers
        assert f.residual == pytest.approx(np.max(np.abs(np.linalg.norm(B[:, None] - B[None, :], axis=2) - l)), abs=1e-15)
        assert f.residual < 1e-10
        assert f.seed_distance == pytest.approx(np.max(np.abs(f.passive_angles - seed)), abs=1e-12)
        assert f.seed_distance == pytest.approx(0.02, abs=1e-9)
        assert [name for name, _ in f.legs] == ["none"] * 3


def test_workspace_reachable_fraction_by_independent_sampling(robot):
    rep = robot.workspace_report(samples=20000, seed=7)
    assert rep.reachable == round(rep.reachable_fraction * rep.samples)
    # Our own uniform samples of the same 6-D box, through ik_batch: the same fraction within 4 standard errors.
    rng = np.random.default_rng(99)
    n = 20000
    off = rng.uniform(rep.lower, rep.upper, size=(n, 6))
    P = robot.home_position + off[:, :3]
    R = np.stack([rodrigues(w) @ robot.home_rotation for w in off[:, 3:]])
    ok, _, _ = robot.ik_batch(P, R)
    p = ok.mean()
    se = np.sqrt(2 * p * (1 - p) / n)
    assert 0.01 < p < 0.5 and abs(rep.reachable_fraction - p) < 4 * se


def test_conditioning_is_the_svd_of_the_homogeneous_jacobian(robot, rng):
    # J_h: the theta rows of J times d_i (m/rad -> unitless) and the w columns over L_c = R_p, the mean |b_i|.
    L = robot.characteristic_length
    assert L == pytest.approx(np.mean(np.linalg.norm(robot.platform_anchors, axis=1)), abs=1e-15)
    P, R = random_poses(robot, rng, 20, dp=0.05, da=0.3)
    for k in range(20):
        r = robot.ik(P[k], R[k])
        if not r.ok:
            continue
        Jh = robot.jacobian(P[k], R[k]).copy()
        Jh[[1, 3, 5], :] *= r.lengths[:, None]
        Jh[:, 3:] /= L
        sv = np.linalg.svd(Jh, compute_uv=False)
        c = robot.conditioning(P[k], R[k])
        assert c.sigma_max == pytest.approx(sv[0], rel=1e-10) and c.sigma_min == pytest.approx(sv[-1], rel=1e-10)
        assert c.condition == pytest.approx(sv[0] / sv[-1], rel=1e-10) and not c.singular
