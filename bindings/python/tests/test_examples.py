"""Runs every examples/*.py with the same PYTHONPATH, writing outputs under the test output directory, and checks
what each prints and writes against references computed here (closed forms, brute force, the written files)."""
import csv
import os
import pathlib
import re
import struct
import subprocess
import sys

import numpy as np
import pytest

import robossis as rb
from conftest import rodrigues

EXAMPLES_DIR = pathlib.Path(os.environ.get("ROBOSSIS_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[3])) / "examples"
EXAMPLES = sorted(p.name for p in EXAMPLES_DIR.glob("*.py"))
NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def test_examples_found():
    assert {"contact.py", "robossis_ik_fk.py", "sigma7.py", "session.py"} <= set(EXAMPLES)


def run_example(name, out_dir):
    target = out_dir / ("example_" + name[:-3])
    target.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, ROBOSSIS_EXAMPLE_OUTPUT_DIR=str(target), MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(EXAMPLES_DIR / name)], env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout, target


def numbers(text):
    return [float(x) for x in re.findall(NUMBER, text)]


def line_with(out, prefix):
    lines = [l for l in out.splitlines() if l.strip().startswith(prefix)]
    assert len(lines) == 1, (prefix, out)
    return lines[0]


def array_after(line, label):
    """The numbers of the first [...] after `label` in a printed line (numpy's array format)."""
    m = re.search(re.escape(label) + r"\s*\[([^\]]*)\]", line)
    assert m, (label, line)
    return np.array(numbers(m.group(1)))


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR", path
    return struct.unpack(">II", head[16:24])  # width, height


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[j]) for r in rows[1:]]) for j, name in enumerate(rows[0])}


def test_every_example_is_checked():
    assert set(EXAMPLES) == set(CHECKS), "add a check for the new example"


def sat_brute_force(ca, Ra, ea, cb, Rb, eb):
    """Per pair (arrays of n): colliding and depth by the 15 separating axes of two boxes, normals unnormalised
    cross products normalised here; the depth is the smallest overlap over the axes."""
    n = len(ca)
    axes = [Ra[:, :, k] for k in range(3)] + [Rb[:, :, k] for k in range(3)]
    axes += [np.cross(Ra[:, :, i], Rb[:, :, j]) for i in range(3) for j in range(3)]
    depth = np.full(n, np.inf)
    t = cb - ca
    for L in axes:
        norm = np.linalg.norm(L, axis=1)
        ok = norm > 1e-9  # parallel edges: no axis
        L = L / np.where(ok, norm, 1.0)[:, None]
        ra = np.sum(ea * np.abs(np.einsum("ni,nik->nk", L, Ra)), axis=1)
        rb_ = np.sum(eb * np.abs(np.einsum("ni,nik->nk", L, Rb)), axis=1)
        overlap = ra + rb_ - np.abs(np.sum(t * L, axis=1))
        depth = np.where(ok, np.minimum(depth, overlap), depth)
    return depth > 0, np.maximum(depth, 0.0)


