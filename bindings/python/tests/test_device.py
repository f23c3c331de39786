import numpy as np
import pytest

import robossis as rb


class ScriptedPythonDevice(rb.HapticDevice):
    """A device implemented in Python: follows a straight line in {D} and records every command."""

    def __init__(self, velocity=(0.0, 0.0, -0.01), fail_at=None, period=0.001):
        super().__init__()
        self.n = 0
        self.velocity = np.asarray(velocity, dtype=float)
        self.fail_at = fail_at
        self.period = period
        self.commands = []

    def capabilities(self):
        c = rb.sigma7_capabilities()
        c.name = "python-line"
        c.max_force = 5.0
        return c

    def read(self):
        self.n += 1
        if self.fail_at is not None and self.n == self.fail_at:
            raise RuntimeError("sensor unplugged")
        t = self.n * self.period
        return rb.DeviceReading(sequence=self.n, time=t, position=self.velocity * t, rotation=np.eye(3),
                                linear_velocity=self.velocity)

    def write(self, command):
        self.commands.append(command.force_D.copy())
        return rb.DeviceResult.OK


def test_null_device():
    d = rb.NullDevice()
    assert d.read() == rb.DeviceResult.NOT_OPEN
    assert d.open() == rb.DeviceResult.OK
    r = d.read()
    assert isinstance(r, rb.DeviceReading) and r.sequence == 1
    np.testing.assert_array_equal(r.position, 0)
    out = rb.poll_device(d, 4)
    np.testing.assert_array_equal(out["sequences"], [2, 3, 4, 5])
    assert np.all(out["read_results"] == int(rb.DeviceResult.OK))


def test_cpp_polls_python_device_and_maps_exceptions_to_fault():
    d = ScriptedPythonDevice(fail_at=3)
    assert d.open() == rb.DeviceResult.OK and d.state() == rb.DeviceState.DISABLED
    out = rb.poll_device(d, 5, rb.DeviceCommand(force_D=[1, 2, 3]))
    np.testing.assert_array_equal(out["read_results"], [0, 0, int(rb.DeviceResult.FAULT), 0, 0])
    np.testing.assert_array_equal(out["sequences"], [1, 2, 0, 4, 5])
    np.testing.assert_allclose(out["positions"][1], d.velocity * 0.002)
    assert len(d.commands) == 5 and np.all(np.array(d.commands) == [1, 2, 3])
    assert d.state() == rb.DeviceState.FAULT and d.fault_reason() == rb.FaultReason.OTHER
    assert "sensor unplugged" in d.fault_message()
    assert d.enable_forces(True) == rb.DeviceResult.OK and d.fault_reason() == rb.FaultReason.NONE


def test_wrong_return_type_is_a_fault_not_a_crash():
    class Bad(rb.HapticDevice):
        def read(self):
            return 42

        def write(self, command):
            return "nope"

    d = Bad()
    d.open()
    out = rb.poll_device(d, 2)
    assert np.all(out["read_results"] == int(rb.DeviceResult.FAULT))
    assert np.all(out["write_results"] == int(rb.DeviceResult.FAULT))
    assert "expected" in d.fault_message()


def test_python_device_drives_the_cpp_loop(robot, robot_scene):
    # The hand moves the distal fragment toward the proximal one (-z at 10 mm/s); the C++ loop reads the Python
    # device, maps, drives the robot and writes forces back through write().
    d = ScriptedPythonDevice(velocity=(0, 0, -0.01))
    mapper = rb.TeleopMapper(0.05, 1.0, 1.0)
    loop = rb.HapticLoop(robot_scene, d, mapper, drive="ideal", stiffness=1000.0, damping=0.0)
    loop.start()
    rec = rb.SessionRecorder(2000)
    last = loop.run(1000, 0.001, rec)
    assert last.status == "ok" and last.counters["ticks"] == 1000
    a = rec.arrays()
    # Ideal drive: the achieved robot z follows the device z (scale 1, identity registration).
    dz = a["dev_z"] - a["dev_z"][0]
    np.testing.assert_allclose(a["rob_z"] - a["rob_z"][0], dz, atol=1e-9)
    # After 7 mm the 5 mm gap closes: contact force on the distal fragment along +z, in the device too.
    assert a["contacts"].max() >= 1
    k = np.argmax(a["max_depth"])
    assert a["fz"][k] > 0 and a["dev_fz"][k] > 0
    assert len(d.commands) >= 1000
    np.testing.assert_allclose(d.commands[-1], [a["dev_fx"][-1], a["dev_fy"][-1], a["dev_fz"][-1]], atol=1e-12)


def test_loop_zero_force_when_python_device_faults(robot_scene):
    d = ScriptedPythonDevice(velocity=(0, 0, -0.01), fail_at=900)
    loop = rb.HapticLoop(robot_scene, d, rb.TeleopMapper(0.05, 1.0), drive="ideal")
    loop.start()
    loop.run(897, 0.001)
    s = loop.tick(0.001)
    assert s.contact_count >= 1 and np.linalg.norm(s.command.force_D) > 0
    s = loop.tick(0.001)  # read raises inside the C++ loop: a device fault, latched until reenable()
    assert s.status == "fault latched" and s.latched_fault == "device fault"
    assert s.latched_device_reason == rb.FaultReason.OTHER
    np.testing.assert_array_equal(s.command.force_D, 0)
    assert d.state() == rb.DeviceState.FAULT


