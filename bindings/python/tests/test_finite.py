"""Finite input never gives a non-finite output with a success status (Python side): absurd but finite values
either raise ValueError naming the value or come back with a failure status and finite numbers."""
import math

import numpy as np
import pytest

import robossis as rb

NAN = float("nan")
INF = float("inf")


def test_so3_exp_of_huge_vectors_is_a_rotation_about_the_vector():
    for a in (1e154, 1e300, 1.7e308):
        R = rb.so3_exp([a, 0.0, 0.0])
        assert np.isfinite(R).all() and rb.is_rotation(R)
        # Reference: the rotation about x by the angle a (math.sin/cos reduce it exactly).
        c, s = math.cos(a), math.sin(a)
        np.testing.assert_allclose(R, [[1, 0, 0], [0, c, -s], [0, s, c]], atol=1e-15)
    w = np.array([1e308, -1e308, 1e308])
    R = rb.so3_exp(w)
    assert rb.is_rotation(R)
    u = w / 1e308
    np.testing.assert_allclose(R @ u, u, atol=1e-14)


def test_sine_script_bounds_and_nan_time():
    zero = [0.0] * 6
    with pytest.raises(ValueError, match=r"amplitude\[0\] = 1e\+300"):
        rb.SineScript(None, [1e300, 0, 0, 0, 0, 0], [0.5] * 6, zero, 10.0)
    with pytest.raises(ValueError, match="peak rate"):
        rb.SineScript(None, [0.5, 0, 0, 0, 0, 0], [1e3] * 6, zero, 10.0)
    a = [0.02, 0.015, 0.01, 0.3, 0.2, 0.25]
    ph = [0.0, 1.0, 2.0, 0.5, 1.5, 2.5]
    s = rb.SineScript(None, a, [0.5] * 6, ph, 10.0)
    p, R, _, _ = s.sample(NAN)
    np.testing.assert_allclose(p, [a[i] * math.sin(ph[i]) for i in range(3)], atol=1e-15)
    assert rb.is_rotation(R)


def test_line_script_sample_nan_holds_the_start():
    start = rb.Pose([0.01, 0.02, -0.03], np.eye(3))
    end = rb.Pose([-0.02, 0.0, 0.01], np.eye(3))
    p, R, _, _ = rb.LineScript(start, end, 2.0).sample(NAN)
    np.testing.assert_allclose(p, [0.01, 0.02, -0.03], atol=1e-15)
    np.testing.assert_allclose(R, np.eye(3), atol=1e-15)


def test_fracture_script_refuses_a_lateral_direction_along_the_axis():
    with pytest.raises(ValueError, match="lateral_D"):
        rb.fracture_reduction_script(femur_axis=(0.0, 0.0, 1.0), lateral_direction=(0.0, 0.0, -1.0))


def test_carm_project_of_the_source_point_is_not_in_front():
    c = rb.CArm()
    u, v, depth = c.project(c.source_position)
    assert depth <= 0.0
    assert not math.isinf(u) and not math.isinf(v)
    u, v, depth = c.project(c.source_position - 0.1 * c.beam_direction)
    assert depth < 0.0 and not math.isinf(u) and not math.isinf(v)


def test_fk_of_huge_lengths_fails_with_finite_outputs(robot):
    home = robot.ik(robot.home_position, robot.home_rotation)
    assert home.ok
    for d in (1e154, 1e300, 1e308, 1.7e308):
        # Equal lengths close the loop exactly (the ring translated far away) until the centroid of the three
        # spherical centres overflows (d > max / 3): then a failure status, never z = inf.
        r = robot.fk([d, d, d], home.angles, seed=home.passive_angles, check_limits=False)
        assert np.isfinite(r.position).all() and np.isfinite(r.rotation).all()
        if d > np.finfo(float).max / 3:
            assert not r.ok and r.status == "invalid input"
        r = robot.fk([d, home.lengths[1], home.lengths[2]], home.angles, seed=home.passive_angles, check_limits=False)
        assert not r.ok
        assert np.isfinite(r.position).all() and np.isfinite(r.rotation).all()


def test_bone_contact_with_a_huge_velocity_is_a_status_with_zero_force():
    bones = rb.BoneModel.default_femur()
    p = [0.0, 0.0, 0.250 - 0.005 - 1e-3]  # 1 mm into the proximal fragment
    ok = rb.compute_bone_contact(bones, p, np.eye(3), [0.0, 0.0, -0.02])
    assert ok.status == "ok" and ok.contact_count == 1
    d = rb.compute_bone_contact(bones, p, np.eye(3), [0.0, 0.0, -1e308])
    assert d.status != "ok"
    np.testing.assert_array_equal(d.force, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(d.torque, [0.0, 0.0, 0.0])


def test_teleop_mapper_refuses_scales_beyond_the_maximum():
    with pytest.raises(ValueError, match=r"scale = 1e\+308"):
        rb.TeleopMapper(INF, INF, scale=1e308)
    with pytest.raises(ValueError, match="max_linear_velocity"):
        rb.TeleopMapper(NAN, 1.0)


def test_sat_entry_points_agree_near_1e154():
    for e in (1e154, 1e200):
        a = rb.Obb([0.0, 0.0, 0.0], np.eye(3), [e, e, e])
        b = rb.Obb([0.5 * e, 0.0, 0.0], np.eye(3), [e, e, e])
        c = rb.sat_contact(a, b)
        arrays = [np.array([x]) for x in (a.center, a.rotation, a.half_extents, b.center, b.rotation, b.half_extents)]
        colliding, depth, normal = rb.sat_contact_batch(*arrays)
        overlap = rb.sat_overlap(a, b)
        assert c.colliding == overlap == bool(colliding[0]) == bool(rb.sat_overlap_batch(*arrays)[0])
        assert not overlap  # beyond the documented range: refused
        assert np.isfinite(depth).all() and np.isfinite(normal).all()


def test_sigma7_garbage_joints_are_not_ok(sigma7):
    r = sigma7.delta_fk([1e308, 0.3, 0.3])
    assert not r.ok
    assert np.isfinite(r.position).all()
    q = np.array([0.3, 0.4, 0.5, 0.1, -0.2, 0.3, 0.2])
    assert sigma7.state_from_joints(q).ok
    for k, v in ((0, sigma7.delta_upper[0] + 0.01), (4, 1e308), (6, 1e308)):
        bad = q.copy()
        bad[k] = v
        s = sigma7.state_from_joints(bad)
        assert not s.ok, (k, v)
        assert np.isfinite(s.position).all() and math.isfinite(s.gripper_gap)
