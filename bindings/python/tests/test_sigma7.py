import numpy as np
import pytest

import robossis as rb
from conftest import rodrigues


def random_points(rng, n, r=0.05):
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return d * r * rng.uniform(0, 1, size=(n, 1)) ** (1 / 3)


def test_delta_ik_fk_round_trip(sigma7, rng):
    for p in random_points(rng, 2000):
        ik = sigma7.delta_ik(p)
        assert ik.ok, (p, ik)
        fk = sigma7.delta_fk(ik.angles)
        assert fk.ok
        np.testing.assert_allclose(fk.position, p, atol=1e-12)


def test_delta_jacobian_central_differences(sigma7, rng):
    h = 1e-6
    for p in random_points(rng, 30):
        q = sigma7.delta_ik(p).angles
        J = sigma7.delta_jacobian(q)
        Jfd = np.column_stack([(sigma7.delta_fk(q + h * e).position - sigma7.delta_fk(q - h * e).position) / (2 * h)
                               for e in np.eye(3)])
        np.testing.assert_allclose(J, Jfd, atol=1e-7)
        F = rng.normal(size=3)
        np.testing.assert_allclose(sigma7.delta_joint_torques(q, F).torques, J.T @ F, atol=1e-12)


def test_wrist_round_trip(sigma7, rng):
    for _ in range(500):
        q = rng.uniform(-0.8, 0.8, size=3)
        R = sigma7.wrist_fk(q)
        assert rb.is_rotation(R)
        np.testing.assert_allclose(sigma7.wrist_ik(R), q, atol=1e-10)


def test_gripper_past_the_stops_is_clamped_and_says_so(sigma7):
    lo, hi = sigma7.grasp_range
    inside = sigma7.joints_from_state([0, 0, 0], np.eye(3), gripper_angle=0.5 * (lo + hi))
    assert inside.gripper_status == "ok" and inside.joints[6] == 0.5 * (lo + hi)
    for g, stop in ((10.0, hi), (-10.0, lo)):
        j = sigma7.joints_from_state([0, 0, 0], np.eye(3), gripper_angle=g)
        assert j.ok  # the arm and the wrist reach the pose
        assert j.gripper_status == "clamped to the hand's range"
        assert j.joints[6] == stop
        assert "clamped" in repr(j)


def test_state_joints_round_trip(sigma7, rng):
    for p in random_points(rng, 100, r=0.04):
        R = rodrigues(rng.uniform(-0.5, 0.5, size=3))
        j = sigma7.joints_from_state(p, R, gripper_angle=0.2)
        assert j.ok and j.joints.shape == (7,)
        s = sigma7.state_from_joints(j.joints)
        assert s.ok
        np.testing.assert_allclose(s.position, p, atol=1e-12)
        np.testing.assert_allclose(s.rotation, R, atol=1e-10)
        assert s.gripper_angle == 0.2 and s.gripper_gap == pytest.approx(sigma7.grasp_gap(0.2))


def test_unreachable_gives_status_not_nan(sigma7):
    ik = sigma7.delta_ik([0.5, 0, 0])
    assert not ik.ok and np.all(np.isfinite(ik.angles)) and ik.arm >= 0


def test_mirror_handedness(sigma7):
    left = sigma7.mirrored()
    assert {sigma7.handedness, left.handedness} == {"right", "left"}
    q = np.array([0.3, 0.4, 0.5])
    np.testing.assert_allclose(left.delta_fk(q).position, np.diag([1, -1, 1]) @ sigma7.delta_fk(q).position, atol=1e-12)


def test_wrist_jacobian_central_differences(sigma7, rng):
    # omega^ = dR/dt R^T in {D}: the skew part of R(q + h e_j) R(q - h e_j)^T over 2 h is column j.
    h = 1e-6
    for _ in range(30):
        q = rng.uniform(-0.8, 0.8, size=3)
        J = sigma7.wrist_jacobian(q)
        assert J.shape == (3, 3)
        cols = []
        for e in np.eye(3):
            dR = sigma7.wrist_fk(q + h * e) @ sigma7.wrist_fk(q - h * e).T
            S = 0.5 * (dR - dR.T)
            cols.append(np.array([S[2, 1], S[0, 2], S[1, 0]]) / (2 * h))
        np.testing.assert_allclose(J, np.column_stack(cols), atol=1e-8)
        # Revolute joints: every column is a unit axis.
        np.testing.assert_allclose(np.linalg.norm(J, axis=0), 1.0, atol=1e-12)


