"""The C API from Python through ctypes (what a C#, Rust or Julia frontend does with its own FFI).

The library path comes from the environment (ROBOSSIS_C_LIBRARY, set by ctest). References are
independent: a closed-form overlap of axis-aligned boxes, IK/FK round trips and a scripted device.
"""
import ctypes as C
import math
import os

import numpy as np
import pytest

LIB_PATH = os.environ.get("ROBOSSIS_C_LIBRARY")
if not LIB_PATH:
    raise RuntimeError("set ROBOSSIS_C_LIBRARY to the path of librobossis_c (ctest does)")
lib = C.CDLL(LIB_PATH)

D3, D6, D7, D9 = C.c_double * 3, C.c_double * 6, C.c_double * 7, C.c_double * 9
OK, NULL_ARGUMENT, INVALID_ARGUMENT, FILE_ERROR, UNREACHABLE, DEVICE = 0, 1, 2, 3, 4, 6


class Obb(C.Structure):
    _fields_ = [("center", D3), ("rotation", D9), ("half_extents", D3)]


class Contact(C.Structure):
    _fields_ = [("colliding", C.c_int), ("depth", C.c_double), ("normal", D3), ("point", D3),
                ("separation", C.c_double), ("axis", C.c_int)]


class IkResult(C.Structure):
    _fields_ = [("lengths", D3), ("angles", D3), ("passive_angles", D3), ("status", C.c_int),
                ("failed_leg", C.c_int)]


class FkResult(C.Structure):
    _fields_ = [("position", D3), ("rotation", D9), ("passive_angles", D3), ("residual", C.c_double),
                ("iterations", C.c_int), ("status", C.c_int)]


class Reading(C.Structure):
    _fields_ = [("sequence", C.c_uint64), ("time", C.c_double), ("position", D3), ("rotation", D9),
                ("twist", D6), ("delta_joints", D3), ("wrist_joints", D3), ("gripper_angle", C.c_double),
                ("buttons", C.c_uint32)]


class Command(C.Structure):
    _fields_ = [("force_D", D3), ("torque_D", D3), ("gripper_force", C.c_double), ("expiry", C.c_double)]


OPEN = C.CFUNCTYPE(C.c_int, C.c_void_p)
CLOSE = C.CFUNCTYPE(None, C.c_void_p)
ENABLE = C.CFUNCTYPE(C.c_int, C.c_void_p, C.c_int)
READ = C.CFUNCTYPE(C.c_int, C.c_void_p, C.POINTER(Reading))
WRITE = C.CFUNCTYPE(C.c_int, C.c_void_p, C.POINTER(Command))
REASON = C.CFUNCTYPE(C.c_int, C.c_void_p)
MESSAGE = C.CFUNCTYPE(C.c_char_p, C.c_void_p)


class Callbacks(C.Structure):
    _fields_ = [("user", C.c_void_p), ("open", OPEN), ("close", CLOSE), ("enable_forces", ENABLE),
                ("read", READ), ("write", WRITE), ("fault_reason", REASON), ("fault_message", MESSAGE)]


lib.robossis_last_error_message.restype = C.c_char_p
lib.robossis_version.restype = C.c_char_p
lib.robossis_obb_contact.argtypes = [C.POINTER(Obb), C.POINTER(Obb), C.POINTER(Contact)]
lib.robossis_robot_load.argtypes = [C.c_char_p, C.POINTER(C.c_void_p)]
lib.robossis_robot_free.argtypes = [C.c_void_p]
lib.robossis_robot_home.argtypes = [C.c_void_p, D3, D9]
lib.robossis_robot_ik.argtypes = [C.c_void_p, D3, D9, C.POINTER(IkResult)]
lib.robossis_robot_fk.argtypes = [C.c_void_p, D3, D3, D3, C.POINTER(FkResult)]
lib.robossis_sigma7_load.argtypes = [C.c_char_p, C.POINTER(C.c_void_p)]
lib.robossis_sigma7_free.argtypes = [C.c_void_p]
lib.robossis_sigma7_forward.argtypes = [C.c_void_p, D7, D3, D9, C.POINTER(C.c_double)]
lib.robossis_sigma7_inverse.argtypes = [C.c_void_p, D3, D9, C.c_double, D7]
lib.robossis_device_from_callbacks.argtypes = [C.POINTER(Callbacks), C.c_void_p, C.POINTER(C.c_void_p)]
for name in ("robossis_device_open", "robossis_device_close", "robossis_device_free",
             "robossis_device_state", "robossis_device_fault_reason"):
    getattr(lib, name).argtypes = [C.c_void_p]
lib.robossis_device_close.restype = None
lib.robossis_device_free.restype = None
lib.robossis_device_enable_forces.argtypes = [C.c_void_p, C.c_int]
lib.robossis_device_read.argtypes = [C.c_void_p, C.POINTER(Reading)]
lib.robossis_device_write.argtypes = [C.c_void_p, C.POINTER(Command)]


def last_error():
    return lib.robossis_last_error_message().decode()


def obb(center, half, R=np.eye(3)):
    return Obb(D3(*center), D9(*np.asarray(R, float).ravel()), D3(*half))


