"""Property tests over the Python API on generated hostile input (finite, huge, tiny, NaN, Inf, out of limits):
bad input raises ValueError (never another exception type), and a success status never comes with a non-finite
or out-of-limit output. ROBOSSIS_PROPERTY_CASES sets the cases per entry point (default 300 here; the C++
property test runs many more); the seed is fixed, so a failure repeats."""
import math
import os
import sys

import numpy as np
import pytest

import robossis as rb

NAN = float("nan")
INF = float("inf")
MAX = sys.float_info.max
SPECIAL = [0.0, -0.0, 5e-324, -5e-324, sys.float_info.min / 8, 1e-300, -1e-300, 1e300, -1e300, 1e308, -1e308,
           MAX, -MAX, 1.3e154, NAN, INF, -INF, 1e15, -1e15, 1e100]
CASES = int(os.environ.get("ROBOSSIS_PROPERTY_CASES", "300"))


class Hostile:
    """Seeded hostile values; half of the cases (next_case) draw only ordinary values."""

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)
        self.clean = False

    def next_case(self):
        self.clean = bool(self.rng.integers(2))

    def special(self):
        return SPECIAL[int(self.rng.integers(len(SPECIAL)))]

    def around(self, nominal, spread, lo=None, hi=None):
        k = 0 if self.clean else int(self.rng.integers(8))
        if k < 4:
            return nominal + spread * self.rng.uniform(-1, 1)
        if k == 4 and lo is not None:
            return math.nextafter(lo, -INF) - 1e-9 * abs(lo)
        if k == 5 and hi is not None:
            return math.nextafter(hi, INF) + 1e-9 * abs(hi)
        return self.special()

    def vector(self, nominal, spread):
        v = np.asarray(nominal, dtype=float) + self.rng.uniform(-spread, spread, 3)
        k = 5 if self.clean else int(self.rng.integers(6))
        if k == 0:
            v[:] = self.special()
        elif k == 1:
            v[int(self.rng.integers(3))] = self.special()
        elif k == 2:
            v = np.array([self.special() for _ in range(3)])
        return v

    def rotation(self, angle=None, base=None):
        base = np.eye(3) if base is None else np.asarray(base)
        if angle is None:
            q = self.rng.normal(size=4)
            R = rb.Pose.from_quaternion([0.0, 0.0, 0.0], q / np.linalg.norm(q)).rotation
        else:
            R = rb.so3_exp(self.rng.uniform(-angle, angle, 3)) @ base
        k = 9 if self.clean else int(self.rng.integers(10))
        if k == 0:
            return R * (1 + 1e-7 * self.rng.uniform(-1, 1))
        if k == 1:
            return R * self.special()
        if k == 2:
            return np.full((3, 3), NAN)
        if k == 3:
            R = R.copy()
            R[int(self.rng.integers(3)), int(self.rng.integers(3))] = self.special()
            return R
        if k == 4:
            return self.rng.uniform(-1, 1, (3, 3))
        return R


class Tally:
    def __init__(self, name):
        self.name, self.cases, self.ok, self.refused, self.violations = name, 0, 0, 0, []

    def call(self, f):
        """f() or None when it raised ValueError (a refusal); any other exception type is a violation."""
        try:
            return f(), True
        except ValueError:
            self.refused += 1
        except Exception as e:  # noqa: BLE001 - the property is exactly that no other type escapes
            self.violations.append(f"raised {type(e).__name__}: {e}")
        return None, False

    def check(self, good, what):
        if not good:
            self.violations.append(what)

    def done(self):
        print(f"[property] {self.name}: cases {self.cases}, ok {self.ok}, refused {self.refused}, "
              f"violations {len(self.violations)}")
        assert not self.violations, f"{self.name}: first violation: {self.violations[0]}"


def is_rot(M):
    """rb.is_rotation, with the binding's ValueError for a non-finite array read as False."""
    try:
        return rb.is_rotation(M)
    except ValueError:
        return False


def finite(*xs):
    return all(np.isfinite(np.asarray(x, dtype=float)).all() for x in xs)


