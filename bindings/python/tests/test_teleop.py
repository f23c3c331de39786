import csv

import numpy as np
import pytest

import robossis as rb
from conftest import rodrigues


def test_mapper_below_caps_follows_scaled_increments(rng):
    m = rb.TeleopMapper(1.0, 10.0, scale=0.5)
    P0 = np.array([0, 0, 0.25])
    m.reset(np.zeros(3), np.eye(3), P0, np.eye(3))
    p, R = np.zeros(3), np.eye(3)
    Pr, Rr = P0.copy(), np.eye(3)
    for _ in range(50):
        dp = rng.uniform(-1e-4, 1e-4, size=3)
        dR = rodrigues(rng.uniform(-1e-3, 1e-3, size=3))
        p, R = p + dp, dR @ R
        Pr, Rr = Pr + 0.5 * dp, dR @ Rr
        out_p, out_R = m.step(p, R, 0.001)
        np.testing.assert_allclose(out_p, Pr, atol=1e-12)
        np.testing.assert_allclose(out_R, Rr, atol=1e-12)


def test_mapper_cap_limits_speed():
    m = rb.TeleopMapper(0.01, 1.0)
    m.reset(np.zeros(3), np.eye(3), np.zeros(3), np.eye(3))
    out = m.step_detailed([0.001, 0, 0], np.eye(3), 0.001)  # 1 m/s requested
    assert out.linear_capped and out.status == "ok"
    assert np.linalg.norm(out.linear_increment) / 0.001 == pytest.approx(0.01, abs=1e-12)


def test_mapper_clutch_holds():
    m = rb.TeleopMapper(1.0, 1.0)
    assert not m.is_reset
    with pytest.raises(ValueError, match="reset"):
        m.step_detailed([0.001, 0, 0], np.eye(3), 0.001)
    m.reset(np.zeros(3), np.eye(3), np.zeros(3), np.eye(3))
    assert m.is_reset and not m.clutched
    m.set_clutch(True)
    assert m.clutched
    p, _ = m.step([0.0005, 0, 0], np.eye(3), 0.001)
    np.testing.assert_array_equal(p, 0)
    m.set_clutch(False)
    p, _ = m.step([0.0006, 0, 0], np.eye(3), 0.001)  # no jump: only the increment after re-engaging
    np.testing.assert_allclose(p, [0.0001, 0, 0], atol=1e-15)