def test_simulated_sigma7_faults(sigma7):
    script = rb.LineScript(rb.Pose(), rb.Pose([0.01, 0, 0], np.eye(3)), 1.0)
    d = rb.SimulatedSigma7(sigma7, script)
    d.open()
    d.enable_forces(True)
    r1 = d.read()
    j = sigma7.joints_from_state(r1.position, r1.rotation)
    np.testing.assert_allclose(np.r_[r1.delta_joints, r1.wrist_joints], j.joints[:6], atol=1e-9)
    d.inject_fault("freeze")
    assert d.read().sequence == d.read().sequence
    d.inject_fault("nan")
    assert np.isnan(d.read().position).all()
    d.inject_fault("disconnect")
    assert d.read() == rb.DeviceResult.FAULT and d.fault_reason() == rb.FaultReason.DISCONNECTED
    d.clear_fault()
    assert d.enable_forces(True) == rb.DeviceResult.OK
    assert isinstance(d.read(), rb.DeviceReading)


def test_python_device_on_the_runner_thread(robot_scene):
    # The C++ runner thread calls the Python device, taking the GIL per call; the main thread sleeps meanwhile.
    import time
    d = ScriptedPythonDevice(velocity=(0, 0, -0.001))
    loop = rb.HapticLoop(robot_scene, d, rb.TeleopMapper(0.05, 1.0), drive="ideal")
    loop.start()
    runner = rb.LoopRunner(loop, rate_hz=500.0)
    runner.start()
    time.sleep(0.3)
    del runner  # joins with the GIL released (the thread may be waiting for it inside read())
    assert d.n > 20 and len(d.commands) > 20
    assert loop.snapshot.status == "ok"


def minimum_jerk(t, duration):
    tau = min(max(t / duration, 0.0), 1.0)
    return 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5


def test_simulated_sigma7_output_saturation_expiry_and_hand(sigma7):
    # Without the hand model the handle follows the script exactly: a minimum-jerk line to x = 10 mm in 1 s.
    end = np.array([0.01, 0, 0])
    d = rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(end, np.eye(3)), 1.0), auto_advance=False, hand_model=False)
    caps = d.capabilities()
    assert (caps.max_force, caps.max_torque) == (12.0, 0.2)
    assert d.open() == rb.DeviceResult.OK and d.enable_forces(True) == rb.DeviceResult.OK
    assert d.injected_fault == "none"
    # 50 N requested along (0.6, 0.8, 0): saturated to 12 N along the same direction; 1 N m to 0.2 N m.
    assert d.write(rb.DeviceCommand(force_D=[30, 40, 0], torque_D=[0, 0, 1.0], expiry=0.4505)) == rb.DeviceResult.OK
    for k in range(1, 401):
        d.advance(0.001)
        t = k * 0.001
        assert d.time == pytest.approx(t, abs=1e-12)
        np.testing.assert_allclose(d.hand_position, minimum_jerk(t, 1.0) * end, atol=1e-15)
        np.testing.assert_allclose(d.hand_rotation, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(d.applied_force, [7.2, 9.6, 0], atol=1e-12)
    np.testing.assert_allclose(d.applied_torque, [0, 0, 0.2], atol=1e-15)
    assert d.force_saturated and d.expired_ticks == 0
    # The reported joints are those of the handle pose (the device's own kinematics).
    st = sigma7.state_from_joints(d.joints)
    np.testing.assert_allclose(st.position, d.hand_position, atol=1e-12)
    # Past the expiry nothing is applied, and every such step is counted: of the steps starting at 0.400 ... 0.599 s,
    # the 51 up to 0.450 s still apply the command.
    for _ in range(200):
        d.advance(0.001)
    np.testing.assert_array_equal(d.applied_force, 0)
    assert d.expired_ticks == 200 - 51
    # A command within the limit is applied as is.
    d.write(rb.DeviceCommand(force_D=[1.0, -2.0, 0.5], expiry=10.0))
    d.advance(0.001)
    np.testing.assert_allclose(d.applied_force, [1.0, -2.0, 0.5], atol=0)
    assert not d.force_saturated
    d.inject_fault("freeze")
    assert d.injected_fault == "freeze"


def test_simulated_sigma7_timing_jitter(sigma7):
    d = rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0), sample_period=0.001, seed=3)
    d.open()
    times = [d.read().time for _ in range(11)]
    np.testing.assert_allclose(np.diff(times), 0.001, atol=1e-15)
    d.set_timing_jitter(0.5)
    times = np.array([d.read().time for _ in range(2001)])
    dt = np.diff(times)
    # Uniform in 1 ms (1 + 0.5 u), u in [-1, 1]: within [0.5, 1.5] ms, mean 1 ms, standard deviation 0.5 / sqrt(3) ms.
    assert dt.min() >= 0.0005 - 1e-15 and dt.max() <= 0.0015 + 1e-15
    assert dt.mean() == pytest.approx(0.001, abs=4 * 0.5e-3 / np.sqrt(3) / np.sqrt(2000))
    assert dt.std() == pytest.approx(0.5e-3 / np.sqrt(3), rel=0.05)
    with pytest.raises(ValueError, match="jitter = 0.95"):
        d.set_timing_jitter(0.95)
