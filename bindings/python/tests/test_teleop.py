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
    m.reset(np.zeros(3), np.eye(3), np.zeros(3), np.eye(3))
    m.set_clutch(True)
    p, _ = m.step([0.0005, 0, 0], np.eye(3), 0.001)
    np.testing.assert_array_equal(p, 0)
    m.set_clutch(False)
    p, _ = m.step([0.0006, 0, 0], np.eye(3), 0.001)  # no jump: only the increment after re-engaging
    np.testing.assert_allclose(p, [0.0001, 0, 0], atol=1e-15)


def run_session(robot, sigma7, seconds=None):
    R_FD = rb.so3_exp([0, 0, np.pi / 2])
    script = rb.fracture_reduction_script(femur_axis=R_FD.T @ [0, 0, 1], lateral_direction=R_FD.T @ [0, 1, 0],
                                          derotation=0.14, lateral=-0.004)
    dev = rb.SimulatedSigma7(sigma7, script)
    mapper = rb.TeleopMapper(0.025, 0.3, 0.5)
    mapper.set_registration(R_FD)
    mapper.set_workspace_guard(robot, "boundary")
    start = rb.Pose(robot.home_position + [0, 0.002, 0], rb.so3_exp([0, 0, -0.14]))
    loop = rb.HapticLoop(robot, dev, mapper, start_pose=start)
    loop.start()
    n = int((seconds or script.duration + 0.5) / 0.001)
    rec = rb.SessionRecorder(n)
    loop.run(n, 0.001, rec)
    return rec, loop


def test_recording_arrays_agree_with_csv(robot, sigma7, out_dir):
    rec, loop = run_session(robot, sigma7)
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


def test_tick_by_tick_equals_run(robot, sigma7):
    rec1, _ = run_session(robot, sigma7, seconds=0.3)
    R_FD = rb.so3_exp([0, 0, np.pi / 2])
    script = rb.fracture_reduction_script(femur_axis=R_FD.T @ [0, 0, 1], lateral_direction=R_FD.T @ [0, 1, 0],
                                          derotation=0.14, lateral=-0.004)
    dev = rb.SimulatedSigma7(sigma7, script)
    mapper = rb.TeleopMapper(0.025, 0.3, 0.5)
    mapper.set_registration(R_FD)
    mapper.set_workspace_guard(robot, "boundary")
    loop = rb.HapticLoop(robot, dev, mapper, start_pose=rb.Pose(robot.home_position + [0, 0.002, 0], rb.so3_exp([0, 0, -0.14])))
    loop.start()
    rec2 = rb.SessionRecorder(300)
    for _ in range(300):
        rec2.record(loop.tick(0.001))
    np.testing.assert_array_equal(rec1.array(), rec2.array())


def test_loop_runner_smoke(robot, sigma7):
    # Smoke test only (not a benchmark): the thread runs, publishes snapshots and stops.
    import time
    script = rb.SineScript(None, [0.005, 0, 0, 0, 0, 0], [0.5] * 6, None, 10.0)
    dev = rb.SimulatedSigma7(sigma7, script)
    loop = rb.HapticLoop(robot, dev, rb.TeleopMapper(0.05, 1.0))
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


def push_loop(robot, sigma7, **kwargs):
    # The hand pushes along device -y (robot -z with this registration): into the shaft contact after 10 mm.
    script = rb.LineScript(rb.Pose(), rb.Pose([0, -0.03, 0], np.eye(3)), 0.5)
    mapper = rb.TeleopMapper(1.0, 10.0, 0.5)
    mapper.set_registration(rodrigues([np.pi / 2, 0, 0]))
    loop = rb.HapticLoop(robot, rb.SimulatedSigma7(sigma7, script), mapper, drive="ideal", **kwargs)
    loop.start()
    return loop


def test_loop_slew_limit_and_invalid_dt(robot, sigma7):
    rate, dt = 100.0, 0.001
    loop = push_loop(robot, sigma7, force_rate_limit=rate)
    f_prev, limited = np.zeros(3), 0
    for _ in range(1500):
        s = loop.tick(dt)
        assert np.linalg.norm(s.command.force - f_prev) <= rate * dt + 1e-12
        f_prev = s.command.force
        limited += s.force_slew_limited
    assert limited > 0 and s.counters["force_slew_limited"] == limited
    assert np.linalg.norm(f_prev) > 0.5
    s = loop.tick(0.0)  # invalid dt: zero written, and the snapshot says so
    assert s.status == "invalid dt"
    np.testing.assert_array_equal(s.command.force, 0.0)


