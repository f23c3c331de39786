#!/usr/bin/python3
"""Robossis kinematics from Python: IK and FK of one pose, IK over a grid of poses in one batch call, and a
workspace plot (reachable region of the ring centre in the x-z plane at several yaw angles) written as PNG.

Output directory: $ROBOSSIS_EXAMPLE_OUTPUT_DIR, else a fresh temporary directory (printed).
Run: PYTHONPATH=<build>/python /usr/bin/python3 examples/robossis_ik_fk.py
"""
import os
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import robossis as rb

out_dir = pathlib.Path(os.environ.get("ROBOSSIS_EXAMPLE_OUTPUT_DIR") or tempfile.mkdtemp(prefix="robossis-"))
out_dir.mkdir(parents=True, exist_ok=True)

robot = rb.load_robossis()
P = robot.home_position + [0.01, -0.005, 0.02]
R = rb.so3_exp([0.05, -0.03, 0.1]) @ robot.home_rotation
ik = robot.ik(P, R)
print(f"IK: ok={ik.ok} lengths={np.round(1e3 * ik.lengths, 3)} mm angles={np.round(np.degrees(ik.angles), 3)} deg")
fk = robot.fk(ik.lengths, ik.angles, seed=ik.passive_angles)
print(f"FK: ok={fk.ok} position error {np.linalg.norm(fk.position - P):.2e} m after {fk.iterations} iterations")
print(f"conditioning at this pose: {robot.conditioning(P, R)}")

rep = robot.workspace_report(samples=5000)
names = ["x", "y", "z", "rx", "ry", "rz"]
for k, name in enumerate(names):
    unit, s = ("mm", 1e3) if k < 3 else ("deg", np.degrees(1.0))
    print(f"  {name:2s}: [{s * rep.lower[k]:+8.2f}, {s * rep.upper[k]:+8.2f}] {unit}")
print(f"  reachable fraction of the 6-D box: {rep.reachable_fraction:.3f}")

# Workspace slice: grid over x and z (y = 0) for a few yaw angles, one ik_batch call each.
xs = np.linspace(-0.12, 0.12, 241)
zs = robot.home_position[2] + np.linspace(-0.12, 0.12, 241)
X, Z = np.meshgrid(xs, zs)
positions = np.column_stack([X.ravel(), np.zeros(X.size), Z.ravel()])
fig, axes = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
for ax, yaw in zip(axes, (0.0, 0.2, 0.4)):
    rotations = np.tile(rb.so3_exp([0, 0, yaw]) @ robot.home_rotation, (positions.shape[0], 1, 1))
    ok, lengths, angles = robot.ik_batch(positions, rotations)
    ax.contourf(1e3 * X, 1e3 * Z, ok.reshape(X.shape).astype(float), levels=[0.5, 1.5], colors=["tab:blue"])
    ax.plot(1e3 * robot.home_position[0], 1e3 * robot.home_position[2], "k+", ms=10)
    ax.set_title(f"yaw {np.degrees(yaw):.0f} deg: {ok.mean():.1%} reachable")
    ax.set_xlabel("x [mm]")
axes[0].set_ylabel("z [mm]")
fig.suptitle("Robossis: reachable ring-centre positions (y = 0), from ik_batch")
fig.tight_layout()
png = out_dir / "robossis_workspace.png"
fig.savefig(png, dpi=80)
print(f"wrote {png}")
