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


def test_conditioning_home_regular_tangent_singular(robot):
    c = robot.conditioning(robot.home_position, robot.home_rotation)
    assert not c.singular and c.condition == pytest.approx(c.sigma_max / c.sigma_min)
    tangent = rb.make_robossis_model("tangent")
    assert tangent.is_singular(tangent.home_position, tangent.home_rotation)


def test_workspace_report_consistent_with_ik(robot):
    rep = robot.workspace_report(samples=2000)
    assert rep.home_reachable and rep.samples == 2000
    assert np.all(rep.lower < 0) and np.all(rep.upper > 0)
    # Just inside / outside the reported +x range, as seen by reachable() and ik().
    for axis in range(6):
        for sign, bound in ((1, rep.upper[axis]), (-1, rep.lower[axis])):
            off = np.zeros(6)
            off[axis] = bound * 0.99
            X = robot.workspace_pose(off)
            assert robot.reachable(X.position, X.rotation)
            if abs(bound) < 0.49 and abs(bound) < 3.1:
                off[axis] = bound + sign * 1e-4
                X = robot.workspace_pose(off)
                assert not robot.ik(X.position, X.rotation).ok


def test_assembly_modes_contain_true_pose(robot, rng):
    P, R = random_poses(robot, rng, 3)
    for k in range(3):
        r = robot.ik(P[k], R[k])
        modes, current = robot.assembly_modes(r.lengths, r.angles, reference=r.passive_angles, samples=1024)
        assert 1 <= len(modes) <= 16 and current >= 0
        np.testing.assert_allclose(modes[current].position, P[k], atol=1e-8)


def test_urdf_edit_propagates(tmp_path):
    text = open(rb.default_robossis_urdf_path()).read()
    m = rb.load_robossis_from_string(text)
    np.testing.assert_allclose(m.home_position, [0, 0, 0.25])
    p = tmp_path / "copy.urdf"
    p.write_text(text)
    assert rb.load_robossis(p).home_position[2] == pytest.approx(0.25)