def test_core_so3_and_pose():
    h = Hostile(11)
    t = Tally("so3_exp/so3_log/validate_rotation/Pose")
    for _ in range(CASES):
        h.next_case()
        t.cases += 1
        w = h.vector([0, 0, 0], 4.0)
        R, called = t.call(lambda: rb.so3_exp(w))
        if called:
            t.ok += 1
            t.check(not finite(w) or rb.is_rotation(R), f"so3_exp({w}) is not a rotation")
        M = h.rotation()
        _, valid = t.call(lambda: rb.validate_rotation(M))
        t.check(valid == is_rot(M), f"validate_rotation and is_rotation disagree on {M}")
        if valid:
            l, _ = t.call(lambda: rb.so3_log(M))
            t.check(l is not None and finite(l) and np.linalg.norm(l) <= math.pi + 1e-12, f"so3_log gave {l}")
        p = h.vector([0, 0, 0], 1.0)
        X, made = t.call(lambda: rb.Pose(p, M))
        if made:
            t.check(finite(X.position) and rb.is_rotation(X.rotation, 1e-6), "Pose accepted a bad pose")
    t.done()


def test_contact_sat_and_bone_contact():
    h = Hostile(22)
    sat, bone = Tally("sat_contact/sat_overlap/batch"), Tally("compute_bone_contact")
    bones = rb.BoneModel.default_femur()
    for _ in range(CASES):
        h.next_case()
        sat.cases += 1
        boxes, made = sat.call(lambda: (rb.Obb(h.vector([0, 0, 0], 0.05), h.rotation(), h.vector([0.03] * 3, 0.025)),
                                        rb.Obb(h.vector([0.04, 0, 0.03], 0.05), h.rotation(), h.vector([0.03] * 3, 0.025))))
        if made:
            a, b = boxes
            c = rb.sat_contact(a, b)
            sat.ok += 1
            sat.check(finite(c.depth, c.normal, c.point), f"non-finite contact {c.depth} {c.normal}")
            sat.check(rb.sat_overlap(a, b) == c.colliding, "sat_overlap disagrees with sat_contact")
            # A unit normal is promised for rotation matrices; other matrices only promise finite outputs.
            if c.colliding and is_rot(a.rotation) and is_rot(b.rotation):
                sat.check(c.depth >= 0 and abs(np.linalg.norm(c.normal) - 1) < 1e-9, f"colliding, |n| {c.normal}")
            arrays = [np.array([x]) for x in (a.center, a.rotation, a.half_extents, b.center, b.rotation, b.half_extents)]
            colliding, depth, normal = rb.sat_contact_batch(*arrays)
            sat.check(finite(depth, normal) and bool(colliding[0]) == c.colliding, "batch disagrees or is not finite")
        bone.cases += 1
        P, R, v = h.vector([0, 0, 0.245], 0.02), h.rotation(0.2), h.vector([0, 0, 0], 0.5)
        r, called = bone.call(lambda: rb.compute_bone_contact(bones, P, R, v))
        if called:
            bone.check(finite(r.force, r.torque), f"non-finite wrench with status {r.status}")
            if r.status == "ok":
                bone.ok += 1
            else:
                bone.check(not np.any(r.force) and not np.any(r.torque), "refused update with a wrench")
    sat.done()
    bone.done()


def test_robot_ik_fk_jacobian_reachable(robot):
    h = Hostile(33)
    t = Tally("ik/fk/jacobian/reachable")
    home = robot.ik(robot.home_position, robot.home_rotation)
    for _ in range(CASES):
        h.next_case()
        t.cases += 1
        P, R = h.vector(robot.home_position, 0.03), h.rotation(0.3, robot.home_rotation)
        r, called = t.call(lambda: robot.ik(P, R))
        if called and r.ok:
            t.ok += 1
            t.check(finite(r.lengths, r.angles, r.passive_angles), f"ok IK not finite at {P}")
            t.check(finite(robot.jacobian(P, R)), "non-finite Jacobian at an ok IK")
        l, th, seed = h.vector(home.lengths, 0.02), h.vector(home.angles, 0.1), h.vector(home.passive_angles, 0.1)
        f, called = t.call(lambda: robot.fk(l, th, seed=seed))
        if called:
            t.check(finite(f.position, f.rotation), "FK output not finite")
            if f.ok:
                t.check(rb.is_rotation(f.rotation, 1e-6), "converged FK with a non-rotation")
        reach, called = t.call(lambda: robot.reachable(P, R))
        t.check(not (called and reach) or finite(P), "reachable for a non-finite pose")
    t.done()