def rpy_matrix(a, b, g):
    """Rz(g) Ry(b) Rx(a), written out from the elementary rotations (the paper's roll-pitch-yaw)."""
    ca, sa, cb, sb, cg, sg = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    Rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
    Ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    Rz = np.array([[cg, -sg, 0], [sg, cg, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def test_mapper_scale_rotation_scale_and_registration():
    m = rb.TeleopMapper(100.0, 1000.0)  # caps far above the speeds used
    P0, R0 = np.array([0.01, 0, 0.25]), rodrigues([0.1, 0, 0])
    m.reset(np.zeros(3), np.eye(3), P0, R0)
    m.set_scale(0.25)
    m.set_rotation_scale(0.5)
    assert m.scale == 0.25 and m.rotation_scale == 0.5
    dp, w = np.array([0.002, -0.001, 0.003]), np.array([0.01, -0.02, 0.015])
    p, R = m.step(dp, rodrigues(w), 0.001)
    np.testing.assert_allclose(p, P0 + 0.25 * dp, atol=1e-15)
    np.testing.assert_allclose(R, rodrigues(0.5 * w) @ R0, atol=1e-14)
    # Changing the scales never moves the robot: the same device pose again is a zero increment.
    m.set_scale(2.0)
    m.set_rotation_scale(1.0)
    p1, R1 = m.step(dp, rodrigues(w), 0.001)
    np.testing.assert_allclose(p1, p, atol=1e-15)
    np.testing.assert_allclose(R1, R, atol=1e-14)
    # Registration R_FD = Rz(90 deg): device x is robot y, device y is robot -x.
    Rz90 = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
    m.set_registration(Rz90)
    np.testing.assert_allclose(m.registration, Rz90, atol=1e-15)
    p2, R2 = m.step(dp + [0.001, 0, 0], rodrigues([0.02, 0, 0]) @ rodrigues(w), 0.001)
    np.testing.assert_allclose(p2, p1 + [0, 2.0 * 0.001, 0], atol=1e-15)
    np.testing.assert_allclose(R2, rodrigues([0, 0.02, 0]) @ R1, atol=1e-14)
    for setter, value, name in ((m.set_scale, 0.0, "scale"), (m.set_rotation_scale, -1.0, "rotation_scale"),
                                (m.set_scale, float("nan"), "scale")):
        with pytest.raises(ValueError, match=name):
            setter(value)
    assert m.scale == 2.0 and m.rotation_scale == 1.0


def test_mapper_set_max_velocities_caps_each_part():
    m = rb.TeleopMapper(100.0, 1000.0)
    m.reset(np.zeros(3), np.eye(3), np.zeros(3), np.eye(3))
    m.set_max_velocities(0.02, 0.5)
    assert m.max_linear_velocity == 0.02 and m.max_angular_velocity == 0.5
    dp, w, dt = np.array([0.0006, 0.0008, 0]), np.array([0, 0, 0.01]), 0.001  # 1 m/s and 10 rad/s requested
    out = m.step_detailed(dp, rodrigues(w), dt)
    assert out.status == "ok" and out.linear_capped and out.angular_capped
    assert out.linear_scale == pytest.approx(0.02 / 1.0, rel=1e-12)
    assert out.angular_scale == pytest.approx(0.5 / 10.0, rel=1e-12)
    # Capped to Max dt along the requested direction.
    np.testing.assert_allclose(out.linear_increment, 0.02 * dt * dp / np.linalg.norm(dp), atol=1e-17)
    np.testing.assert_allclose(out.angular_increment, [0, 0, 0.5 * dt], atol=1e-15)
    np.testing.assert_allclose(out.robot_rotation, rodrigues([0, 0, 0.5 * dt]), atol=1e-15)
    m.set_max_velocities(float("inf"), float("inf"))  # no caps: the full increment
    out = m.step_detailed(2 * dp, rodrigues(2 * w), dt)
    assert not out.linear_capped and not out.angular_capped and out.linear_scale == 1.0
    np.testing.assert_allclose(out.linear_increment, dp, atol=1e-17)
    with pytest.raises(ValueError, match="max_linear_velocity = 0"):
        m.set_max_velocities(0.0, 1.0)
    with pytest.raises(ValueError, match="max_angular_velocity = -1"):
        m.set_max_velocities(1.0, -1.0)


def test_mapper_locks_zero_components_in_robot_frame():
    m = rb.TeleopMapper(100.0, 1000.0)
    P0 = np.array([0, 0, 0.25])
    m.reset(np.zeros(3), np.eye(3), P0, np.eye(3))
    m.set_locks(rb.LOCK_X | rb.LOCK_RZ)
    assert m.locks == 1 | 32
    dp, w = np.array([1e-4, 2e-4, 3e-4]), np.array([1e-3, 2e-3, 3e-3])
    p, R = m.step(dp, rodrigues(w), 0.001)
    np.testing.assert_allclose(p, P0 + [0, 2e-4, 3e-4], atol=1e-16)
    np.testing.assert_allclose(R, rodrigues([1e-3, 2e-3, 0]), atol=1e-15)
    m.set_locks(rb.LOCK_TRANSLATION)
    p2, _ = m.step(2 * dp, rodrigues(w), 0.001)
    np.testing.assert_array_equal(p2, p)
    with pytest.raises(ValueError, match="mask = 64"):
        m.set_locks(64)


def test_mapper_paper_mode_adds_rpy_increments():
    R0, D0 = rpy_matrix(0.1, 0.2, 0.3), rpy_matrix(-0.2, 0.4, 1.0)
    D1 = rpy_matrix(-0.2 + 0.05, 0.4 - 0.03, 1.0 + 0.02)
    m = rb.TeleopMapper(100.0, 1000.0)
    assert m.mode == "so3"
    m.set_mode("paper")
    assert m.mode == "paper"
    m.reset(np.zeros(3), D0, np.zeros(3), R0)
    _, R = m.step(np.zeros(3), D1, 0.001)
    # Eq. 1: the robot's roll/pitch/yaw move by the device's roll/pitch/yaw increments.
    np.testing.assert_allclose(R, rpy_matrix(0.15, 0.17, 0.32), atol=1e-14)
    m.set_rotation_scale(0.5)
    D2 = rpy_matrix(-0.15 + 0.04, 0.37, 1.02)
    _, R = m.step(np.zeros(3), D2, 0.001)
    np.testing.assert_allclose(R, rpy_matrix(0.15 + 0.02, 0.17, 0.32), atol=1e-14)
    # The same device motion in so3 mode: R_robot <- (D1 D0^T) R0, a different rotation (Euler increments
    # are not rotations).
    so3 = rb.TeleopMapper(100.0, 1000.0)
    so3.reset(np.zeros(3), D0, np.zeros(3), R0)
    _, Rs = so3.step(np.zeros(3), D1, 0.001)
    np.testing.assert_allclose(Rs, D1 @ D0.T @ R0, atol=1e-14)
    assert np.abs(Rs - rpy_matrix(0.15, 0.17, 0.32)).max() > 1e-3
    # Switching modes never moves the robot; afterwards the increments are so3 ones.
    m.set_mode("so3")
    _, Rm = m.step(np.zeros(3), D2, 0.001)
    np.testing.assert_allclose(Rm, R, atol=1e-14)
    m.set_rotation_scale(1.0)
    _, Rn = m.step(np.zeros(3), rodrigues([0, 0.01, 0]) @ D2, 0.001)
    np.testing.assert_allclose(Rn, rodrigues([0, 0.01, 0]) @ R, atol=1e-14)
    with pytest.raises(ValueError, match="mode"):
        m.set_mode("euler")


def test_mapper_workspace_guard_modes(robot):
    # Straight up from home (R = I) every leg is vertical, d_i = z, so the stroke limit 0.33 m is reached at
    # z = 0.33: a 100 mm step from z0 = 0.25 m is cut at the fraction (0.33 - 0.25) / 0.1 = 0.8.
    d_max = robot.length_limits[0, 1]
    z0 = robot.home_position[2]
    step = np.array([0, 0, 0.1])

    def mapper(mode):
        m = rb.TeleopMapper(1000.0, 1000.0)
        m.set_workspace_guard(robot, mode)
        assert m.workspace_guard == mode
        m.reset(np.zeros(3), np.eye(3), robot.home_position, robot.home_rotation)
        return m

    out = mapper("boundary").step_detailed(step, np.eye(3), 0.001)
    assert out.status == "unreachable: boundary" and out.guarded and not out.refused
    assert out.guard_fraction == pytest.approx((d_max - z0) / 0.1, abs=1e-8)
    np.testing.assert_allclose(out.robot_position, [0, 0, d_max], atol=1e-9)
    assert robot.reachable(out.robot_position, out.robot_rotation)
    out = mapper("hold").step_detailed(step, np.eye(3), 0.001)
    assert out.status == "unreachable: held" and out.guard_fraction == 0.0
    np.testing.assert_array_equal(out.robot_position, robot.home_position)
    out = mapper("off").step_detailed(step, np.eye(3), 0.001)
    assert out.status == "ok" and out.guard_fraction == 1.0
    np.testing.assert_allclose(out.robot_position, robot.home_position + step, atol=1e-15)
    assert not robot.reachable(out.robot_position, out.robot_rotation)
    # Turned off after being on: the same unreachable target now passes.
    m = mapper("hold")
    m.set_workspace_guard(robot, "off")
    assert m.workspace_guard == "off"
    np.testing.assert_allclose(m.step(step, np.eye(3), 0.001)[0], robot.home_position + step, atol=1e-15)
    with pytest.raises(ValueError, match="guard"):
        m.set_workspace_guard(robot, "sometimes")


def run_session(robot_scene, sigma7, seconds=None):
    R_FD = rb.so3_exp([0, 0, np.pi / 2])
    script = rb.fracture_reduction_script(femur_axis=R_FD.T @ [0, 0, 1], lateral_direction=R_FD.T @ [0, 1, 0],
                                          derotation=0.14, lateral=-0.004)
    dev = rb.SimulatedSigma7(sigma7, script)
    mapper = rb.TeleopMapper(0.025, 0.3, 0.5)
    mapper.set_registration(R_FD)
    mapper.set_workspace_guard(robot_scene.robot, "boundary")
    start = rb.Pose(robot_scene.robot.home_position + [0, 0.002, 0], rb.so3_exp([0, 0, -0.14]))
    loop = rb.HapticLoop(robot_scene, dev, mapper, start_pose=start)
    loop.start()
    n = int((seconds or script.duration + 0.5) / 0.001)
    rec = rb.SessionRecorder(n)
    loop.run(n, 0.001, rec)
    return rec, loop


def test_recording_arrays_agree_with_csv(robot_scene, sigma7, out_dir):
    rec, loop = run_session(robot_scene, sigma7)
    path = out_dir / "pytest_session.csv"
    rec.write_csv(path)
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    assert header == rb.SessionRecorder.columns
    a = rec.arrays()
    assert body.shape == (len(rec), len(header))
    for j, name in enumerate(header):
        # The CSV prints 6-12 significant digits; compare at that precision.
        np.testing.assert_allclose(body[:, j], a[name], rtol=6e-6, atol=1e-8, err_msg=name)
    np.testing.assert_array_equal(rec.array(), np.column_stack([a[c] for c in header]))
    s = rec.summary()
    assert s["ticks"] == len(rec) and s["contact_time"] > 0 and s["max_penetration"] < 0.01
    assert s["peak_force"] == pytest.approx(np.max(np.linalg.norm(np.column_stack([a["fx"], a["fy"], a["fz"]]), axis=1)), rel=1e-9)
    e = rec.tracking_error()
    err = a["err_trans"] * 1e3
    assert e["max_translation_mm"] == pytest.approx(err.max(), rel=1e-9)
    assert e["rms_translation_mm"] == pytest.approx(np.sqrt(np.mean(err ** 2)), rel=1e-9)
    # The replay script reads the recorded device motion back.
    replay = rb.CsvReplayScript(path)
    assert len(replay) == len(rec)
    p, R, g, b = replay.sample(a["time"][100] - a["time"][0])
    np.testing.assert_allclose(p, [a["dev_x"][100], a["dev_y"][100], a["dev_z"][100]], atol=1e-8)


def test_tick_by_tick_equals_run(robot, robot_scene, sigma7):
    rec1, _ = run_session(robot_scene, sigma7, seconds=0.3)
    R_FD = rb.so3_exp([0, 0, np.pi / 2])
    script = rb.fracture_reduction_script(femur_axis=R_FD.T @ [0, 0, 1], lateral_direction=R_FD.T @ [0, 1, 0],
                                          derotation=0.14, lateral=-0.004)
    dev = rb.SimulatedSigma7(sigma7, script)
    mapper = rb.TeleopMapper(0.025, 0.3, 0.5)
    mapper.set_registration(R_FD)
    mapper.set_workspace_guard(robot, "boundary")
    loop = rb.HapticLoop(robot_scene, dev, mapper, start_pose=rb.Pose(robot.home_position + [0, 0.002, 0], rb.so3_exp([0, 0, -0.14])))
    loop.start()
    rec2 = rb.SessionRecorder(300)
    for _ in range(300):
        rec2.record(loop.tick(0.001))
    np.testing.assert_array_equal(rec1.array(), rec2.array())


def test_loop_runner_smoke(robot_scene, sigma7):
    # Smoke test only (not a benchmark): the thread runs, publishes snapshots and stops.
    import time
    script = rb.SineScript(None, [0.005, 0, 0, 0, 0, 0], [0.5] * 6, None, 10.0)
    dev = rb.SimulatedSigma7(sigma7, script)
    loop = rb.HapticLoop(robot_scene, dev, rb.TeleopMapper(0.05, 1.0))
    loop.start()
    runner = rb.LoopRunner(loop, rate_hz=1000.0)
    assert runner.latest() is None
    runner.start()
    time.sleep(0.3)
    runner.stop()
    st = runner.statistics()
    assert not runner.running and st["ticks"] > 50
    assert st["latency_p50"] > 0 and st["period"] == pytest.approx(1e-3)
    snap = runner.latest()
    assert snap is not None and snap.tick == st["ticks"]
    with pytest.raises(ValueError, match="rate"):
        rb.LoopRunner(loop, rate_hz=1e5)


def push_loop(robot_scene, sigma7, **kwargs):
    # The hand pushes along device -y (robot -z with this registration): into the shaft contact after 10 mm.
    script = rb.LineScript(rb.Pose(), rb.Pose([0, -0.03, 0], np.eye(3)), 0.5)
    mapper = rb.TeleopMapper(1.0, 10.0, 0.5)
    mapper.set_registration(rodrigues([np.pi / 2, 0, 0]))
    loop = rb.HapticLoop(robot_scene, rb.SimulatedSigma7(sigma7, script), mapper, drive="ideal", **kwargs)
    loop.start()
    return loop


def test_loop_slew_limit_and_invalid_dt(robot_scene, sigma7):
    rate, dt = 100.0, 0.001
    loop = push_loop(robot_scene, sigma7, force_rate_limit=rate)
    f_prev, limited = np.zeros(3), 0
    for _ in range(1500):
        s = loop.tick(dt)
        assert np.linalg.norm(s.command.force_D - f_prev) <= rate * dt + 1e-12
        f_prev = s.command.force_D
        limited += s.force_slew_limited
    assert limited > 0 and s.counters["force_slew_limited"] == limited
    assert np.linalg.norm(f_prev) > 0.5
    s = loop.tick(0.0)  # invalid dt: zero written, and the snapshot says so
    assert s.status == "invalid dt"
    np.testing.assert_array_equal(s.command.force_D, 0.0)


def test_loop_stability_guard_reruns_on_scale_change(robot_scene, sigma7):
    loop = push_loop(robot_scene, sigma7)
    st = loop.snapshot.stability
    # paper k = 1000 N/m at s = 0.5: the hand feels 500 N/m = half the sigma.7's 4000 N/m scaled to 1 kHz
    assert st["hand_stiffness"] == pytest.approx(500.0) and st["stiffness_limit"] == pytest.approx(500.0)
    assert st["scale"] == 0.5 and loop.snapshot.counters["stability_checks"] == 1
    st = loop.set_motion_scale(1.0)
    assert st["scale"] == 1.0 and st["hand_stiffness"] == pytest.approx(1000.0) and not st["device_limits_ok"]
    assert st["stiffness_in_use"] == 1000.0  # 'warn': reported, not applied
    assert loop.snapshot.counters["stability_checks"] == 2
    clamp = push_loop(robot_scene, sigma7, stability="clamp")
    assert clamp.snapshot.stability["clamped"] and clamp.snapshot.stability["stiffness_in_use"] < 1000.0
    with pytest.raises(ValueError, match="stability guard"):
        push_loop(robot_scene, sigma7, stability="refuse")
    with pytest.raises(ValueError, match="stability"):
        push_loop(robot_scene, sigma7, stability="sometimes")
    with pytest.raises(ValueError, match="force_rate_limit"):
        push_loop(robot_scene, sigma7, force_rate_limit=-1.0)


def test_loop_passivity_controller_reports_energy(robot_scene, sigma7):
    loop = push_loop(robot_scene, sigma7, passivity=True, damping=0.0)
    s = loop.run(1500, 0.001)
    assert s.counters["contact"] > 0
    assert np.isfinite(s.passivity_energy) and s.passivity_dissipated >= 0.0
    off = push_loop(robot_scene, sigma7, damping=0.0).run(1500, 0.001)
    assert off.passivity_energy == 0.0 and off.counters["passivity_damped"] == 0


def test_loop_stale_latch_and_reenable(robot_scene, sigma7):
    # A freeze longer than stale_timeout latches; the data coming back changes nothing until reenable().
    dt, rise = 0.001, 0.1
    loop = push_loop(robot_scene, sigma7, stale_timeout=0.0105, force_enable_threshold=0.0, force_rise_time=rise)
    s = loop.run(800, dt)
    assert s.contact_count >= 1 and np.linalg.norm(s.command.force_D) > 0.5
    held = s.X_FM_command.position.copy()
    loop.device.inject_fault("freeze")
    for k in range(1, 11):  # 10 ms < 10.5 ms: stale, not latched
        s = loop.tick(dt)
        assert s.status == "stale data" and not s.fault_latched
        assert s.stale_time == pytest.approx(k * dt, abs=1e-12)
    s = loop.tick(dt)
    assert s.status == "fault latched" and s.fault_latched and loop.fault_latched
    assert s.latched_fault == "stale" and s.latched_device_reason == rb.FaultReason.STALE_DATA
    assert s.counters["fault_latches"] == 1
    with pytest.raises(ValueError, match="'stale'.*did not advance"):
        loop.reenable()
    loop.device.clear_fault()
    for _ in range(30):
        s = loop.tick(dt)
        assert s.status == "fault latched"
        np.testing.assert_array_equal(s.command.force_D, 0.0)
        np.testing.assert_array_equal(s.X_FM_command.position, held)
    assert s.counters["latched_ticks"] == 31
    loop.reenable()
    assert not loop.fault_latched and loop.snapshot.counters["reenables"] == 1
    anchor = loop.snapshot.reading.position.copy()
    s = loop.tick(dt)
    assert s.status == "ok"
    # one increment from the re-anchored handle (scale 0.5), and the rise from 0
    assert np.linalg.norm(s.X_FM_command.position - held) == pytest.approx(0.5 * np.linalg.norm(s.reading.position - anchor), abs=1e-12)
    assert s.force_ramp == pytest.approx(dt / rise, abs=1e-9)
    np.testing.assert_allclose(s.command.force_D, s.force_ramp * s.force_D_request, atol=1e-12)


def test_loop_disconnect_latches_then_enable_wait(robot_scene, sigma7):
    dt = 0.001
    loop = push_loop(robot_scene, sigma7)  # defaults: device faults latch, 1 N enable wait
    loop.run(800, dt)
    loop.device.inject_fault("disconnect")
    s = loop.tick(dt)
    assert s.status == "fault latched" and s.latched_fault == "disconnected"
    assert s.latched_device_reason == rb.FaultReason.DISCONNECTED
    np.testing.assert_array_equal(s.command.force_D, 0.0)
    with pytest.raises(ValueError, match="'disconnected'.*enable_forces failed"):
        loop.reenable()
    loop.device.clear_fault()
    assert loop.tick(dt).status == "fault latched"
    loop.reenable()
    # The hand still presses into the bone (request above 1 N): the rise waits, zero is written.
    for _ in range(50):
        s = loop.tick(dt)
        assert s.status == "ok" and s.force_waiting
        assert np.linalg.norm(s.force_D_request) > 1.0
        np.testing.assert_array_equal(s.command.force_D, 0.0)
    assert s.counters["force_wait_ticks"] == 50 and s.counters["reenables"] == 1


def test_loop_safety_keywords_validated(robot_scene, sigma7):
    dev = rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0))
    with pytest.raises(ValueError, match="stale_timeout"):
        rb.HapticLoop(robot_scene, dev, rb.TeleopMapper(0.05, 1.0), stale_timeout=0.0)
    with pytest.raises(ValueError, match="force_enable_threshold"):
        rb.HapticLoop(robot_scene, dev, rb.TeleopMapper(0.05, 1.0), force_enable_threshold=-1.0)
    loop = rb.HapticLoop(robot_scene, dev, rb.TeleopMapper(0.05, 1.0), stale_timeout=float("inf"), latch_device_faults=False)
    with pytest.raises(ValueError, match="start"):
        loop.reenable()


def leg_lengths(robot, P, R):
    return np.linalg.norm(P + (R @ robot.platform_anchors.T).T - robot.base_anchors, axis=1)


def rotation_angle(R):
    return np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))


