#!/usr/bin/python3
"""Sigma.7 model from Python: delta FK/IK round trip, Jacobian and joint torques for a force, wrist FK/IK, and
the full 7-joint device state, on a circle in the device frame.

Run: PYTHONPATH=<build>/python /usr/bin/python3 examples/sigma7.py
"""
import numpy as np

import robossis as rb

s7 = rb.load_sigma7()
print(s7, "geometry:", {k: np.round(v, 4) for k, v in s7.geometry.items()})
worst = 0.0
for phase in np.linspace(0, 2 * np.pi, 9)[:-1]:
    p = 0.04 * np.array([np.cos(phase), np.sin(phase), 0.3 * np.sin(2 * phase)])
    ik = s7.delta_ik(p)
    fk = s7.delta_fk(ik.angles)
    worst = max(worst, np.linalg.norm(fk.position - p))
    tau = s7.delta_joint_torques(ik.angles, force=[0, 0, -2.0])  # 2 N down on the handle
    print(f"p = {np.round(1e3 * p, 1)} mm -> q = {np.round(np.degrees(ik.angles), 2)} deg, "
          f"tau(2 N down) = {np.round(tau.torques, 4)} N m")
print(f"delta FK(IK(p)) worst error {worst:.1e} m")
R = rb.so3_exp([0.2, -0.3, 0.4])
q = s7.wrist_ik(R)
print(f"wrist: q = {np.round(np.degrees(q), 3)} deg, |wrist_fk(q) - R| = {np.abs(s7.wrist_fk(q) - R).max():.1e}")
j = s7.joints_from_state([0.01, 0.02, -0.01], R, gripper_angle=0.3)
st = s7.state_from_joints(j.joints)
print(f"7 joints {np.round(j.joints, 4)} -> position {np.round(1e3 * st.position, 3)} mm, gap {1e3 * st.gripper_gap:.2f} mm")
radius, direction = s7.reachable_workspace_radius(directions=200)
print(f"well-conditioned workspace radius {1e3 * radius:.1f} mm (limited along {np.round(direction, 2)})")
