"""SessionRecorder.device_deviation (Fig. 5C: robot vs the scaled device motion before the velocity caps) against
the closed form of a constant-velocity hand above the cap, next to tracking_error (robot vs the capped target)."""
import numpy as np
import pytest

import robossis as rb


class LineDevice(rb.HapticDevice):
    """The handle moves at a constant velocity from the origin, one sample per read every `period`."""

    def __init__(self, velocity, period=0.001):
        super().__init__()
        self.n = 0
        self.velocity = np.asarray(velocity, dtype=float)
        self.period = period

    def read(self):
        self.n += 1
        t = self.n * self.period
        return rb.DeviceReading(sequence=self.n, time=t, position=self.velocity * t, rotation=np.eye(3),
                                linear_velocity=self.velocity)

    def write(self, command):
        return rb.DeviceResult.OK


def registration():
    return rb.so3_exp([np.pi / 2, 0, 0])  # device y -> robot z: the distal fragment moves away, no contact


def run(robot_scene, v, v_max, scale, ticks, with_mapper=True):
    mapper = rb.TeleopMapper(v_max, 10.0, scale)
    mapper.set_registration(registration())
    device = LineDevice([0.0, v, 0.0])  # kept referenced while the loop runs (its Python half lives here)
    loop = rb.HapticLoop(robot_scene, device, mapper, drive="ideal")
    loop.start()
    rec = rb.SessionRecorder(ticks, loop.mapper if with_mapper else None)
    loop.run(ticks, 0.001, rec)
    return rec


def test_deviation_grows_as_the_excess_speed_above_the_cap(robot, robot_scene):
    # 40 mm/s at the hand, scale 0.5, cap 10 mm/s: the reference runs 10 mm/s ahead of the (ideal) robot, so the
    # deviation at row k is 10 mm/s * k * 1 ms while the tracking error against the capped target stays 0.
    s, v, v_max, n = 0.5, 0.040, 0.010, 300
    rec = run(robot_scene, v, v_max, s, n)
    a = rec.arrays()
    k = np.arange(n)
    np.testing.assert_allclose(a["deviation_trans"], (s * v - v_max) * k * 1e-3, atol=1e-9)
    np.testing.assert_allclose(a["ref_z"] - a["rob_z"], (s * v - v_max) * k * 1e-3, atol=1e-9)
    assert np.all(a["err_trans"] < 1e-9)
    assert np.all(a["lin_capped"] == 1)
    d, e = rec.device_deviation(), rec.tracking_error()
    assert d["samples"] == n
    assert d["max_translation_mm"] == pytest.approx(1e3 * (s * v - v_max) * (n - 1) * 1e-3, abs=1e-6)
    assert e["max_translation_mm"] < 1e-6
    assert rec.device_deviation(from_time=0.2005)["samples"] == 100
    assert rb.SessionRecorder.columns[-8:] == ["ref_x", "ref_y", "ref_z", "ref_rx", "ref_ry", "ref_rz",
                                               "deviation_trans", "deviation_rot"]


def test_below_the_cap_the_deviation_is_zero_for_an_ideal_robot(robot_scene):
    rec = run(robot_scene, 0.010, 0.050, 0.5, 200)
    assert rec.device_deviation()["max_translation_mm"] < 1e-6
    # Without the mapper the registration is taken as the identity: the reference goes along y instead of z.
    plain = run(robot_scene, 0.010, 0.050, 0.5, 200, with_mapper=False)
    assert plain.arrays()["deviation_trans"][-1] == pytest.approx(np.sqrt(2) * 0.5 * 0.010 * 199e-3, abs=1e-9)


def test_bad_mapper_argument_is_a_value_error():
    with pytest.raises(ValueError, match="mapper: expected a TeleopMapper or None"):
        rb.SessionRecorder(10, "so3")
    with pytest.raises(ValueError, match="from_time"):
        rb.SessionRecorder(10).device_deviation(float("nan"))
