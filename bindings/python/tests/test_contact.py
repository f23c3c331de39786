import numpy as np
import pytest

import robossis as rb
from conftest import random_rotations, rodrigues


def box(c, R=None, e=(1, 1, 1)):
    return rb.Obb(c, np.eye(3) if R is None else R, e)


def test_axis_aligned_closed_form():
    # Overlap along x: depth = e_a + e_b - |dx| on face axis 0 of a, normal +x (from a toward b).
    c = rb.sat_contact(box([0, 0, 0], e=(1, 2, 3)), box([1.5, 0.2, -0.1], e=(0.75, 1, 1)))
    assert c.colliding
    assert c.depth == pytest.approx(1 + 0.75 - 1.5, abs=1e-15)
    np.testing.assert_allclose(c.normal, [1, 0, 0], atol=1e-15)
    assert c.axis == 0 and c.axis_kind == "face_a"
    # Reversed order flips the normal.
    c2 = rb.sat_contact(box([1.5, 0.2, -0.1], e=(0.75, 1, 1)), box([0, 0, 0], e=(1, 2, 3)))
    np.testing.assert_allclose(c2.normal, [-1, 0, 0], atol=1e-15)
    assert c2.depth == pytest.approx(c.depth)


def test_rotated_box_closed_form():
    # b turned 45 deg about z: its extent along x is sqrt(2); the x overlap 1 + sqrt(2) - d is the smallest.
    R = rb.so3_exp([0, 0, np.pi / 4])
    for d in (1.5, 2.0, 2.3):
        c = rb.sat_contact(box([0, 0, 0]), box([d, 0, 0], R))
        assert c.colliding
        assert c.depth == pytest.approx(1 + np.sqrt(2) - d, abs=1e-12)
        np.testing.assert_allclose(c.normal, [1, 0, 0], atol=1e-12)
    c = rb.sat_contact(box([0, 0, 0]), box([2.5, 0, 0], R))
    assert not c.colliding and c.depth == 0
    assert c.separation == pytest.approx(2.5 - 1 - np.sqrt(2), abs=1e-12)


def test_separated_and_touching():
    assert not rb.sat_contact(box([0, 0, 0]), box([2.1, 0, 0])).colliding
    t = rb.sat_contact(box([0, 0, 0]), box([2.0, 0, 0]))
    assert t.colliding and t.depth == 0.0
    assert rb.sat_overlap(box([0, 0, 0]), box([1.9, 0, 0]))
    assert not rb.sat_overlap(box([0, 0, 0]), box([0, 0, 2.01]))


def random_pairs(rng, n):
    ac = rng.uniform(-0.05, 0.05, size=(n, 3))
    bc = ac + rng.uniform(-0.06, 0.06, size=(n, 3))
    ar, br = random_rotations(rng, n), random_rotations(rng, n)
    ae, be = rng.uniform(0.005, 0.04, size=(n, 3)), rng.uniform(0.005, 0.04, size=(n, 3))
    return ac, ar, ae, bc, br, be


def test_batch_equals_per_item(rng):
    n = 2000
    ac, ar, ae, bc, br, be = random_pairs(rng, n)
    col, depth, normal = rb.sat_contact_batch(ac, ar, ae, bc, br, be)
    assert col.shape == (n,) and col.dtype == bool
    assert depth.shape == (n,) and normal.shape == (n, 3)
    assert 0.1 < col.mean() < 0.9  # both outcomes are exercised
    ov = rb.sat_overlap_batch(ac, ar, ae, bc, br, be)
    for k in range(n):
        c = rb.sat_contact(rb.Obb(ac[k], ar[k], ae[k]), rb.Obb(bc[k], br[k], be[k]))
        assert c.colliding == col[k] == ov[k]
        assert c.depth == depth[k]
        np.testing.assert_array_equal(c.normal, normal[k])


def test_batch_empty():
    z3, z33 = np.zeros((0, 3)), np.zeros((0, 3, 3))
    col, depth, normal = rb.sat_contact_batch(z3, z33, z3, z3, z33, z3)
    assert col.shape == (0,) and normal.shape == (0, 3)


def test_axis_overlaps_min_is_depth(rng):
    ac, ar, ae, bc, br, be = random_pairs(rng, 300)
    for k in range(300):
        a, b = rb.Obb(ac[k], ar[k], ae[k]), rb.Obb(bc[k], br[k], be[k])
        c = rb.sat_contact(a, b)
        ov = rb.sat_axis_overlaps(a, b)
        if c.colliding:
            assert c.depth == pytest.approx(ov.min(), abs=1e-12)
        else:
            assert ov.min() < 0


