"""Every public function fed bad input raises the specified error (ValueError / FileNotFoundError), never crashes."""
import numpy as np
import pytest

import robossis as rb

I = np.eye(3)
GOOD3 = np.zeros(3)
BAD_VECTORS = [
    (np.zeros(3, dtype=np.int64), "int64"),
    (np.zeros((3, 1)), r"shape \(3,\)"),
    (np.zeros(4), r"shape \(3,\)"),
    (np.array([0.0, np.nan, 0.0]), "finite"),
    (np.array([0.0, np.inf, 0.0]), "finite"),
    (np.zeros(6)[::2], "contiguous"),
    ("abc", "expected"),
    ([1.0, "x", 2.0], "expected"),
]
BAD_ROTATIONS = [
    (np.eye(3, dtype=np.float32), "float32"),
    (np.eye(4), r"shape \(3, 3\)"),
    (2 * np.eye(3), "not a rotation"),
    (np.diag([1.0, 1.0, -1.0]), "not a rotation"),
    (np.full((3, 3), np.nan), "finite"),
    (np.asfortranarray(rb.so3_exp([0.1, 0.2, 0.3])), "contiguous"),
]


@pytest.fixture(scope="module")
def models():
    return rb.load_robossis(), rb.load_sigma7()


def vector_calls(models):
    robot, s7 = models
    bones = rb.BoneModel.default_femur()
    return {
        "Obb.center": (lambda v: rb.Obb(v, I, [1, 1, 1]), "center"),
        "Obb.half_extents": (lambda v: rb.Obb(GOOD3, I, v), "half_extents"),
        "Pose.position": (lambda v: rb.Pose(v, I), "position"),
        "so3_exp": (lambda v: rb.so3_exp(v), "w"),
        "ik.position": (lambda v: robot.ik(v, I), "position"),
        "fk.lengths": (lambda v: robot.fk(v, GOOD3), "lengths"),
        "fk.angles": (lambda v: robot.fk([0.25] * 3, v), "angles"),
        "fk.seed": (lambda v: robot.fk([0.25] * 3, GOOD3, seed=v), "seed"),
        "jacobian": (lambda v: robot.jacobian(v, I), "position"),
        "conditioning": (lambda v: robot.conditioning(v, I), "position"),
        "bone_contact.position": (lambda v: rb.compute_bone_contact(bones, v, I), "position"),
        "bone_contact.velocity": (lambda v: rb.compute_bone_contact(bones, GOOD3, I, linear_velocity=v), "linear_velocity"),
        "delta_fk": (lambda v: s7.delta_fk(v), "angles"),
        "delta_ik": (lambda v: s7.delta_ik(v), "position"),
        "delta_jacobian": (lambda v: s7.delta_jacobian(v), "angles"),
        "wrist_fk": (lambda v: s7.wrist_fk(v), "angles"),
        "joints_from_state": (lambda v: s7.joints_from_state(v, I), "position"),
        "mapper.reset": (lambda v: rb.TeleopMapper(1, 1).reset(v, I, GOOD3, I), "device_position"),
        "DeviceReading": (lambda v: rb.DeviceReading(position=v), "position"),
        "DeviceCommand": (lambda v: rb.DeviceCommand(force_D=v), "force_D"),
    }


def rotation_calls(models):
    robot, s7 = models
    bones = rb.BoneModel.default_femur()
    return {
        "Obb.rotation": (lambda R: rb.Obb(GOOD3, R, [1, 1, 1]), "rotation"),
        "Pose.rotation": (lambda R: rb.Pose(GOOD3, R), "rotation"),
        "so3_log": (lambda R: rb.so3_log(R), "R"),
        "ik.rotation": (lambda R: robot.ik(robot.home_position, R), "rotation"),
        "jacobian": (lambda R: robot.jacobian(robot.home_position, R), "rotation"),
        "bone_contact": (lambda R: rb.compute_bone_contact(bones, GOOD3, R), "rotation"),
        "wrist_ik": (lambda R: s7.wrist_ik(R), "rotation"),
        "mapper.set_registration": (lambda R: rb.TeleopMapper(1, 1).set_registration(R), "R_FD"),
    }


@pytest.mark.parametrize("bad,match", BAD_VECTORS)
def test_bad_vectors(models, bad, match):
    for name, (call, arg) in vector_calls(models).items():
        with pytest.raises(ValueError, match=match) as e:
            call(bad)
        assert arg in str(e.value), (name, str(e.value))


@pytest.mark.parametrize("bad,match", BAD_ROTATIONS)
def test_bad_rotations(models, bad, match):
    for name, (call, arg) in rotation_calls(models).items():
        with pytest.raises(ValueError, match=match) as e:
            call(bad)
        assert arg in str(e.value), (name, str(e.value))


def test_none_for_required_arguments(models):
    robot, s7 = models
    for call, arg in [(lambda: robot.ik(None, I), "position"), (lambda: s7.delta_fk(None), "angles"),
                      (lambda: rb.Obb(None, I, [1, 1, 1]), "center"), (lambda: robot.ik(GOOD3, None), "rotation")]:
        with pytest.raises(ValueError, match=arg):
            call()


def test_message_format():
    with pytest.raises(ValueError, match=r"a_centers: expected a float64 array of shape \(N, 3\), got int64 \(5, 2\)"):
        z = np.zeros((5, 3))
        rb.sat_contact_batch(np.zeros((5, 2), dtype=np.int64), np.zeros((5, 3, 3)), z, z, np.zeros((5, 3, 3)), z)


def batch_args(n=4):
    R = np.tile(np.eye(3), (n, 1, 1))
    z = np.zeros((n, 3))
    e = np.ones((n, 3))
    return [z, R, e, z.copy(), R.copy(), e.copy()]


