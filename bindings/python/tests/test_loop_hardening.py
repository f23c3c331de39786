"""Bad input through the Python bindings: device capabilities, reading times and command expiries that are not
finite, a dt beyond the loop's maximum, and a loop shared with a running LoopRunner."""
import math

import numpy as np
import pytest

import robossis as rb

BAD = [-1.0, math.nan, math.inf, -math.inf]


@pytest.mark.parametrize("field", ["max_force", "max_torque", "max_gripper_force"])
@pytest.mark.parametrize("value", BAD)
def test_capability_limits_must_be_finite_and_non_negative(field, value):
    c = rb.DeviceCapabilities()
    before = getattr(c, field)
    with pytest.raises(ValueError, match=f"{field} = .*expected a finite value >= 0"):
        setattr(c, field, value)
    assert getattr(c, field) == before
    setattr(c, field, 0.0)
    assert getattr(c, field) == 0.0


class BadCapsDevice(rb.HapticDevice):
    """Reports capabilities the binding cannot catch at construction (a field the setter does not guard)."""

    def capabilities(self):
        c = rb.DeviceCapabilities()
        c.rated_rate_hz = math.nan
        return c

    def read(self):
        return rb.DeviceReading(sequence=1, time=0.0)


def test_loop_refuses_a_device_with_bad_capabilities(robot_scene):
    with pytest.raises(ValueError, match="HapticLoop: device capabilities: rated_rate_hz = nan"):
        rb.HapticLoop(robot_scene, BadCapsDevice(), rb.TeleopMapper(0.05, 1.0))


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_reading_time_and_command_expiry_must_be_finite(value):
    with pytest.raises(ValueError, match="time = .* s; expected a finite value"):
        rb.DeviceReading(sequence=1, time=value)
    r = rb.DeviceReading(sequence=1, time=0.5)
    with pytest.raises(ValueError, match="time = "):
        r.time = value
    assert r.time == 0.5
    with pytest.raises(ValueError, match="expiry = .* s; expected a finite value"):
        rb.DeviceCommand(force_D=[0, 0, 1], expiry=value)
    c = rb.DeviceCommand(expiry=0.25)
    with pytest.raises(ValueError, match="expiry = "):
        c.expiry = value
    assert c.expiry == 0.25


def still_loop(robot_scene, sigma7):
    dev = rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0))
    loop = rb.HapticLoop(robot_scene, dev, rb.TeleopMapper(0.05, 1.0))
    loop.start()
    return loop


def test_dt_beyond_the_maximum_changes_nothing(robot_scene, sigma7):
    loop = still_loop(robot_scene, sigma7)
    before = loop.run(20, 0.001)
    for dt in [0.1000001, 5.0, 100.0, 1e308, math.inf, math.nan]:
        s = loop.tick(dt)
        assert s.status == "invalid dt"
        assert s.tick == before.tick and s.time == before.time
        np.testing.assert_array_equal(s.q, before.q)
        np.testing.assert_array_equal(s.command.force_D, 0)
    with pytest.raises(ValueError, match="dt = 0.5 s; expected at most 0.1 s"):
        loop.run(3, 0.5)
    assert loop.tick(0.1).status == "ok"


def test_runner_rate_and_exclusive_use_of_the_loop(robot_scene, sigma7):
    loop = still_loop(robot_scene, sigma7)
    for rate in [1e-9, 9.99, 4001.0]:
        with pytest.raises(ValueError, match=r"expected in \[10, 4000\]"):
            rb.LoopRunner(loop, rate_hz=rate)
    a = rb.LoopRunner(loop, rate_hz=1000.0)
    b = rb.LoopRunner(loop, rate_hz=1000.0)
    a.start()
    try:
        with pytest.raises(ValueError, match="a LoopRunner is running this loop"):
            b.start()
        for call in (lambda: loop.tick(0.001), lambda: loop.run(2, 0.001), loop.start, loop.reenable,
                     lambda: loop.set_motion_scale(0.5)):
            with pytest.raises(ValueError, match="a LoopRunner is running this loop"):
                call()
        # Reading the state the thread is writing would be a torn copy: refused, latest() is the way.
        for read in (lambda: loop.snapshot, lambda: loop.fault_latched, lambda: loop.mapper):
            with pytest.raises(ValueError, match="a LoopRunner is running this loop"):
                read()
        assert "run by a LoopRunner" in repr(loop)
    finally:
        a.stop()
    assert loop.tick(0.001).status == "ok"
    st = a.statistics()
    assert st["latency_range"] == 5e-3 and st["latency_overflows"] <= st["ticks"]
