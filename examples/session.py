#!/usr/bin/python3
"""A fracture-reduction session from Python: a simulated Sigma.7 follows the reduction script (traction,
derotation, lateral correction, push into contact), the C++ haptic loop runs 1 kHz ticks with the GIL released,
the recording comes back as numpy arrays, and a Fig. 5 style plot (6-DOF device vs robot trajectories and the
tracking error) and a contact-force plot are written as PNG, with the session CSV.

Output directory: $ROBOSSIS_EXAMPLE_OUTPUT_DIR, else a fresh temporary directory (printed).
Run: PYTHONPATH=<build>/python /usr/bin/python3 examples/session.py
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

scene, s7 = rb.load_robossis_scene(), rb.load_sigma7()  # the robot with its bones, the haptic device
robot = scene.robot
R_FD = rb.so3_exp([0, 0, np.pi / 2])  # device x (toward the operator) = robot y; z = femur axis
scale, malrotation, malposition = 0.5, -0.14, np.array([0, 0.002, 0])
script = rb.fracture_reduction_script(femur_axis=R_FD.T @ [0, 0, 1], lateral_direction=R_FD.T @ [0, 1, 0],
                                      derotation=-malrotation, lateral=-malposition[1] / scale)
device = rb.SimulatedSigma7(s7, script)
mapper = rb.TeleopMapper(max_linear_velocity=0.025, max_angular_velocity=0.3, scale=scale, mode="so3")
mapper.set_registration(R_FD)
mapper.set_workspace_guard(robot, "boundary")
start = rb.Pose(robot.home_position + malposition, rb.so3_exp([0, 0, malrotation]) @ robot.home_rotation)
loop = rb.HapticLoop(scene, device, mapper, stiffness=1000.0, damping=10.0, start_pose=start)
loop.start()
dt = 0.001
ticks = int((script.duration + 0.5) / dt)
rec = rb.SessionRecorder(ticks, loop.mapper)  # the mapper's registration for the device deviation
loop.run(ticks, dt, rec)
rec.write_csv(out_dir / "session.csv")

s, e, dv = rec.summary(), rec.tracking_error(), rec.device_deviation()
print(f"{s['ticks']} ticks, {s['duration']:.2f} s simulated")
print(f"tracking error max {e['max_translation_mm']:.4f} mm / {e['max_rotation_deg']:.4f} deg, "
      f"RMS {e['rms_translation_mm']:.4f} mm / {e['rms_rotation_deg']:.4f} deg (robot vs the capped target)")
print(f"device deviation max {dv['max_translation_mm']:.4f} mm / {dv['max_rotation_deg']:.4f} deg "
      f"(Fig. 5C: robot vs the scaled hand motion, caps included)")
print(f"peak contact force {s['peak_force']:.3f} N, contact time {s['contact_time']:.3f} s, "
      f"max penetration {1e3 * s['max_penetration']:.3f} mm")

a = rec.arrays()
t = a["time"]
fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
labels = [("x", "mm", 1e3), ("y", "mm", 1e3), ("z", "mm", 1e3), ("rx", "deg", np.degrees(1)), ("ry", "deg", np.degrees(1)),
          ("rz", "deg", np.degrees(1))]
for k, (name, unit, f) in enumerate(labels):
    ax = axes[k % 3, k // 3]
    ax.plot(t, f * (a[f"cmd_{name}"] - a[f"cmd_{name}"][0]), label="scaled device (command)")
    ax.plot(t, f * (a[f"rob_{name}"] - a[f"rob_{name}"][0]), "--", label="robot (achieved)")
    ax.set_ylabel(f"{name} [{unit}]")
axes[0, 0].legend(fontsize=8)
axes[2, 0].set_xlabel("t [s]")
axes[2, 1].set_xlabel("t [s]")
fig.suptitle("Fig. 5 style: device vs robot 6-DOF trajectories")
fig.tight_layout()
fig.savefig(out_dir / "session_trajectories.png", dpi=80)

fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
ax1.plot(t, 1e3 * a["err_trans"], label="translation [mm]")
ax1.plot(t, np.degrees(a["err_rot"]), label="rotation [deg]")
ax1.set_ylabel("tracking error")
ax1.legend(fontsize=8)
ax2.plot(t, np.linalg.norm(np.column_stack([a["fx"], a["fy"], a["fz"]]), axis=1), label="|F| on the fragment")
ax2.plot(t, np.linalg.norm(np.column_stack([a["dev_fx"], a["dev_fy"], a["dev_fz"]]), axis=1), "--", label="|F| at the hand")
ax2.set_ylabel("force [N]")
ax2.set_xlabel("t [s]")
ax2.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out_dir / "session_error_force.png", dpi=80)
print(f"wrote {out_dir / 'session.csv'}, {out_dir / 'session_trajectories.png'}, {out_dir / 'session_error_force.png'}")
