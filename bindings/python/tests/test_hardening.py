"""Hardening of the bindings: interpreter exit with a running LoopRunner, write failures of a Python device,
ownership of a Python device, Ctrl-C during HapticLoop.run, ValueError for bad integers, misuse errors.

The exit and Ctrl-C cases run a child interpreter (sys.executable) three times each: a crash there is an
abort of the whole process, which a test in this process could not report.
"""
import gc
import json
import os
import signal
import subprocess
import sys
import textwrap
import weakref

import numpy as np
import pytest

import robossis as rb

RUNS = 3

# The device the child scripts and the tests use: a straight line at 1 mm/s in {D}, one sample per read().
DEVICE_SOURCE = '''
import numpy as np
import robossis as rb

class LineDevice(rb.HapticDevice):
    def __init__(self, fail_write_at=None, bad_write_at=None):
        super().__init__()
        self.n = 0
        self.writes = 0
        self.fail_write_at = fail_write_at
        self.bad_write_at = bad_write_at

    def read(self):
        self.n += 1
        t = 1e-3 * self.n
        return rb.DeviceReading(sequence=self.n, time=t, position=[0.0, 0.0, -1e-3 * t], rotation=np.eye(3))

    def write(self, command):
        self.writes += 1
        if self.writes == self.fail_write_at:
            raise RuntimeError("amplifier tripped")
        if self.writes == self.bad_write_at:
            return "garbage"
        return None
'''
exec(DEVICE_SOURCE)  # defines LineDevice here too


def run_child(body, timeout=60):
    code = DEVICE_SOURCE + textwrap.dedent(body)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout,
                          env=dict(os.environ))


def assert_no_abort(p):
    assert p.returncode >= 0, f"child killed by signal {-p.returncode}; stderr:\n{p.stderr}"
    assert "FATAL" not in p.stderr and "Aborted" not in p.stderr and "terminate" not in p.stderr, p.stderr


# ---- 1. interpreter exit with a running LoopRunner driving a Python device --------------------------------------

RUNNER_SCRIPT = '''
import time
robot_scene = rb.load_robossis_scene()
device = LineDevice()
loop = rb.HapticLoop(robot_scene, device, rb.TeleopMapper(0.05, 1.0), drive="ideal")
loop.start()
runner = rb.LoopRunner(loop, rate_hz=1000.0)
runner.start()
time.sleep(0.2)
assert device.n > 20, device.n  # the runner thread is calling the Python device
print("calls", device.n, flush=True)
'''


@pytest.mark.parametrize("run", range(RUNS))
def test_exit_without_stop_is_clean(run):
    p = run_child(RUNNER_SCRIPT)
    assert_no_abort(p)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("calls ")


@pytest.mark.parametrize("run", range(RUNS))
def test_exit_with_uncaught_exception_is_clean(run):
    p = run_child(RUNNER_SCRIPT + 'raise RuntimeError("script failed")\n')
    assert_no_abort(p)
    # An uncaught exception exits with status 1 and its traceback, not with SIGABRT.
    assert p.returncode == 1, p.stderr
    assert "RuntimeError: script failed" in p.stderr


@pytest.mark.parametrize("run", range(RUNS))
def test_exit_with_runner_in_a_module_global_cycle_is_clean(run):
    # The runner is reachable only through a reference cycle: nothing destroys it before finalization.
    p = run_child(RUNNER_SCRIPT + textwrap.dedent('''
        class Holder:
            pass
        h = Holder()
        h.self = h
        h.runner = runner
        del runner
    '''))
    assert_no_abort(p)
    assert p.returncode == 0, p.stderr


@pytest.mark.parametrize("run", range(RUNS))
def test_ctrl_c_while_a_runner_runs_is_clean(run):
    # The usual script: the runner ticks, the main thread sleeps, the user presses Ctrl-C.
    p = run_child(RUNNER_SCRIPT + textwrap.dedent('''
        import os, signal, threading
        threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT)).start()
        time.sleep(30)
    '''))
    assert "FATAL" not in p.stderr and "Aborted" not in p.stderr and "terminate" not in p.stderr, p.stderr
    # An uncaught KeyboardInterrupt ends Python by SIGINT (not SIGABRT), after its traceback.
    assert p.returncode == -signal.SIGINT, (p.returncode, p.stderr)
    assert "KeyboardInterrupt" in p.stderr


