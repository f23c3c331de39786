import numpy as np
import pytest

import robossis as rb
from conftest import rodrigues


def test_version_matches_cpp():
    assert rb.__version__ == rb._robossis.__version__
    assert rb.__version__ == f"{rb.VERSION_MAJOR}.{rb.VERSION_MINOR}.{rb.VERSION_PATCH}"


def test_so3_exp_log_against_rodrigues(rng):
    for _ in range(200):
        w = rng.normal(size=3)
        w *= rng.uniform(0, 3.1) / np.linalg.norm(w)
        R = rb.so3_exp(w)
        np.testing.assert_allclose(R, rodrigues(w), atol=1e-14)
        np.testing.assert_allclose(rb.so3_log(R), w, atol=1e-10)
        assert rb.is_rotation(R)


def test_pose_composition_and_inverse(rng):
    R1, R2 = rodrigues(rng.normal(size=3)), rodrigues(rng.normal(size=3))
    p1, p2 = rng.normal(size=3), rng.normal(size=3)
    X_AB, X_BC = rb.Pose(p1, R1), rb.Pose(p2, R2)
    X_AC = X_AB * X_BC
    np.testing.assert_allclose(X_AC.rotation, R1 @ R2, atol=1e-14)
    np.testing.assert_allclose(X_AC.position, R1 @ p2 + p1, atol=1e-14)
    I = X_AB * X_AB.inverse()
    np.testing.assert_allclose(I.rotation, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(I.position, 0, atol=1e-14)
    q = rng.normal(size=3)
    np.testing.assert_allclose(X_AB.transform_point(q), R1 @ q + p1, atol=1e-14)
    np.testing.assert_allclose(X_AB.transform_vector(q), R1 @ q, atol=1e-14)  # directions are not translated
    np.testing.assert_allclose(X_AB.matrix()[:3, :3], R1)
    np.testing.assert_allclose(X_AB.matrix()[:3, 3], p1)
    Xq = rb.Pose.from_quaternion(p1, X_AB.quaternion())
    np.testing.assert_allclose(Xq.rotation, R1, atol=1e-14)
    assert "Pose(position=" in repr(X_AB)


def test_hat_is_cross_product(rng):
    w, v = rng.normal(size=3), rng.normal(size=3)
    np.testing.assert_allclose(rb.hat(w) @ v, np.cross(w, v), atol=1e-15)


def test_twist_wrench_vectors_and_power():
    t = rb.Twist([1, 2, 3], [4, 5, 6])
    w = rb.Wrench([1, 0, 0], [0, 0, 2])
    np.testing.assert_array_equal(t.vector(), [1, 2, 3, 4, 5, 6])
    np.testing.assert_array_equal(rb.Wrench.from_vector(w.vector()).torque, [0, 0, 2])
    assert w.power(t) == pytest.approx(1 * 1 + 2 * 6)


def test_validate_rotation_names_the_matrix():
    rb.validate_rotation(rodrigues([0.3, -0.2, 0.1]), "R_ok")
    with pytest.raises(ValueError, match="R_FD"):
        rb.validate_rotation(np.diag([1.0, 1.0, -1.0]), "R_FD")  # det -1: a reflection
    with pytest.raises(ValueError, match="R"):
        rb.validate_rotation(1.001 * np.eye(3))
    with pytest.raises(ValueError, match="R_nan"):
        rb.validate_rotation(np.full((3, 3), np.nan), "R_nan")