@pytest.mark.parametrize("fn", [rb.sat_contact_batch, rb.sat_overlap_batch])
def test_batch_errors(fn):
    names = ["a_centers", "a_rotations", "a_half_extents", "b_centers", "b_rotations", "b_half_extents"]
    for i, name in enumerate(names):
        for bad, match in [("dtype", "int64"), ("shape", "shape"), ("nan", "finite"), ("strided", "contiguous")]:
            args = batch_args()
            a = args[i]
            if bad == "dtype":
                args[i] = a.astype(np.int64)
            elif bad == "shape":
                args[i] = a[..., :2].copy()
            elif bad == "nan":
                args[i] = a.copy()
                args[i].flat[0] = np.nan
            else:
                big = np.concatenate([a, a])
                args[i] = big[::2]
            with pytest.raises(ValueError, match=match) as e:
                fn(*args)
            assert name in str(e.value)
    args = batch_args()
    args[1][2] = 2 * np.eye(3)
    with pytest.raises(ValueError, match=r"a_rotations\[2\].*not a rotation"):
        fn(*args)
    args = batch_args()
    args[5][3] = [1, 0, 1]
    with pytest.raises(ValueError, match=r"b_half_extents\[3\]"):
        fn(*args)
    args = batch_args()
    args[3] = np.zeros((3, 3))
    with pytest.raises(ValueError, match="same N"):
        fn(*args)


def test_ik_batch_errors(models):
    robot, _ = models
    P, R = np.tile(robot.home_position, (3, 1)), np.tile(np.eye(3), (3, 1, 1))
    with pytest.raises(ValueError, match="positions.*float32"):
        robot.ik_batch(P.astype(np.float32), R)
    with pytest.raises(ValueError, match=r"rotations.*\(N, 3, 3\)"):
        robot.ik_batch(P, R[:, :2])
    with pytest.raises(ValueError, match="same N"):
        robot.ik_batch(P, R[:2])
    R2 = R.copy()
    R2[1] *= 1.01
    with pytest.raises(ValueError, match=r"rotations\[1\]"):
        robot.ik_batch(P, R2)
    with pytest.raises(ValueError, match="contiguous"):
        robot.ik_batch(np.asfortranarray(P), R)
    with pytest.raises(ValueError, match="lengths"):
        robot.fk_batch(np.full((2, 3), np.nan), np.zeros((2, 3)))


def test_scalar_and_option_errors(robot_scene, models):
    robot, s7 = models
    with pytest.raises(ValueError, match="lengths"):
        robot.fk([0.25, -0.1, 0.25], GOOD3)
    with pytest.raises(ValueError, match="max_iterations"):
        robot.fk([0.25] * 3, GOOD3, max_iterations=0)
    with pytest.raises(ValueError, match="layout"):
        rb.make_robossis_model("diagonal")
    with pytest.raises(ValueError, match="half_extents"):
        rb.Obb(GOOD3, I, [1, 0, 1])
    with pytest.raises(ValueError, match="stiffness"):
        rb.PenaltyParameters(stiffness=-1)
    with pytest.raises(ValueError, match="gripper_angle"):
        s7.joints_from_state(GOOD3, I, gripper_angle=float("nan"))
    with pytest.raises(ValueError, match="mode"):
        rb.TeleopMapper(1, 1, 1, "euler")
    with pytest.raises(ValueError, match="max_linear_velocity"):
        rb.TeleopMapper(-1, 1)
    with pytest.raises(ValueError, match="dt"):
        m = rb.TeleopMapper(1, 1)
        m.reset(GOOD3, I, GOOD3, I)
        m.step(GOOD3, I, 0.0)
    with pytest.raises(ValueError, match="fault"):
        rb.SimulatedSigma7(s7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0)).inject_fault("smoke")
    with pytest.raises(ValueError, match="duration"):
        rb.LineScript(rb.Pose(), rb.Pose(), -1.0)
    with pytest.raises(ValueError, match="drive"):
        rb.HapticLoop(robot_scene, rb.NullDevice(), rb.TeleopMapper(1, 1), drive="magic")
    with pytest.raises(ValueError, match="start"):
        rb.HapticLoop(robot_scene, rb.NullDevice(), rb.TeleopMapper(1, 1)).tick(0.001)
    with pytest.raises(ValueError, match="quaternion"):
        rb.Pose.from_quaternion(GOOD3, [0, 0, 0, 0])
    with pytest.raises(ValueError, match="samples"):
        robot.assembly_modes([0.25] * 3, GOOD3, samples=2)


def test_files(tmp_path, models):
    with pytest.raises(FileNotFoundError, match="does-not-exist"):
        rb.load_robossis(tmp_path / "does-not-exist.urdf")
    with pytest.raises(FileNotFoundError):
        rb.load_sigma7(str(tmp_path / "does-not-exist.urdf"))
    with pytest.raises(FileNotFoundError):
        rb.CsvReplayScript(tmp_path / "missing.csv")
    bad = tmp_path / "bad.urdf"
    bad.write_text("this is not xml")
    with pytest.raises(ValueError):
        rb.load_robossis(bad)
    with pytest.raises(ValueError):
        rb.load_sigma7(bad)
    with pytest.raises(ValueError):
        rb.load_robossis_from_string("<robot name='x'/>")
    text = open(rb.default_robossis_urdf_path()).read().replace('name="leg2_psi"', 'name="leg2_psi_renamed"', 1)
    with pytest.raises(ValueError, match="leg2_psi"):
        rb.load_robossis_from_string(text)
    with pytest.raises(ValueError):
        rb.load_robossis(42)