def test_snapshot_joint_targets_tracking_and_efforts(robot, robot_scene, sigma7):
    for drive in ("ideal", "dynamic"):
        script = rb.LineScript(rb.Pose(), rb.Pose([0.004, -0.03, 0.002], rodrigues([0.05, 0, 0.1])), 0.5)
        mapper = rb.TeleopMapper(1.0, 10.0, 0.5)
        mapper.set_registration(rodrigues([np.pi / 2, 0, 0]))
        loop = rb.HapticLoop(robot_scene, rb.SimulatedSigma7(sigma7, script), mapper, drive=drive)
        assert not loop.started
        loop.start()
        assert loop.started
        moved = 0.0
        for _ in range(600):
            s = loop.tick(0.001)
            assert s.status == "ok" and s.ik_status == "ok" and s.fk_status == "converged"
            P_cmd, R_cmd = s.X_FM_command.position, s.X_FM_command.rotation
            P, R = s.X_FM.position, s.X_FM.rotation
            # Targets: the leg lengths of the mapper's pose; the achieved pose: the one whose legs the drives hold.
            np.testing.assert_allclose(s.q_target[[0, 2, 4]], leg_lengths(robot, P_cmd, R_cmd), atol=1e-14)
            np.testing.assert_allclose(s.q[[0, 2, 4]], leg_lengths(robot, P, R), atol=1e-9)
            assert s.tracking_translation == pytest.approx(np.linalg.norm(P_cmd - P), abs=1e-15)
            assert s.tracking_rotation == pytest.approx(rotation_angle(R_cmd.T @ R), abs=1e-7)
            # Efforts within the URDF ratings: 500 N per leg, 50 N m per actuated swing.
            assert np.all(np.abs(s.effort[[0, 2, 4]]) <= 500.0 + 1e-9) and np.all(np.abs(s.effort[[1, 3, 5]]) <= 50.0 + 1e-9)
            if drive == "ideal":
                np.testing.assert_array_equal(s.q, s.q_target)
                assert s.tracking_translation < 1e-9
            moved = max(moved, s.tracking_translation)
        assert np.linalg.norm(s.X_FM.position - robot.home_position) > 0.005  # the script did move the robot
        if drive == "dynamic":
            assert moved > 1e-6  # the drives lag their targets


def test_recorder_capacity_dropped_and_clear(robot_scene, sigma7):
    loop = rb.HapticLoop(robot_scene, rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0)), rb.TeleopMapper(0.05, 1.0))
    loop.start()
    rec = rb.SessionRecorder(10)
    loop.run(15, 0.001, rec)
    assert len(rec) == 10 and rec.dropped == 5
    np.testing.assert_allclose(rec.arrays()["time"], 0.001 * np.arange(1, 11), atol=1e-12)  # the first 10 kept
    rec.clear()
    assert len(rec) == 0 and rec.dropped == 0
    loop.run(3, 0.001, rec)
    assert len(rec) == 3 and rec.arrays()["time"][0] == pytest.approx(0.016)
