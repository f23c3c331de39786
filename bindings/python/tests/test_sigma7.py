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