def test_garbage_collected_runner_stops_calling_the_device(robot_scene):
    import time

    class Holder:
        pass

    device = LineDevice()
    loop = rb.HapticLoop(robot_scene, device, rb.TeleopMapper(0.05, 1.0), drive="ideal")
    loop.start()
    h = Holder()
    h.self = h
    h.runner = rb.LoopRunner(loop, rate_hz=1000.0)
    h.runner.start()
    time.sleep(0.1)
    assert device.n > 10
    del h
    gc.collect()  # the cycle's collection destroys the runner, which joins its thread
    n = device.n
    time.sleep(0.05)
    assert device.n == n


# ---- 2. a failed write() is a device fault the loop sees, as with the C callback device --------------------------

def make_loop(robot_scene, device, **kw):
    loop = rb.HapticLoop(robot_scene, device, rb.TeleopMapper(0.05, 1.0), drive="ideal", **kw)
    loop.start()  # start() writes once (zero force): write number 1
    return loop


@pytest.mark.parametrize("how", ["raises", "garbage"])
def test_failed_write_is_reported_by_the_next_read(robot_scene, how):
    d = LineDevice(**{"fail_write_at" if how == "raises" else "bad_write_at": 6})
    loop = make_loop(robot_scene, d, latch_device_faults=False)
    for _ in range(4):  # writes 2..5
        s = loop.tick(0.001)
        assert s.status == "ok" and s.write_result == rb.DeviceResult.OK
    s = loop.tick(0.001)  # write 6 fails; this tick's read was still good
    assert s.write_result == rb.DeviceResult.FAULT and s.status == "ok"
    assert d.state() == rb.DeviceState.FAULT and d.fault_reason() == rb.FaultReason.OTHER
    assert ("amplifier tripped" if how == "raises" else "expected a DeviceResult or None") in d.fault_message()
    # The fault stays until enable_forces(True): every read reports it, the loop writes zero force.
    for k in range(3):
        s = loop.tick(0.001)
        assert s.read_result == rb.DeviceResult.FAULT and s.status == "device error"
        assert s.write_result == rb.DeviceResult.FAULT and s.reading.state == rb.DeviceState.FAULT
        assert s.counters["device_errors"] == k + 1
        np.testing.assert_array_equal(s.command.force_D, 0)
    assert d.enable_forces(True) == rb.DeviceResult.OK
    s = loop.tick(0.001)
    assert s.status == "ok" and s.counters["device_errors"] == 3


def test_failed_write_latches_the_loop(robot_scene):
    d = LineDevice(fail_write_at=3)
    loop = make_loop(robot_scene, d)
    loop.tick(0.001)
    s = loop.tick(0.001)  # write 3 raises
    assert s.write_result == rb.DeviceResult.FAULT
    s = loop.tick(0.001)
    assert s.status == "fault latched" and s.latched_fault == "device fault"
    assert s.latched_device_reason == rb.FaultReason.OTHER
    assert s.counters["device_errors"] == 1 and s.counters["fault_latches"] == 1
    loop.reenable()  # enables the forces again, which clears the device fault
    s = loop.tick(0.001)
    assert s.status == "ok" and not s.fault_latched and d.state() == rb.DeviceState.ENABLED


def test_write_returning_fault_is_a_fault(robot):
    class FaultyWrite(LineDevice):
        def write(self, command):
            return rb.DeviceResult.FAULT

    d = FaultyWrite()
    d.open()
    d.enable_forces(True)
    # Through the C++ entry points (what the loop calls), not the Python methods themselves.
    assert rb.HapticDevice.write(d, rb.DeviceCommand()) == rb.DeviceResult.FAULT
    assert rb.HapticDevice.read(d) == rb.DeviceResult.FAULT and d.state() == rb.DeviceState.FAULT
    assert "DeviceResult.FAULT" in d.fault_message()
    assert d.enable_forces(True) == rb.DeviceResult.OK
    assert isinstance(rb.HapticDevice.read(d), rb.DeviceReading)


# ---- 3. the loop keeps the Python device alive --------------------------------------------------------------------