def delta_loop(geometry, q, p_dev):
    """The delta's loop vectors s_i = p + r_E e_i - E_i(q_i) in the delta frame (p = M^T p_dev + c0 with the URDF's
    M = Ry(-90 deg), c0 = (0, 0, -0.15) m), the elbows E_i = (R_B + L_a cos q_i) e_i - L_a sin q_i z and dE_i/dq_i."""
    g = geometry
    M = np.array([[0, 0, -1], [0, 1, 0], [1, 0, 0.0]])
    p = M.T @ np.asarray(p_dev) + [0, 0, -0.15]
    s, dE = [], []
    for qi, phi in zip(q, g["arm_angles"]):
        e = np.array([np.cos(phi), np.sin(phi), 0])
        E = (g["base_radius"] + g["upper_arm"] * np.cos(qi)) * e - g["upper_arm"] * np.sin(qi) * np.array([0, 0, 1])
        s.append(p + g["effector_radius"] * e - E)
        dE.append(-g["upper_arm"] * (np.sin(qi) * e + np.cos(qi) * np.array([0, 0, 1])))
    return np.array(s), np.array(dE)


def test_model_values_from_the_urdf(sigma7):
    # The labelled defaults of urdf/sigma7.urdf.
    g = sigma7.geometry
    assert (g["base_radius"], g["effector_radius"], g["upper_arm"], g["forearm"], g["finger_radius"]) == (0.06, 0.02, 0.1, 0.16, 0.048)
    np.testing.assert_allclose(np.mod(g["arm_angles"], 2 * np.pi), np.radians([0, 120, 240]), atol=1e-12)
    np.testing.assert_allclose(np.degrees(sigma7.delta_lower), [-30] * 3, atol=1e-9)
    np.testing.assert_allclose(np.degrees(sigma7.delta_upper), [80] * 3, atol=1e-9)
    np.testing.assert_allclose(np.degrees(sigma7.wrist_upper), [117.5, 70, 100], atol=0.01)
    np.testing.assert_allclose(sigma7.wrist_lower, -sigma7.wrist_upper, atol=0)
    assert sigma7.grasp_range == pytest.approx((0, np.radians(30)))
    assert sigma7.mirrored().grasp_range == pytest.approx((-np.radians(30), 0))
    np.testing.assert_allclose(sigma7.delta_to_device, [[0, 0, -1], [0, 1, 0], [1, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(sigma7.workspace_centre, [0, 0, -0.15], atol=1e-15)
    again = rb.load_sigma7(rb.default_sigma7_urdf_path())
    assert again.geometry["forearm"] == 0.16 and again.handedness == sigma7.handedness


def test_urdf_forearm_edit_propagates(sigma7, tmp_path, rng):
    text = open(rb.default_sigma7_urdf_path()).read()
    old = '<origin xyz="0.16 0 0" rpy="0 0 0"/>'
    assert text.count(old) == 3
    edited = text.replace(old, old.replace("0.16", "0.17"))
    p = tmp_path / "long_forearms.urdf"
    p.write_text(edited)
    for m in (rb.load_sigma7_from_string(edited), rb.load_sigma7(p)):
        assert m.geometry["forearm"] == 0.17
        for q in rng.uniform(0.2, 0.8, size=(20, 3)):
            f0, f1 = sigma7.delta_fk(q), m.delta_fk(q)
            assert f0.ok and f1.ok
            # The same motor angles close the loops with the new forearm length: |s_i| = L_b.
            np.testing.assert_allclose(np.linalg.norm(delta_loop(sigma7.geometry, q, f0.position)[0], axis=1), 0.16, atol=1e-12)
            np.testing.assert_allclose(np.linalg.norm(delta_loop(m.geometry, q, f1.position)[0], axis=1), 0.17, atol=1e-12)


def test_delta_jacobian_detailed_measures(sigma7, rng):
    g = sigma7.geometry
    for p in random_points(rng, 30, r=0.04):
        q = sigma7.delta_ik(p).angles
        r = sigma7.delta_jacobian_detailed(q)
        assert r.ok and not r.direct_singular and not r.inverse_singular
        np.testing.assert_allclose(r.position, p, atol=1e-12)
        np.testing.assert_allclose(r.J, sigma7.delta_jacobian(q), atol=0)
        # det A / L_b^3 with A = [s_i^T], and B_ii / (L_a L_b) with B_ii = s_i . dE_i/dq_i.
        s, dE = delta_loop(g, q, p)
        assert r.direct_measure == pytest.approx(np.linalg.det(s) / g["forearm"] ** 3, abs=1e-12)
        np.testing.assert_allclose(r.inverse_measure, np.sum(s * dE, axis=1) / (g["upper_arm"] * g["forearm"]), atol=1e-12)
        assert abs(r.direct_measure) <= 1 and np.all(np.abs(r.inverse_measure) <= 1)


def test_delta_condition_and_workspace_radius(sigma7, rng):
    h = 1e-6

    def cond_fd(p):
        q = sigma7.delta_ik(p).angles
        J = np.column_stack([(sigma7.delta_fk(q + h * e).position - sigma7.delta_fk(q - h * e).position) / (2 * h) for e in np.eye(3)])
        return np.linalg.cond(J)

    for p in random_points(rng, 20, r=0.05):
        assert sigma7.delta_condition_at(p) == pytest.approx(cond_fd(p), rel=1e-6)
    assert sigma7.delta_condition_at([0.5, 0, 0]) == np.inf
    radius, d = sigma7.reachable_workspace_radius(max_condition=4.0, directions=200)
    assert np.linalg.norm(d) == pytest.approx(1.0, abs=1e-12) and 0.01 < radius < 0.2
    # Along the limiting direction the ball ends where the point stops being good: the condition number passes 4 or
    # a motor angle leaves [delta_lower, delta_upper].
    def good(p):
        q = sigma7.delta_ik(p).angles
        return bool(np.all(q >= sigma7.delta_lower) and np.all(q <= sigma7.delta_upper) and cond_fd(p) <= 4.0)

    assert good((radius - 1e-4) * d) and not good((radius + 1e-4) * d)
    assert sigma7.delta_condition_at((radius - 1e-4) * d) <= 4.0 < sigma7.delta_condition_at((radius + 1e-4) * d)
    with pytest.raises(ValueError, match="directions"):
        sigma7.reachable_workspace_radius(directions=0)


def test_grasp_angle_inverts_the_chord(sigma7):
    # The finger tip turns at radius L_g: gap = 2 L_g sin(angle / 2) (right hand; the left hand's angle is negative).
    Lg = sigma7.geometry["finger_radius"]
    left = sigma7.mirrored()
    for a in np.linspace(0, np.radians(30), 7):
        gap = 2 * Lg * np.sin(a / 2)
        assert sigma7.grasp_gap(a) == pytest.approx(gap, abs=1e-15)
        assert sigma7.grasp_angle(gap) == pytest.approx(a, abs=1e-12)
        assert left.grasp_gap(-a) == pytest.approx(gap, abs=1e-15)
        assert left.grasp_angle(gap) == pytest.approx(-a, abs=1e-12)
    with pytest.raises(ValueError, match="gap"):
        sigma7.grasp_angle(float("nan"))


def test_wrist_ik_detailed_status(sigma7):
    q = np.radians([10, 20, 5])
    r = sigma7.wrist_ik_detailed(sigma7.wrist_fk(q))
    assert r.ok and r.status == "ok" and r.joint == -1
    np.testing.assert_allclose(r.angles, q, atol=1e-12)
    # 80 deg on the middle joint: past its 70 deg limit.
    r = sigma7.wrist_ik_detailed(sigma7.wrist_fk(np.radians([10, 80, 5])))
    assert not r.ok and r.status == "joint_limit" and r.joint == 1
    np.testing.assert_allclose(r.angles, np.radians([10, 80, 5]), atol=1e-12)
    # 90 deg on the middle joint: gimbal lock, only q0 + q2 is defined; the angles returned still give R.
    R = sigma7.wrist_fk(np.radians([10, 90, 5]))
    r = sigma7.wrist_ik_detailed(R)
    assert not r.ok and r.status == "gimbal"
    assert r.angles[0] + r.angles[2] == pytest.approx(np.radians(15), abs=1e-9)
    np.testing.assert_allclose(sigma7.wrist_fk(r.angles), R, atol=1e-9)
