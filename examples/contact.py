#!/usr/bin/python3
"""Bone contact from Python: two boxes by SAT, the same over N pairs in one batch call, and the paper's
penalty force (eq. 6-7) while the distal fragment is pushed into the proximal one.

Run: PYTHONPATH=<build>/python /usr/bin/python3 examples/contact.py
"""
import numpy as np

import robossis as rb

# Two shaft boxes 28 x 28 x 200 mm, the distal one 2 mm into the proximal one along z.
proximal = rb.Obb(center=[0, 0, 0], rotation=np.eye(3), half_extents=[0.014, 0.014, 0.100])
distal = rb.Obb(center=[0.004, 0, 0.198], rotation=np.eye(3), half_extents=[0.014, 0.014, 0.100])
c = rb.sat_contact(proximal, distal)
print(f"single pair: colliding={c.colliding} depth={1e3 * c.depth:.3f} mm normal={c.normal} axis={c.axis}")
print(f"  force on the distal box (k = 1000 N/m): {1000.0 * c.depth * c.normal} N")

# A batch: the distal box swept along z past contact, with a small random tilt per pair.
rng = np.random.default_rng(1)
n = 10000
z = np.linspace(0.19, 0.21, n)
b_centers = np.column_stack([np.full(n, 0.004), np.zeros(n), z])
b_rotations = np.stack([rb.so3_exp(w) for w in rng.normal(scale=0.02, size=(n, 3))])
a_centers = np.zeros((n, 3))
a_rotations = np.tile(np.eye(3), (n, 1, 1))
extents = np.tile([0.014, 0.014, 0.100], (n, 1))
colliding, depth, normal = rb.sat_contact_batch(a_centers, a_rotations, extents, b_centers, b_rotations, extents)
print(f"batch of {n}: {colliding.sum()} colliding, max depth {1e3 * depth.max():.3f} mm, "
      f"first separated at z = {1e3 * z[np.argmin(colliding)]:.2f} mm")

# The femur model: push the distal fragment 8 mm toward the proximal one from home (5 mm gap).
bones = rb.BoneModel.default_femur()
params = rb.PenaltyParameters(stiffness=1000.0, damping=10.0)
for dz in (0.0, -0.004, -0.006, -0.008):
    d = rb.compute_bone_contact(bones, [0, 0, 0.25 + dz], np.eye(3), linear_velocity=[0, 0, -0.01], params=params)
    print(f"  ring z offset {1e3 * dz:+.0f} mm: {d.contact_count} pairs, depth {1e3 * d.max_depth:.2f} mm, "
          f"force {np.round(d.force, 3)} N")