def test_loop_keeps_a_python_device_alive(robot_scene):
    d = LineDevice()
    ref = weakref.ref(d)
    loop = rb.HapticLoop(robot_scene, d, rb.TeleopMapper(0.05, 1.0), drive="ideal")
    del d
    gc.collect()
    assert ref() is not None
    loop.start()
    s = loop.run(50, 0.001)
    assert s.status == "ok" and s.counters["device_errors"] == 0
    assert loop.device is ref() and ref().n == 51  # start() read once, then one read per tick
    del loop, s
    gc.collect()
    assert ref() is None  # released with the loop


def test_loop_with_an_inline_python_device(robot, robot_scene):
    loop = rb.HapticLoop(robot_scene, LineDevice(), rb.TeleopMapper(0.05, 1.0), drive="ideal")
    gc.collect()
    loop.start()
    s = loop.run(20, 0.001)
    assert s.status == "ok" and s.counters["device_errors"] == 0
    assert loop.device.fault_message() == ""


# ---- 4. Ctrl-C during HapticLoop.run ------------------------------------------------------------------------------

CTRL_C_SCRIPT = '''
import json, os, signal, threading, time
robot_scene = rb.load_robossis_scene()
device = {device}
loop = rb.HapticLoop(robot_scene, device, rb.TeleopMapper(0.05, 1.0), drive="ideal", latch_device_faults=False)
loop.start()
sent = []

def interrupt():
    sent.append(time.monotonic())
    os.kill(os.getpid(), signal.SIGINT)

threading.Timer(0.3, interrupt).start()
rec = rb.SessionRecorder(100000)
t0 = time.monotonic()
try:
    loop.run(10**9, 0.001, rec)  # hours of ticks
    out = {{"interrupted": False}}
except KeyboardInterrupt:
    out = {{"interrupted": True, "latency": time.monotonic() - sent[0], "ticks": loop.snapshot.counters["ticks"],
            "recorded": len(rec), "state": str(device.state()), "message": device.fault_message(),
            "device_errors": loop.snapshot.counters["device_errors"]}}
# The loop still works after the interrupt.
out["after"] = loop.tick(0.001).status
print(json.dumps(out))
'''


@pytest.mark.parametrize("run", range(RUNS))
@pytest.mark.parametrize("device", ["LineDevice()", "rb.NullDevice()"])
def test_ctrl_c_interrupts_run(device, run):
    p = run_child(CTRL_C_SCRIPT.format(device=device))
    assert_no_abort(p)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout.strip().splitlines()[-1])
    assert out["interrupted"], out
    # 50 ms between signal checks (C++ device) or the next Python read() (Python device); slack for a loaded
    # machine.
    assert out["latency"] < 1.0, out
    assert 0 < out["ticks"] < 10**9 and out["recorded"] == min(out["ticks"], 100000)
    # Not a device fault: the device is still enabled and the loop never saw an error.
    assert out["state"] == "DeviceState.ENABLED" and out["message"] == "", out
    assert out["after"] == "ok"
    assert out["device_errors"] == 0, out


def test_keyboard_interrupt_in_a_python_device_is_re_raised(robot_scene):
    class Interrupting(LineDevice):
        def __init__(self, exc):
            super().__init__()
            self.exc = exc

        def read(self):
            if self.n == 5:
                self.n += 1
                raise self.exc
            return super().read()

    d = Interrupting(KeyboardInterrupt)
    loop = make_loop(robot_scene, d, latch_device_faults=False)
    with pytest.raises(KeyboardInterrupt):
        loop.run(1000, 0.001)
    s = loop.snapshot
    assert s.counters["ticks"] == 5  # the run ended at the interrupted tick
    # That tick saw the previous sample again: stale, zero force, no device error.
    assert s.status == "stale data" and s.reading.sequence == 5 and s.counters["device_errors"] == 0
    np.testing.assert_array_equal(s.command.force_D, 0)
    assert d.state() == rb.DeviceState.ENABLED and d.fault_message() == ""
    s = loop.run(10, 0.001)  # nothing left over: the next run is not interrupted
    assert s.status == "ok" and s.counters["ticks"] == 15
    d.n = 5
    with pytest.raises(KeyboardInterrupt):  # also through the C++ read() called from Python
        rb.HapticDevice.read(d)
    # SystemExit (e.g. sys.exit() in a signal handler) is not a device fault either.
    d = Interrupting(SystemExit(3))
    loop = make_loop(robot_scene, d, latch_device_faults=False)
    loop.run(4, 0.001)  # reads 2..5
    with pytest.raises(SystemExit):
        loop.tick(0.001)
    assert d.state() == rb.DeviceState.ENABLED and d.fault_message() == ""
    assert not loop.fault_latched