def test_sigma7_delta_wrist_state(sigma7):
    h = Hostile(44)
    t = Tally("sigma7 delta_ik/delta_fk/wrist/state")
    for _ in range(CASES):
        h.next_case()
        t.cases += 1
        p = h.vector([0, 0, 0], 0.06)
        r, called = t.call(lambda: sigma7.delta_ik(p))
        if called:
            t.check(finite(r.angles), f"delta_ik angles not finite for {p}")
            t.ok += bool(r.ok)
        th = h.vector([0.2] * 3, 0.5)
        f, called = t.call(lambda: sigma7.delta_fk(th))
        if called:
            t.check(finite(f.position), "delta_fk position not finite")
        q = np.concatenate([h.vector([0.2] * 3, 0.3), h.vector([0, 0, 0], 1.0), [h.around(0.2, 0.2)]])
        s, called = t.call(lambda: sigma7.state_from_joints(q))
        if called:
            t.check(finite(s.position) and math.isfinite(s.gripper_gap), "state not finite")
        R = h.rotation(0.5)
        j, called = t.call(lambda: sigma7.joints_from_state(p, R, gripper_angle=h.around(0.2, 0.3)))
        if called:
            t.check(finite(j.joints), "joints_from_state joints not finite")
    t.done()


def test_teleop_mapper_and_scripts(robot):
    h = Hostile(55)
    t = Tally("TeleopMapper/LineScript/SineScript")
    for _ in range(max(1, CASES // 10)):
        h.next_case()
        t.cases += 1
        m, made = t.call(lambda: rb.TeleopMapper(h.around(0.2, 0.19, 0), h.around(1.0, 0.9, 0), scale=h.around(1, 0.9, 0)))
        if made:
            m.reset(np.zeros(3), np.eye(3), robot.home_position, robot.home_rotation)
            p = np.zeros(3)
            for _ in range(10):
                p = h.vector(p, 0.002)
                out, called = t.call(lambda: m.step(p, h.rotation(0.05), h.around(1e-3, 5e-4, 0)))
                if called:
                    t.ok += 1
                    t.check(finite(*out) and rb.is_rotation(out[1], 1e-6), f"step returned {out}")
                if not finite(p):
                    p = np.zeros(3)
        s, made = t.call(lambda: rb.LineScript(rb.Pose(h.vector([0, 0, 0], 0.05), h.rotation()),
                                               rb.Pose(h.vector([0, 0, 0], 0.05), h.rotation()), h.around(2, 1.9, 0)))
        if made:
            for _ in range(5):
                pos, R, _, _ = s.sample(h.around(1.0, 1.5))
                t.check(finite(pos) and rb.is_rotation(R, 1e-6), f"LineScript sample {pos}")
    t.done()


def test_carm_project(robot):
    h = Hostile(66)
    t = Tally("CArm/project")
    c = rb.CArm()
    for _ in range(CASES):
        h.next_case()
        t.cases += 1
        p = h.vector([0, 0, 0], 0.2)
        r, called = t.call(lambda: c.project(p))
        if called:
            u, v, _ = r
            t.check(not math.isinf(u) and not math.isinf(v), f"project({p}) = {r}")
            t.ok += finite(u, v)
        _, _ = t.call(lambda: rb.CArm(h.around(1.0, 0.5, 0), h.around(0.6, 0.3, 0)))
    t.done()


class GeneratedDevice(rb.HapticDevice):
    """Readings generated by Hostile; a reading the binding refuses (ValueError) is replaced by a still hand."""

    def __init__(self, h):
        super().__init__()
        self.h, self.n, self.bad_writes, self.writes = h, 0, 0, 0

    def read(self):
        self.n += 1
        h = self.h
        try:
            return rb.DeviceReading(sequence=self.n, time=1e-3 * self.n, position=h.vector([0, 0, 0], 1e-3),
                                    rotation=h.rotation(0.05), linear_velocity=h.vector([0, 0, 0], 0.1))
        except ValueError:
            return rb.DeviceReading(sequence=self.n, time=1e-3 * self.n)

    def write(self, command):
        self.writes += 1
        if not (finite(command.force_D, command.torque_D) and np.linalg.norm(command.force_D) <= 12.0 * (1 + 1e-9)):
            self.bad_writes += 1
        return rb.DeviceResult.OK


def test_haptic_loop_tick_on_generated_readings(robot_scene):
    h = Hostile(77)
    t = Tally("HapticLoop.tick")
    dev = GeneratedDevice(h)
    loop = rb.HapticLoop(robot_scene, dev, rb.TeleopMapper(0.2, 1.0))
    loop.start()
    for _ in range(CASES):
        h.next_case()
        t.cases += 1
        s, called = t.call(lambda: loop.tick(h.around(1e-3, 5e-4, 0)))
        if called:
            t.check(finite(s.command.force_D, s.command.torque_D), "non-finite command")
            if s.status == "ok":
                t.ok += 1
    t.check(dev.bad_writes == 0, f"{dev.bad_writes} of {dev.writes} commands non-finite or beyond max_force")
    t.done()
