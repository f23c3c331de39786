"""Shared fixtures. CTest runs this suite with PYTHONPATH=<build>/python (see bindings/python/CMakeLists.txt)."""
import os
import pathlib
import tempfile

import numpy as np
import pytest

import robossis as rb


@pytest.fixture(scope="session")
def robot():
    return rb.load_robossis()


@pytest.fixture(scope="session")
def robot_scene():
    """The bundled URDF's robot holding its bones (what the haptic loop and the X-ray scene take)."""
    return rb.load_robossis_scene()


@pytest.fixture(scope="session")
def sigma7():
    return rb.load_sigma7()


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture(scope="session")
def out_dir():
    """Where tests and examples write files: $ROBOSSIS_TEST_OUTPUT_DIR (CTest sets it under the build tree) or a
    fresh temp dir; never the source tree."""
    base = os.environ.get("ROBOSSIS_TEST_OUTPUT_DIR")
    if base:
        p = pathlib.Path(base)
        p.mkdir(parents=True, exist_ok=True)
        return p
    return pathlib.Path(tempfile.mkdtemp(prefix="robossis-pytest-"))


def random_rotations(rng, n, max_angle=np.pi):
    """n random rotations (n, 3, 3) from axis-angle vectors with |w| <= max_angle, via rb.so3_exp."""
    w = rng.normal(size=(n, 3))
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    w *= rng.uniform(0, max_angle, size=(n, 1))
    return np.stack([rb.so3_exp(x) for x in w])


def rodrigues(w):
    """Independent SO(3) exponential (Rodrigues) for checks."""
    w = np.asarray(w, dtype=float)
    t = np.linalg.norm(w)
    if t < 1e-15:
        return np.eye(3)
    k = w / t
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K