def test_interrupt_in_start_tick_and_poll_is_re_raised(robot_scene):
    class InterruptAt(LineDevice):
        def __init__(self, at):
            super().__init__()
            self.at = at

        def read(self):
            if self.n + 1 == self.at:
                self.at = None
                raise KeyboardInterrupt
            return super().read()

    d = InterruptAt(1)  # the first read, in start()
    loop = rb.HapticLoop(robot_scene, d, rb.TeleopMapper(0.05, 1.0), drive="ideal")
    with pytest.raises(KeyboardInterrupt):
        loop.start()
    assert not loop.started
    loop.start()  # the interrupt was not a fault: start() works the next time
    d.at = d.n + 1
    with pytest.raises(KeyboardInterrupt):
        loop.tick(0.001)
    assert loop.tick(0.001).status == "ok"
    d.at = d.n + 3
    with pytest.raises(KeyboardInterrupt):
        rb.poll_device(d, 100)
    assert d.n == 4 and d.state() == rb.DeviceState.ENABLED  # poll_device stopped at the interrupted read


# ---- 5. bad integers raise ValueError naming the argument and the range ------------------------------------------

U64 = 2**64
BAD_INTEGERS = [
    # (label, call, message)
    ("DeviceReading sequence -1", lambda ctx: rb.DeviceReading(sequence=-1), r"sequence = -1; expected an integer in \[0, 18446744073709551615\]"),
    ("DeviceReading sequence 2**64", lambda ctx: rb.DeviceReading(sequence=U64), r"sequence = 18446744073709551616"),
    ("DeviceReading buttons -1", lambda ctx: rb.DeviceReading(buttons=-1), r"buttons = -1; expected an integer in \[0, 4294967295\]"),
    ("DeviceReading buttons 2**32", lambda ctx: rb.DeviceReading(buttons=2**32), r"buttons = 4294967296"),
    ("DeviceReading.sequence setter", lambda ctx: setattr(rb.DeviceReading(), "sequence", -5), r"sequence = -5"),
    ("DeviceReading.buttons setter", lambda ctx: setattr(rb.DeviceReading(), "buttons", 2**40), r"buttons = 1099511627776"),
    ("DeviceReading.button(-1)", lambda ctx: rb.DeviceReading().button(-1), r"i = -1; expected an integer in \[0, 31\]"),
    ("DeviceReading.button(32)", lambda ctx: rb.DeviceReading().button(32), r"i = 32"),
    ("SimulatedSigma7 seed -1", lambda ctx: rb.SimulatedSigma7(ctx["sigma7"], ctx["script"], seed=-1), r"seed = -1; expected an integer in \[0, 18446744073709551615\]"),
    ("SimulatedSigma7 seed 2**64", lambda ctx: rb.SimulatedSigma7(ctx["sigma7"], ctx["script"], seed=U64), r"seed = 18446744073709551616"),
    ("SessionRecorder(-1)", lambda ctx: rb.SessionRecorder(-1), r"capacity = -1; expected an integer in \[0, "),
    ("SessionRecorder(2**63)", lambda ctx: rb.SessionRecorder(2**63), r"capacity = 9223372036854775808; expected an integer in \[0, "),
    ("SessionRecorder(2**64)", lambda ctx: rb.SessionRecorder(U64), r"capacity = 18446744073709551616"),
    ("SessionRecorder(1.5)", lambda ctx: rb.SessionRecorder(1.5), r"capacity: expected an integer in \[0, \d+\], got <class 'float'>"),
    ("HapticLoop.run(-1)", lambda ctx: ctx["loop"].run(-1), r"ticks = -1; expected an integer in \[0, 18446744073709551615\]"),
    ("HapticLoop.run(2**64)", lambda ctx: ctx["loop"].run(U64), r"ticks = 18446744073709551616"),
    ("HapticLoop clutch_button", lambda ctx: rb.HapticLoop(ctx["robot_scene"], rb.NullDevice(), ctx["mapper"], clutch_button=2**40), r"clutch_button = 1099511627776; expected an integer in \[-1, 31\]"),
    ("HapticLoop clutch_button -2", lambda ctx: rb.HapticLoop(ctx["robot_scene"], rb.NullDevice(), ctx["mapper"], clutch_button=-2), r"clutch_button = -2"),
    ("WaypointScript buttons [-1]", lambda ctx: rb.WaypointScript([0.0], [[0, 0, 0]], [np.eye(3)], buttons=[-1]), r"buttons\[0\] = -1; expected an integer in \[0, 4294967295\]"),
    ("WaypointScript buttons [2**32]", lambda ctx: rb.WaypointScript([0.0, 1.0], [[0, 0, 0]] * 2, [np.eye(3)] * 2, buttons=[0, 2**32]), r"buttons\[1\] = 4294967296"),
    ("XrayScene.set_pose(-1)", lambda ctx: ctx["scene"].set_pose(-1, [0, 0, 0], np.eye(3)), r"index = -1; expected an integer in \[0, 18446744073709551615\]"),
    ("XrayScene.set_mu(-1)", lambda ctx: ctx["scene"].set_mu(-1, 1.0), r"index = -1"),
    ("CArm pixels -1", lambda ctx: rb.CArm(pixels=-1), r"pixels = -1; expected an integer in \[1, 16384\]"),
    ("CArm pixels 2**40", lambda ctx: rb.CArm(pixels=2**40), r"pixels = 1099511627776"),
    ("write_png bit_depth 2**40", lambda ctx: rb.write_png(ctx["png"], np.zeros((2, 2)), bit_depth=2**40), r"bit_depth = 1099511627776"),
    ("workspace_report samples -1", lambda ctx: ctx["robot"].workspace_report(samples=-1), r"samples = -1; expected an integer in \[1, 1000000000\]"),
    ("workspace_report seed -1", lambda ctx: ctx["robot"].workspace_report(samples=10, seed=-1), r"seed = -1; expected an integer in \[0, 18446744073709551615\]"),
    ("assembly_modes samples 2**40", lambda ctx: ctx["robot"].assembly_modes([0.1] * 3, [0.0] * 3, samples=2**40), r"samples = 1099511627776; expected an integer in \[8, 2147483647\]"),
    ("reachable_workspace_radius directions -1", lambda ctx: ctx["sigma7"].reachable_workspace_radius(100.0, -1), r"directions = -1; expected an integer in \[1, 2147483647\]"),
    ("fk max_iterations 0", lambda ctx: ctx["robot"].fk([0.1] * 3, [0.0] * 3, max_iterations=0), r"max_iterations = 0; expected an integer in \[1, 2147483647\]"),
    ("fk max_iterations 2**40", lambda ctx: ctx["robot"].fk([0.1] * 3, [0.0] * 3, max_iterations=2**40), r"max_iterations = 1099511627776"),
    ("poll_device ticks -1", lambda ctx: rb.poll_device(rb.NullDevice(), -1), r"ticks = -1; expected an integer in \[0, 2147483647\]"),
    ("poll_device ticks 2**31", lambda ctx: rb.poll_device(rb.NullDevice(), 2**31), r"ticks = 2147483648"),
    ("TeleopMapper.set_locks(64)", lambda ctx: ctx["mapper"].set_locks(64), r"mask = 64; expected an integer in \[0, 63\]"),
    ("TeleopMapper.set_locks(2**70)", lambda ctx: ctx["mapper"].set_locks(2**70), r"mask = 1180591620717411303424"),
]