def rot(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def test_version():
    assert lib.robossis_version().decode().count(".") == 2


@pytest.mark.parametrize("seed", range(20))
def test_axis_aligned_contact_matches_closed_form(seed):
    # For axis-aligned boxes only the 3 face axes matter: depth = min over axes of
    # (ha + hb - |dc|), normal = sign(dc) on the argmin axis.
    rng = np.random.default_rng(seed)
    ha, hb = rng.uniform(0.005, 0.05, 3), rng.uniform(0.005, 0.05, 3)
    dc = rng.uniform(-1, 1, 3) * (ha + hb) * 0.9
    c = Contact()
    assert lib.robossis_obb_contact(obb([0, 0, 0], ha), obb(dc, hb), C.byref(c)) == OK
    overlap = ha + hb - np.abs(dc)
    k = int(np.argmin(overlap))
    assert c.colliding == 1
    assert c.depth == pytest.approx(overlap[k], abs=1e-12)
    expected = np.zeros(3)
    expected[k] = math.copysign(1.0, dc[k])
    np.testing.assert_allclose(np.array(c.normal), expected, atol=1e-12)


def test_contact_errors_name_the_value():
    c = Contact()
    assert lib.robossis_obb_contact(obb([0, 0, 0], [0.01, -1, 0.01]), obb([0, 0, 0], [1, 1, 1]),
                                    C.byref(c)) == INVALID_ARGUMENT
    assert "a.half_extents" in last_error()
    assert lib.robossis_obb_contact(None, obb([0, 0, 0], [1, 1, 1]), C.byref(c)) == NULL_ARGUMENT


@pytest.fixture
def robot():
    h = C.c_void_p()
    assert lib.robossis_robot_load(None, C.byref(h)) == OK, last_error()
    yield h
    lib.robossis_robot_free(h)


def test_ik_fk_round_trip(robot):
    P0, R0 = D3(), D9()
    assert lib.robossis_robot_home(robot, P0, R0) == OK
    R0 = np.array(R0).reshape(3, 3)
    rng = np.random.default_rng(7)
    for _ in range(20):
        P = np.array(P0) + rng.uniform(-0.01, 0.01, 3)
        R = R0 @ rot(rng.normal(size=3), rng.uniform(0, 0.05))
        ik = IkResult()
        assert lib.robossis_robot_ik(robot, D3(*P), D9(*R.ravel()), C.byref(ik)) == OK, last_error()
        fk = FkResult()
        assert lib.robossis_robot_fk(robot, ik.lengths, ik.angles, ik.passive_angles, C.byref(fk)) == OK
        np.testing.assert_allclose(np.array(fk.position), P, atol=1e-9)
        np.testing.assert_allclose(np.array(fk.rotation).reshape(3, 3), R, atol=1e-9)


def test_missing_file_is_a_file_error():
    h = C.c_void_p()
    assert lib.robossis_robot_load(b"/nonexistent-dir-for-robossis-test/r.urdf", C.byref(h)) == FILE_ERROR
    assert "r.urdf" in last_error()
    assert not h.value


def test_sigma7_round_trip():
    h = C.c_void_p()
    assert lib.robossis_sigma7_load(None, C.byref(h)) == OK, last_error()
    try:
        q = D7(0.05, 0.1, 0.2, -0.1, 0.15, -0.2, 0.3)
        p, R, gap = D3(), D9(), C.c_double()
        assert lib.robossis_sigma7_forward(h, q, p, R, C.byref(gap)) == OK
        q2 = D7()
        assert lib.robossis_sigma7_inverse(h, p, R, q[6], q2) == OK
        np.testing.assert_allclose(np.array(q2), np.array(q), atol=1e-8)
    finally:
        lib.robossis_sigma7_free(h)


def test_python_device_through_callbacks():
    """A device written in Python: robossis sees it as a HapticDevice."""
    state = {"seq": 0, "writes": [], "fail": False}

    def on_read(_user, r):
        state["seq"] += 1
        r.contents.sequence = state["seq"]
        r.contents.position = D3(0.01, 0.02, -0.03)
        r.contents.rotation = D9(*np.eye(3).ravel())
        return 0

    def on_write(_user, c):
        state["writes"].append((tuple(c.contents.force_D), c.contents.gripper_force))
        return 3 if state["fail"] else 0

    # Keep the CFUNCTYPE objects alive for as long as the device exists.
    cbs = Callbacks(None, OPEN(0), CLOSE(0), ENABLE(0), READ(on_read), WRITE(on_write), REASON(0),
                    MESSAGE(lambda _u: b"python says no"))
    dev = C.c_void_p()
    assert lib.robossis_device_from_callbacks(C.byref(cbs), None, C.byref(dev)) == OK, last_error()
    try:
        assert lib.robossis_device_open(dev) == OK
        assert lib.robossis_device_enable_forces(dev, 1) == OK
        r = Reading()
        assert lib.robossis_device_read(dev, C.byref(r)) == OK
        assert r.sequence == 1 and tuple(r.position) == (0.01, 0.02, -0.03)
        cmd = Command(D3(1.0, -2.0, 0.5), D3(0, 0, 0), 1.5, 10.0)
        assert lib.robossis_device_write(dev, C.byref(cmd)) == OK
        assert state["writes"][-1] == ((1.0, -2.0, 0.5), 1.5)
        state["fail"] = True
        assert lib.robossis_device_write(dev, C.byref(cmd)) == DEVICE
        assert "python says no" in last_error()
        assert state["writes"][-1] == ((0.0, 0.0, 0.0), 0.0)  # zero force after the failure
        assert lib.robossis_device_state(dev) == 3
    finally:
        lib.robossis_device_close(dev)
        lib.robossis_device_free(dev)