def check_contact(out, target):
    # Two 28 x 28 x 200 mm boxes, centres 4 mm apart in x and 198 mm in z: the overlaps along x, y, z are
    # 28 - 4 = 24, 28 and 200 - 198 = 2 mm; the smallest, 2 mm along +z, is the contact.
    line = line_with(out, "single pair:")
    assert "colliding=True" in line and "axis=2" in line
    assert float(re.search(r"depth=(" + NUMBER + ") mm", line).group(1)) == pytest.approx(2.0, abs=5e-4)
    np.testing.assert_allclose(array_after(line, "normal="), [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(array_after(line_with(out, "force on the distal box"), "N/m):"), [0, 0, 1000 * 0.002], atol=1e-9)
    # The batch: the same inputs through a brute-force SAT written here.
    rng = np.random.default_rng(1)
    n = 10000
    z = np.linspace(0.19, 0.21, n)
    Rb = np.stack([rodrigues(w) for w in rng.normal(scale=0.02, size=(n, 3))])
    e = np.tile([0.014, 0.014, 0.100], (n, 1))
    col, depth = sat_brute_force(np.zeros((n, 3)), np.tile(np.eye(3), (n, 1, 1)), e,
                                 np.column_stack([np.full(n, 0.004), np.zeros(n), z]), Rb, e)
    m = re.search(r"batch of (\d+): (\d+) colliding, max depth (" + NUMBER + r") mm, first separated at z = (" + NUMBER + ") mm", out)
    assert m, out
    assert int(m.group(1)) == n and abs(int(m.group(2)) - col.sum()) <= 2
    assert float(m.group(3)) == pytest.approx(1e3 * depth.max(), abs=6e-4)
    # Pushed from z = 190 mm (10 mm of axial overlap) to 210 mm: about half the pairs touch, the tilt adds a few.
    assert n / 2 <= col.sum() <= n / 2 + n * 0.002 / 0.02
    assert float(m.group(4)) == pytest.approx(1e3 * z[np.argmin(col)], abs=0.006)
    # The femur model: a 5 mm gap at home, so offsets 0 and -4 mm touch nothing, -6 and -8 mm press the shaft
    # ends (one pair) 1 and 3 mm together; the penalty force along +z is k d - c v_z = 1000 d + 10 * 0.01 N (eq. 6-7).
    rows = [l for l in out.splitlines() if "ring z offset" in l]
    assert len(rows) == 4
    for row, dz in zip(rows, (0, -4, -6, -8)):
        m = re.search(r"offset (" + NUMBER + r") mm: (\d+) pairs, depth (" + NUMBER + r") mm, force \[([^\]]*)\] N", row)
        assert m and float(m.group(1)) == dz, row
        pairs, d, f = int(m.group(2)), float(m.group(3)), np.array(numbers(m.group(4)))
        if dz > -5:
            assert pairs == 0 and d == 0 and np.all(f == 0), row
        else:
            assert pairs == 1 and d == pytest.approx(-dz - 5, abs=0.005), row
            np.testing.assert_allclose(f[:2], 0, atol=1e-3)
            assert f[2] == pytest.approx(1000 * 1e-3 * (-dz - 5) + 10 * 0.01, abs=2e-3), row


def check_robossis_ik_fk(out, target):
    robot = rb.load_robossis()
    P = robot.home_position + [0.01, -0.005, 0.02]
    R = rodrigues([0.05, -0.03, 0.1]) @ robot.home_rotation
    line = line_with(out, "IK:")
    assert "ok=True" in line
    # d_i = |P + R b_i - A_i| (eq. of the leg vectors), printed in mm to 3 decimals.
    d = np.linalg.norm(P + (R @ robot.platform_anchors.T).T - robot.base_anchors, axis=1)
    np.testing.assert_allclose(array_after(line, "lengths="), 1e3 * d, atol=6e-4)
    m = re.search(r"FK: ok=True position error (" + NUMBER + r") m after (\d+) iterations", out)
    assert m and float(m.group(1)) < 1e-9 and 0 <= int(m.group(2)) <= 100, out
    ranges = {}
    for name in ("x", "y", "z", "rx", "ry", "rz"):
        lo, hi = numbers(re.search(r"^\s+" + name + r"\s*: \[([^\]]*)\]", out, re.M).group(1))
        assert lo < 0 < hi, name
        ranges[name] = (lo, hi)
    # Straight up or down from home every leg is vertical (d_i = z): the stroke [0.18, 0.33] m ends the z range.
    # Sideways by x the legs tilt by atan(x / z0) about their radial or tangent axes: the swing limit ends x and y
    # at z0 tan(limit) (the leg then z0 / cos(limit) < 0.33 m long, the cone angle = the tilt < its limit).
    z0 = robot.home_position[2]
    assert ranges["z"] == pytest.approx((1e3 * (0.18 - z0), 1e3 * (0.33 - z0)), abs=0.006)
    swing = robot.active_limits[0, 1]
    assert robot.passive_limits[0, 1] == swing and z0 / np.cos(swing) < 0.33 and swing < robot.cone_limits[0]
    for name in ("x", "y"):
        assert ranges[name] == pytest.approx((-1e3 * z0 * np.tan(swing), 1e3 * z0 * np.tan(swing)), abs=0.006)
    frac = float(re.search(r"reachable fraction of the 6-D box: (" + NUMBER + ")", out).group(1))
    assert 0 < frac < 1
    # figsize (12, 4) in at dpi 80.
    assert png_size(target / "robossis_workspace.png") == (960, 320)


def check_sigma7(out, target):
    s7 = rb.load_sigma7()
    rows = [l for l in out.splitlines() if l.startswith("p = ")]
    assert len(rows) == 8
    h = 1e-6
    for row, phase in zip(rows, np.linspace(0, 2 * np.pi, 9)[:-1]):
        p = 0.04 * np.array([np.cos(phase), np.sin(phase), 0.3 * np.sin(2 * phase)])
        np.testing.assert_allclose(array_after(row, "p ="), np.round(1e3 * p, 1), atol=1e-9)
        q = np.radians(array_after(row, "q ="))
        np.testing.assert_allclose(s7.delta_fk(q).position, p, atol=2e-5)  # q printed to 0.01 deg: ~1e-5 m
        # tau = J^T F with J by central differences of the delta FK, F = 2 N down.
        J = np.column_stack([(s7.delta_fk(q + h * e).position - s7.delta_fk(q - h * e).position) / (2 * h) for e in np.eye(3)])
        np.testing.assert_allclose(array_after(row, "tau(2 N down) ="), J.T @ [0, 0, -2.0], atol=2e-4)
    assert float(re.search(r"worst error (" + NUMBER + ") m", out).group(1)) < 1e-12
    R = rodrigues([0.2, -0.3, 0.4])
    line = line_with(out, "wrist:")
    np.testing.assert_allclose(s7.wrist_fk(np.radians(array_after(line, "q ="))), R, atol=1e-4)
    assert float(re.search(r"\|wrist_fk\(q\) - R\| = (" + NUMBER + ")", line).group(1)) < 1e-12
    line = line_with(out, "7 joints")
    np.testing.assert_allclose(array_after(line, "position"), [10, 20, -10], atol=1e-3)
    assert float(re.search(r"gap (" + NUMBER + ") mm", line).group(1)) == pytest.approx(1e3 * s7.grasp_gap(0.3), abs=0.006)
    m = re.search(r"workspace radius (" + NUMBER + r") mm \(limited along \[([^\]]*)\]\)", out)
    assert m and 10 < float(m.group(1)) < 200
    assert np.linalg.norm(numbers(m.group(2))) == pytest.approx(1.0, abs=0.02)


def check_session(out, target):
    a = read_csv(target / "session.csv")
    dt = 0.001
    m = re.search(r"(\d+) ticks, (" + NUMBER + ") s simulated", out)
    ticks = int(m.group(1))
    assert len(a["time"]) == ticks and float(m.group(2)) == pytest.approx(ticks * dt, abs=0.0051)
    np.testing.assert_allclose(np.diff(a["time"]), dt, atol=1e-9)
    m = re.search(r"tracking error max (" + NUMBER + ") mm / (" + NUMBER + r") deg, RMS (" + NUMBER + ") mm / (" + NUMBER + ") deg", out)
    e_max, r_max, e_rms, r_rms = map(float, m.groups())
    err = 1e3 * a["err_trans"]
    assert e_max == pytest.approx(err.max(), abs=6e-5) and e_rms == pytest.approx(np.sqrt(np.mean(err ** 2)), abs=6e-5)
    assert r_max == pytest.approx(np.degrees(a["err_rot"]).max(), abs=6e-5)
    assert 0 < e_rms <= e_max < 5.0 and r_rms <= r_max < 1.0
    m = re.search(r"peak contact force (" + NUMBER + r") N, contact time (" + NUMBER + r") s, max penetration (" + NUMBER + ") mm", out)
    peak, contact_time, pen = map(float, m.groups())
    F = np.linalg.norm(np.column_stack([a["fx"], a["fy"], a["fz"]]), axis=1)
    assert peak == pytest.approx(F.max(), abs=6e-4) and peak > 0.1
    in_contact = a["contacts"] > 0
    assert contact_time == pytest.approx(in_contact.sum() * dt, abs=dt + 6e-4) and contact_time > 0
    assert pen == pytest.approx(1e3 * a["max_depth"].max(), abs=6e-4) and 0 < pen < 10
    assert np.all(F[~in_contact] == 0)  # no force without contact
    # The reduction: malrotation -0.14 rad and lateral offset 2 mm at the start, both gone at the end.
    assert a["rob_rz"][0] == pytest.approx(-0.14, abs=1e-9) and a["rob_y"][0] - a["rob_y"][-1] > 1.5e-3
    assert abs(a["rob_rz"][-1]) < np.radians(1.0) and abs(a["rob_y"][-1]) < 0.5e-3
    assert png_size(target / "session_trajectories.png") == (880, 640)  # figsize (11, 8) at dpi 80
    assert png_size(target / "session_error_force.png") == (720, 480)   # (9, 6)


CHECKS = {"contact.py": check_contact, "robossis_ik_fk.py": check_robossis_ik_fk, "sigma7.py": check_sigma7,
          "session.py": check_session}


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_output(name, out_dir):
    out, target = run_example(name, out_dir)
    CHECKS[name](out, target)