def test_bone_contact_penalty_force():
    bones = rb.BoneModel.default_femur()
    assert len(bones.proximal) == 2 and len(bones.distal) == 2 and bones.pair_count == 4
    home = np.array([0, 0, 0.25])
    free = rb.compute_bone_contact(bones, home, np.eye(3))
    assert free.contact_count == 0
    np.testing.assert_array_equal(free.force, 0)
    # Push the distal fragment 7 mm toward the proximal one (the home gap is 5 mm): 2 mm shaft-on-shaft overlap.
    params = rb.PenaltyParameters(stiffness=1000.0, damping=10.0)
    v = np.array([0, 0, -0.01])
    d = rb.compute_bone_contact(bones, home + [0, 0, -0.007], np.eye(3), linear_velocity=v, params=params)
    assert d.status == "ok" and d.contact_count >= 1
    assert d.max_depth == pytest.approx(0.002, abs=1e-12)
    np.testing.assert_allclose(d.spring_force, [0, 0, 1000.0 * 0.002 * d.contact_count], atol=1e-12)
    np.testing.assert_allclose(d.force, d.spring_force - 10.0 * v, atol=1e-12)
    pairs = [p for p in d.pairs if p.contact.colliding]
    assert all(p.contact.normal[2] == pytest.approx(1.0) for p in pairs)  # proximal -> distal = +z


def test_obb_helpers():
    b = rb.Obb([1, 2, 3], np.eye(3), [0.1, 0.2, 0.3])
    corners = b.corners()
    assert corners.shape == (8, 3)
    np.testing.assert_allclose(corners.min(axis=0), [0.9, 1.8, 2.7])
    assert b.contains([1.05, 2, 3]) and not b.contains([1.2, 2, 3])
    moved = b.transformed(rb.Pose([1, 0, 0], np.eye(3)))
    np.testing.assert_allclose(moved.center, [2, 2, 3])
    assert "Obb(center=" in repr(b)


def test_bone_contact_distal_boxes_torque_and_wrench():
    bones = rb.BoneModel.default_femur()
    P = np.array([0.001, -0.0005, 0.25 - 0.007])
    R = rodrigues([0.02, -0.01, 0.05])
    v, w = np.array([0.002, 0, -0.01]), np.array([0.1, -0.05, 0.02])
    k, c, ca = 1200.0, 8.0, 0.5
    d = rb.compute_bone_contact(bones, P, R, linear_velocity=v, angular_velocity=w,
                                params=rb.PenaltyParameters(stiffness=k, damping=c, angular_damping=ca))
    assert d.status == "ok" and d.contact_count >= 1
    # Distal boxes carried by the ring: centre P + R c_M, rotation R R_M, same half extents.
    assert len(d.distal_boxes) == len(bones.distal)
    for b_F, b_M in zip(d.distal_boxes, bones.distal):
        np.testing.assert_allclose(b_F.center, P + R @ b_M.center, atol=1e-15)
        np.testing.assert_allclose(b_F.rotation, R @ b_M.rotation, atol=1e-15)
        np.testing.assert_array_equal(b_F.half_extents, b_M.half_extents)
    # Each pair's SAT on those boxes; eq. 6 summed over the pairs in contact, its torque about the ring centre.
    f6, t6, hits = np.zeros(3), np.zeros(3), 0
    for pair in d.pairs:
        ref = rb.sat_contact(bones.proximal[pair.proximal], d.distal_boxes[pair.distal])
        assert pair.contact.colliding == ref.colliding
        if ref.colliding:
            hits += 1
            assert pair.contact.depth == pytest.approx(ref.depth, abs=1e-15)
            f = k * ref.depth * ref.normal
            f6, t6 = f6 + f, t6 + np.cross(ref.point - P, f)
    assert hits == d.contact_count
    np.testing.assert_allclose(d.spring_force, f6, atol=1e-12)
    np.testing.assert_allclose(d.spring_torque, t6, atol=1e-14)
    # Eq. 7 (-c v) and the angular damping on the ring's angular velocity.
    np.testing.assert_allclose(d.force, f6 - c * v, atol=1e-12)
    np.testing.assert_allclose(d.torque, t6 - ca * w, atol=1e-14)
    np.testing.assert_array_equal(d.wrench_F.force, d.force)
    np.testing.assert_array_equal(d.wrench_F.torque, d.torque)