@pytest.fixture
def ctx(robot, robot_scene, sigma7, tmp_path):
    loop = rb.HapticLoop(robot_scene, rb.NullDevice(), rb.TeleopMapper(0.05, 1.0), drive="ideal")
    loop.start()
    scene = rb.XrayScene()
    scene.add_box([0, 0, 0], np.eye(3), [0.01, 0.01, 0.01], 1.0)
    return {"robot": robot, "robot_scene": robot_scene, "sigma7": sigma7, "loop": loop, "mapper": rb.TeleopMapper(0.05, 1.0), "scene": scene,
            "script": rb.LineScript(rb.Pose(), rb.Pose(), 1.0), "png": str(tmp_path / "x.png")}


@pytest.mark.parametrize("label,call,message", BAD_INTEGERS, ids=[b[0] for b in BAD_INTEGERS])
def test_bad_integer_is_a_value_error(ctx, label, call, message):
    with pytest.raises(ValueError, match=message):
        call(ctx)


def test_integer_arguments_keep_their_full_range(robot, sigma7):
    r = rb.DeviceReading(sequence=U64 - 1, buttons=2**32 - 1)
    assert r.sequence == U64 - 1 and r.buttons == 2**32 - 1
    assert r.button(31) and r.button(0)
    r.sequence = np.uint64(7)  # numpy integers are integers
    r.buttons = np.int64(0b100)
    assert r.sequence == 7 and r.buttons == 4 and r.button(2) and not r.button(1)
    assert len(rb.SessionRecorder(np.int32(0))) == 0
    d = rb.SimulatedSigma7(sigma7, rb.LineScript(rb.Pose(), rb.Pose(), 1.0), seed=U64 - 1)
    d.open()
    assert isinstance(d.read(), rb.DeviceReading)
    w = rb.WaypointScript([0.0, 1.0], [[0, 0, 0]] * 2, [np.eye(3)] * 2, buttons=np.array([0, 2**32 - 1]))
    assert w.sample(1.0)[3] == 2**32 - 1
    m = rb.TeleopMapper(0.05, 1.0)
    m.set_locks(63)
    assert m.locks == 63


