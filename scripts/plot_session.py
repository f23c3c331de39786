#!/usr/bin/python3
"""Plot a recorded teleoperation session (the CSV of session_demo / SessionRecorder) like the paper's figures.

Writes into the output directory (default: the CSV's directory):
  session_trajectories.png  Fig. 5 A-B: 6-DOF device (registered, scaled) vs robot trajectories
  session_tracking.png      Fig. 5 C: translation [mm] and rotation [deg] deviation of the robot from the
                            scaled device motion before the velocity caps (the paper's quantity), with the
                            tracking error against the mapper's capped target (the drives' lag) for comparison
  session_force.png         contact force on the distal fragment and force at the hand over time
  session_force_vectors.png Fig. 6: force vectors at the contact points on the fragment trajectory
  session_traction.png      the traction phase (traction.csv next to the session CSV, when present): muscle
                            force along the shaft, peak unit tension and the largest actuator load against
                            distraction

Usage: scripts/plot_session.py [demo-output/session.csv] [output-dir]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    if data.ndim == 1:
        data = data[np.newaxis, :]
    return {name: data[:, i] for i, name in enumerate(header)}


def main(argv):
    csv = argv[1] if len(argv) > 1 else os.path.join("demo-output", "session.csv")
    out = argv[2] if len(argv) > 2 else os.path.dirname(os.path.abspath(csv))
    os.makedirs(out, exist_ok=True)
    d = load(csv)
    t = d["time"]
    deg = 180.0 / np.pi

    # Fig. 5 A-B: robot commanded (scaled device motion) and achieved, relative to the start.
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), sharex=True)
    for i, ax_name in enumerate("xyz"):
        ax = axes[0, i]
        ax.plot(t, 1e3 * (d["dev_" + ax_name] - d["dev_" + ax_name][0]), color="0.6", lw=1, label="device (raw)")
        if "ref_" + ax_name in d:
            ax.plot(t, 1e3 * (d["ref_" + ax_name] - d["ref_" + ax_name][0]), color="C2", lw=1,
                    label="scaled device (before caps)")
        ax.plot(t, 1e3 * (d["cmd_" + ax_name] - d["cmd_" + ax_name][0]), lw=1.5, label="capped target")
        ax.plot(t, 1e3 * (d["rob_" + ax_name] - d["rob_" + ax_name][0]), "--", lw=1.5, label="robot (achieved)")
        ax.set_ylabel(f"{ax_name} [mm]")
        ax.grid(alpha=0.3)
        ax = axes[1, i]
        ax.plot(t, deg * (d["dev_r" + ax_name] - d["dev_r" + ax_name][0]), color="0.6", lw=1)
        if "ref_r" + ax_name in d:
            ax.plot(t, deg * (d["ref_r" + ax_name] - d["ref_r" + ax_name][0]), color="C2", lw=1)
        ax.plot(t, deg * (d["cmd_r" + ax_name] - d["cmd_r" + ax_name][0]), lw=1.5)
        ax.plot(t, deg * (d["rob_r" + ax_name] - d["rob_r" + ax_name][0]), "--", lw=1.5)
        ax.set_ylabel(f"rotation vector {ax_name} [deg]")
        ax.set_xlabel("time [s]")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("6-DOF trajectories: device (own frame), scaled device motion in {F}, robot (FK of the driven joints)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "session_trajectories.png"), dpi=110)
    plt.close(fig)

    # Fig. 5 C: the robot's deviation from the scaled hand motion, caps included (CSVs written before the
    # deviation columns existed only have the tracking error against the capped target).
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True)
    et, er = 1e3 * d["err_trans"], deg * d["err_rot"]
    if "deviation_trans" in d:
        dt_, dr = 1e3 * d["deviation_trans"], deg * d["deviation_rot"]
        a1.plot(t, dt_, label="device deviation (Fig. 5C)")
        a2.plot(t, dr, label="device deviation (Fig. 5C)")
        title = (f"robot vs scaled device motion before the caps: max {dt_.max():.3f} mm, RMS "
                 f"{np.sqrt(np.mean(dt_**2)):.3f} mm; max {dr.max():.3f} deg, RMS {np.sqrt(np.mean(dr**2)):.3f} deg\n"
                 f"tracking error (vs the capped target): max {et.max():.4f} mm, {er.max():.4f} deg")
    else:
        title = (f"robot vs the capped target: max {et.max():.4f} mm, RMS {np.sqrt(np.mean(et**2)):.4f} mm; "
                 f"max {er.max():.4f} deg, RMS {np.sqrt(np.mean(er**2)):.4f} deg")
    a1.plot(t, et, color="0.5", lw=1, label="tracking error (vs capped target)")
    a2.plot(t, er, color="0.5", lw=1, label="tracking error (vs capped target)")
    a1.set_ylabel("translation [mm]")
    a1.set_title(title, fontsize=9)
    a2.set_ylabel("rotation [deg]")
    a2.set_xlabel("time [s]")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "session_tracking.png"), dpi=110)
    plt.close(fig)

    # Contact force over time.
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True)
    for k, c in zip(("fx", "fy", "fz"), ("C0", "C1", "C2")):
        a1.plot(t, d[k], color=c, label=k)
    a1.plot(t, np.sqrt(d["fx"]**2 + d["fy"]**2 + d["fz"]**2), "k", lw=1, label="|F|")
    a1.set_ylabel("force on the distal fragment, {F} [N]")
    a1.legend(fontsize=8, ncol=4)
    a2.plot(t, np.sqrt(d["dev_fx"]**2 + d["dev_fy"]**2 + d["dev_fz"]**2), "k", lw=1, label="|F| at the hand")
    a2.plot(t, 1e3 * d["max_depth"], color="C3", label="max penetration [mm]")
    a2.set_xlabel("time [s]")
    a2.set_ylabel("[N] / [mm]")
    a2.legend(fontsize=8)
    for a in (a1, a2):
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "session_force.png"), dpi=110)
    plt.close(fig)

    # Fig. 6: force vectors at the contact points, near the fracture (side views). The distal fragment's
    # end face is drawn 95 mm below the ring centre (BoneModel::default_femur); the proximal shaft box is grey.
    contact = d["contacts"] > 0
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.5))
    for ax, (i, j, li, lj) in zip(axes, ((0, 2, "x", "z"), (1, 2, "y", "z"))):
        ax.add_patch(plt.Rectangle((-14.0, 100.0), 28.0, 50.0, color="0.85", label="proximal shaft box"))
        ax.plot(1e3 * d["rob_" + li], 1e3 * d["rob_" + lj] - 95.0, color="C0", lw=1, label="distal end-face centre path")
        if contact.any():
            idx = np.flatnonzero(contact)[:: max(1, contact.sum() // 30)]
            p = np.stack([d["cpx"], d["cpy"], d["cpz"]], axis=1)[idx]
            f = np.stack([d["fx"], d["fy"], d["fz"]], axis=1)[idx]
            ax.quiver(1e3 * p[:, i], 1e3 * p[:, j], f[:, i], f[:, j], color="red", angles="xy", scale_units="xy",
                      scale=0.25, width=0.004, label="force on the distal fragment (4 mm/N)")
            ax.plot(1e3 * p[:, i], 1e3 * p[:, j], ".", color="k", ms=3, label="contact point")
        ax.set_xlim(-35, 35)
        ax.set_ylim(125, 185)
        ax.set_xlabel(f"{li} in {{F}} [mm]")
        ax.set_ylabel(f"{lj} in {{F}} [mm]")
        ax.grid(alpha=0.3)
        ax.set_aspect("equal")
    axes[0].legend(fontsize=7, loc="best")
    fig.suptitle("Contact force vectors (normal to the colliding face of the distal fragment)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "session_force_vectors.png"), dpi=110)
    plt.close(fig)
    names = ["session_trajectories", "session_tracking", "session_force", "session_force_vectors"]
    traction_csv = os.path.join(os.path.dirname(os.path.abspath(csv)), "traction.csv")
    if os.path.exists(traction_csv):
        tr = load(traction_csv)
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.plot(tr["distraction_mm"], tr["muscle_force_N"], label="muscle force along the shaft")
        ax.plot(tr["distraction_mm"], tr["peak_tension_N"], label="largest unit tension")
        ax.plot(tr["distraction_mm"], tr["actuator_load_N"], label="largest linear-actuator load")
        ax.set_xlabel("distraction from the shortened position [mm]")
        ax.set_ylabel("force [N]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title("Traction against the thigh muscles (20 mm short, muscles adapted)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "session_traction.png"), dpi=110)
        plt.close(fig)
        names.append("session_traction")
    for name in names:
        print(os.path.join(out, name + ".png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