def test_loop_stability_guard_reruns_on_scale_change(robot, sigma7):
    loop = push_loop(robot, sigma7)
    st = loop.snapshot.stability
    # paper k = 1000 N/m at s = 0.5: the hand feels 500 N/m = half the sigma.7's 4000 N/m scaled to 1 kHz
    assert st["hand_stiffness"] == pytest.approx(500.0) and st["stiffness_limit"] == pytest.approx(500.0)
    assert st["scale"] == 0.5 and loop.snapshot.counters["stability_checks"] == 1
    st = loop.set_motion_scale(1.0)
    assert st["scale"] == 1.0 and st["hand_stiffness"] == pytest.approx(1000.0) and not st["device_limits_ok"]
    assert st["stiffness_in_use"] == 1000.0  # 'warn': reported, not applied
    assert loop.snapshot.counters["stability_checks"] == 2
    clamp = push_loop(robot, sigma7, stability="clamp")
    assert clamp.snapshot.stability["clamped"] and clamp.snapshot.stability["stiffness_in_use"] < 1000.0
    with pytest.raises(ValueError, match="stability guard"):
        push_loop(robot, sigma7, stability="refuse")
    with pytest.raises(ValueError, match="stability"):
        push_loop(robot, sigma7, stability="sometimes")
    with pytest.raises(ValueError, match="force_rate_limit"):
        push_loop(robot, sigma7, force_rate_limit=-1.0)


def test_loop_passivity_controller_reports_energy(robot, sigma7):
    loop = push_loop(robot, sigma7, passivity=True, damping=0.0)
    s = loop.run(1500, 0.001)
    assert s.counters["contact"] > 0
    assert np.isfinite(s.passivity_energy) and s.passivity_dissipated >= 0.0
    off = push_loop(robot, sigma7, damping=0.0).run(1500, 0.001)
    assert off.passivity_energy == 0.0 and off.counters["passivity_damped"] == 0


def test_loop_stale_latch_and_reenable(robot, sigma7):
    # A freeze longer than stale_timeout latches; the data coming back changes nothing until reenable().
    dt, rise = 0.001, 0.1
    loop = push_loop(robot, sigma7, stale_timeout=0.0105, force_enable_threshold=0.0, force_rise_time=rise)
    s = loop.run(800, dt)
    assert s.contact_count >= 1 and np.linalg.norm(s.command.force) > 0.5
    held = s.command_pose.position.copy()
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
        np.testing.assert_array_equal(s.command.force, 0.0)
        np.testing.assert_array_equal(s.command_pose.position, held)
    assert s.counters["latched_ticks"] == 31
    loop.reenable()
    assert not loop.fault_latched and loop.snapshot.counters["reenables"] == 1
    anchor = loop.snapshot.reading.position.copy()
    s = loop.tick(dt)
    assert s.status == "ok"
    # one increment from the re-anchored handle (scale 0.5), and the rise from 0
    assert np.linalg.norm(s.command_pose.position - held) == pytest.approx(0.5 * np.linalg.norm(s.reading.position - anchor), abs=1e-12)
    assert s.force_ramp == pytest.approx(dt / rise, abs=1e-9)
    np.testing.assert_allclose(s.command.force, s.force_ramp * s.force_request, atol=1e-12)


def test_loop_disconnect_latches_then_enable_wait(robot, sigma7):
    dt = 0.001
    loop = push_loop(robot, sigma7)  # defaults: device faults latch, 1 N enable wait
    loop.run(800, dt)
    loop.device.inject_fault("disconnect")
    s = loop.tick(dt)
    assert s.status == "fault latched" and s.latched_fault == "disconnected"
    assert s.latched_device_reason == rb.FaultReason.DISCONNECTED
    np.testing.assert_array_equal(s.command.force, 0.0)
    with pytest.raises(ValueError, match="'disconnected'.*enable_forces failed"):
        loop.reenable()
    loop.device.clear_fault()
    assert loop.tick(dt).status == "fault latched"
    loop.reenable()
    # The hand still presses into the bone (request above 1 N): the rise waits, zero is written.
    for _ in range(50):
        s = loop.tick(dt)
        assert s.status == "ok" and s.force_waiting
        assert np.linalg.norm(s.force_request) > 1.0
        np.testing.assert_array_equal(s.command.force, 0.0)
    assert s.counters["force_wait_ticks"] == 50 and s.counters["reenables"] == 1


def test_loop_safety_keywords_validated(robot, sigma7):
    dev = rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0))
    with pytest.raises(ValueError, match="stale_timeout"):
        rb.HapticLoop(robot, dev, rb.TeleopMapper(0.05, 1.0), stale_timeout=0.0)
    with pytest.raises(ValueError, match="force_enable_threshold"):
        rb.HapticLoop(robot, dev, rb.TeleopMapper(0.05, 1.0), force_enable_threshold=-1.0)
    loop = rb.HapticLoop(robot, dev, rb.TeleopMapper(0.05, 1.0), stale_timeout=float("inf"), latch_device_faults=False)
    with pytest.raises(ValueError, match="start"):
        loop.reenable()