# ---- 6. misuse is a clear error -----------------------------------------------------------------------------------

def test_mapper_step_before_reset_is_an_error():
    m = rb.TeleopMapper(0.05, 1.0)
    with pytest.raises(ValueError, match=r"TeleopMapper.step: the mapper has no anchor; expected reset\(\) first"):
        m.step([0, 0, 0], np.eye(3), 0.001)
    with pytest.raises(ValueError, match=r"expected reset\(\) first"):
        m.step_detailed([0, 0, 0], np.eye(3), 0.001)
    m.reset(np.zeros(3), np.eye(3), [0, 0, 0.25], np.eye(3))
    p, _ = m.step([0.001, 0, 0], np.eye(3), 0.1)
    np.testing.assert_allclose(p, [0.001, 0, 0.25], atol=1e-15)


def test_start_twice_is_an_error(robot_scene):
    d = LineDevice()
    loop = make_loop(robot_scene, d)
    loop.run(10, 0.001)
    with pytest.raises(ValueError, match=r"HapticLoop.start: the loop is already started"):
        loop.start()
    assert loop.snapshot.counters["ticks"] == 10  # the session was not reset
    runner = rb.LoopRunner(loop, rate_hz=1000.0)
    runner.start()
    try:
        with pytest.raises(ValueError, match=r"LoopRunner.start: the runner is already running"):
            runner.start()
        with pytest.raises(ValueError, match=r"LoopRunner.start: a LoopRunner is running this loop"):
            rb.LoopRunner(loop).start()
        # The runner thread ticks the loop: Python must not tick it at the same time.
        for name, call in [("tick", lambda: loop.tick(0.001)), ("run", lambda: loop.run(5)),
                           ("reenable", loop.reenable), ("set_motion_scale", lambda: loop.set_motion_scale(1.0))]:
            with pytest.raises(ValueError, match=rf"HapticLoop.{name}: a LoopRunner is running this loop; "
                                                 r"expected LoopRunner.stop\(\) first"):
                call()
    finally:
        runner.stop()
    assert loop.tick(0.001).status == "ok"  # allowed again once stopped
    runner.start()  # after stop() it may start again
    runner.stop()
    assert not runner.running
    del runner
    gc.collect()
    assert loop.run(5).status == "ok"


def test_workspace_report_needs_samples(robot):
    with pytest.raises(ValueError, match=r"samples = 0; expected an integer in \[1, 1000000000\]"):
        robot.workspace_report(samples=0)


@pytest.mark.parametrize("call", [
    lambda p: rb.load_robossis(p),
    lambda p: rb.load_sigma7(p),
    lambda p: rb.CsvReplayScript(p),
    lambda p: rb.read_png(p),
    lambda p: rb.write_png(p, np.zeros((2, 2))),
    lambda p: rb.SessionRecorder(1).write_csv(p),
], ids=["load_robossis", "load_sigma7", "CsvReplayScript", "read_png", "write_png", "write_csv"])
def test_path_with_nul_is_a_value_error(tmp_path, call):
    import pathlib
    for p in (str(tmp_path / "a\0b"), pathlib.PurePosixPath(str(tmp_path / "a\0b"))):
        with pytest.raises(ValueError, match=r"path: the path contains a NUL character at index \d+"):
            call(p)
    assert not (tmp_path / "a").exists()  # nothing was written to the path cut at the NUL
