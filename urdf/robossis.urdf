<?xml version="1.0"?>
<!--
  Robossis 3-RRPS surgical robot (femur fracture reduction), kinematic model for robossis.
  Read by robossis::load_robossis() (src/urdf/load_robossis.cpp); see docs/robossis_kinematics.md.

  ASSUMPTIONS: no Robossis dimensions are published (docs/robossis_kinematics.md §1). Every number below
  is the labelled default of docs/robossis_kinematics.md §10, sized for an adult thigh:
    ASSUMPTION fixed-ring joint-circle radius R_b = 0.150 m  (origins of leg{i}_theta)
    ASSUMPTION moving-ring joint-circle radius R_p = 0.150 m (origins of ring_anchor{i}_mount)
    ASSUMPTION leg angles phi_i = 0, 90, 180 deg on both rings (one semicircle, open side toward -y)
    ASSUMPTION home pose P0 = (0, 0, 0.250) m, R0 = I      (origin of moving_ring_float)
    ASSUMPTION leg length d_i (pivot to pivot) in [0.18, 0.33] m, 150 mm stroke (limit of leg{i}_d)
    ASSUMPTION actuated swing theta_i within +-35 deg       (limit of leg{i}_theta)
    ASSUMPTION passive swing psi_i within +-35 deg          (limit of leg{i}_psi)
    ASSUMPTION spherical-joint cone half-angle <= 40 deg     (limits of leg{i}_sph_y and leg{i}_sph_x)
    ASSUMPTION actuator ratings 500 N / 50 N*m               (effort of leg{i}_d / leg{i}_theta)
    ASSUMPTION actuated axis radial, passive axis tangent (docs/robossis_kinematics.md §3: the tangent
               choice is singular at home)
    ASSUMPTION bone boxes: the default adult femur of contact/bone_model.hpp (links proximal_bone and
               distal_bone)
  Replace them here when real data exists; the loader reads every one of them from this file.

  Structure (URDF is a tree; the three loops are closed by a naming convention):
    fixed_ring (root, frame {F}: origin at the ring centre, z toward the moving ring, x toward leg 1)
      leg{i}_theta   revolute  actuated U-joint axis a1 (joint x axis); origin = A_i, rotation = leg frame Q_i
      leg{i}_psi     revolute  passive U-joint axis a2 (joint y axis), same centre A_i
      leg{i}_d       prismatic leg axis (joint z axis); joint value = d_i = |B_i - A_i|, so the child
                     leg{i}_upper has its origin at the spherical centre B_i
      leg{i}_sph_z / leg{i}_sph_y / leg{i}_sph_x  the spherical joint as three revolutes about z, y, x at
                     B_i: the ZYX Euler angles of R_S,i = R_leg,i^T R C_i
      leg{i}_tip     loop-closure frame of the leg (child of leg{i}_sph_x)
      moving_ring_float  floating: the moving ring {M}, described once; its origin is the HOME POSE
        ring_anchor{i}   loop-closure frame on the ring: origin = b_i, rotation = socket mount C_i
        distal_bone      fixed to the moving ring
      proximal_bone      fixed to the fixed ring
  Loop closure: with the joint values given by the inverse kinematics, frame leg{i}_tip coincides
  (position and rotation) with frame ring_anchor{i}, i = 1, 2, 3. A file without these frames is rejected.
-->
<robot name="robossis">
  <material name="ring"><color rgba="0.7 0.7 0.75 1"/></material>
  <material name="leg"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="bone"><color rgba="0.95 0.92 0.8 1"/></material>

  <link name="fixed_ring"/>

  <!-- Moving ring {M}, described once. ASSUMPTION home pose P0 = (0, 0, 0.250) m, R0 = I. -->
  <link name="moving_ring"/>
  <joint name="moving_ring_float" type="floating">
    <parent link="fixed_ring"/>
    <child link="moving_ring"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>

  <!-- ===== Leg 1: ASSUMPTION phi_1 = 0 deg, A_1 = R_b [cos phi, sin phi, 0], b_1 = R_p [cos phi, sin phi, 0] ===== -->
  <link name="leg1_yoke"/>
  <link name="leg1_lower">
    <visual><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.02" length="0.15"/></geometry><material name="leg"/></visual>
  </link>
  <link name="leg1_upper">
    <visual><origin xyz="0 0 -0.06"/><geometry><cylinder radius="0.012" length="0.12"/></geometry><material name="leg"/></visual>
  </link>
  <link name="leg1_sph_a"/>
  <link name="leg1_sph_b"/>
  <link name="leg1_tip"/>
  <link name="ring_anchor1"/>
  <!-- Actuated revolute theta_1: axis a1 = radial (x of the leg frame Q_1 = Rz(phi_1)). ASSUMPTION +-35 deg, 50 N*m. -->
  <joint name="leg1_theta" type="revolute">
    <parent link="fixed_ring"/>
    <child link="leg1_yoke"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="50" velocity="1.0"/>
  </joint>
  <!-- Passive revolute psi_1 (second U-joint axis, tangent at theta = 0). ASSUMPTION +-35 deg. -->
  <joint name="leg1_psi" type="revolute">
    <parent link="leg1_yoke"/>
    <child link="leg1_lower"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="0" velocity="10"/>
  </joint>
  <!-- Prismatic d_1: joint value = pivot-to-pivot length. ASSUMPTION [0.18, 0.33] m, 500 N. -->
  <joint name="leg1_d" type="prismatic">
    <parent link="leg1_lower"/>
    <child link="leg1_upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.18" upper="0.33" effort="500" velocity="0.05"/>
  </joint>
  <!-- Spherical joint at B_1 as three revolutes (ZYX Euler angles of R_S). ASSUMPTION cone <= 40 deg:
       the loader takes the cone half-angle from the limits of leg1_sph_y and leg1_sph_x. -->
  <joint name="leg1_sph_z" type="continuous">
    <parent link="leg1_upper"/>
    <child link="leg1_sph_a"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="leg1_sph_y" type="revolute">
    <parent link="leg1_sph_a"/>
    <child link="leg1_sph_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="0" velocity="10"/>
  </joint>
  <joint name="leg1_sph_x" type="revolute">
    <parent link="leg1_sph_b"/>
    <child link="leg1_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="0" velocity="10"/>
  </joint>
  <!-- Loop-closure frame on the moving ring: b_1, socket mount C_1 = Rz(phi_1) (R_S = I at home). -->
  <joint name="ring_anchor1_mount" type="fixed">
    <parent link="moving_ring"/>
    <child link="ring_anchor1"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ===== Leg 2: ASSUMPTION phi_2 = 90 deg, A_2 = R_b [cos phi, sin phi, 0], b_2 = R_p [cos phi, sin phi, 0] ===== -->
  <link name="leg2_yoke"/>
  <link name="leg2_lower">
    <visual><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.02" length="0.15"/></geometry><material name="leg"/></visual>
  </link>
  <link name="leg2_upper">
    <visual><origin xyz="0 0 -0.06"/><geometry><cylinder radius="0.012" length="0.12"/></geometry><material name="leg"/></visual>
  </link>
  <link name="leg2_sph_a"/>
  <link name="leg2_sph_b"/>
  <link name="leg2_tip"/>
  <link name="ring_anchor2"/>
  <!-- Actuated revolute theta_2: axis a1 = radial (x of the leg frame Q_2 = Rz(phi_2)). ASSUMPTION +-35 deg, 50 N*m. -->
  <joint name="leg2_theta" type="revolute">
    <parent link="fixed_ring"/>
    <child link="leg2_yoke"/>
    <origin xyz="0 0.15 0" rpy="0 0 1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="50" velocity="1.0"/>
  </joint>
  <!-- Passive revolute psi_2 (second U-joint axis, tangent at theta = 0). ASSUMPTION +-35 deg. -->
  <joint name="leg2_psi" type="revolute">
    <parent link="leg2_yoke"/>
    <child link="leg2_lower"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="0" velocity="10"/>
  </joint>
  <!-- Prismatic d_2: joint value = pivot-to-pivot length. ASSUMPTION [0.18, 0.33] m, 500 N. -->
  <joint name="leg2_d" type="prismatic">
    <parent link="leg2_lower"/>
    <child link="leg2_upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.18" upper="0.33" effort="500" velocity="0.05"/>
  </joint>
  <!-- Spherical joint at B_2 as three revolutes (ZYX Euler angles of R_S). ASSUMPTION cone <= 40 deg:
       the loader takes the cone half-angle from the limits of leg2_sph_y and leg2_sph_x. -->
  <joint name="leg2_sph_z" type="continuous">
    <parent link="leg2_upper"/>
    <child link="leg2_sph_a"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="leg2_sph_y" type="revolute">
    <parent link="leg2_sph_a"/>
    <child link="leg2_sph_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="0" velocity="10"/>
  </joint>
  <joint name="leg2_sph_x" type="revolute">
    <parent link="leg2_sph_b"/>
    <child link="leg2_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="0" velocity="10"/>
  </joint>
  <!-- Loop-closure frame on the moving ring: b_2, socket mount C_2 = Rz(phi_2) (R_S = I at home). -->
  <joint name="ring_anchor2_mount" type="fixed">
    <parent link="moving_ring"/>
    <child link="ring_anchor2"/>
    <origin xyz="0 0.15 0" rpy="0 0 1.570796326794897"/>
  </joint>

  <!-- ===== Leg 3: ASSUMPTION phi_3 = 180 deg, A_3 = R_b [cos phi, sin phi, 0], b_3 = R_p [cos phi, sin phi, 0] ===== -->
  <link name="leg3_yoke"/>
  <link name="leg3_lower">
    <visual><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.02" length="0.15"/></geometry><material name="leg"/></visual>
  </link>
  <link name="leg3_upper">
    <visual><origin xyz="0 0 -0.06"/><geometry><cylinder radius="0.012" length="0.12"/></geometry><material name="leg"/></visual>
  </link>
  <link name="leg3_sph_a"/>
  <link name="leg3_sph_b"/>
  <link name="leg3_tip"/>
  <link name="ring_anchor3"/>
  <!-- Actuated revolute theta_3: axis a1 = radial (x of the leg frame Q_3 = Rz(phi_3)). ASSUMPTION +-35 deg, 50 N*m. -->
  <joint name="leg3_theta" type="revolute">
    <parent link="fixed_ring"/>
    <child link="leg3_yoke"/>
    <origin xyz="-0.15 0 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="50" velocity="1.0"/>
  </joint>
  <!-- Passive revolute psi_3 (second U-joint axis, tangent at theta = 0). ASSUMPTION +-35 deg. -->
  <joint name="leg3_psi" type="revolute">
    <parent link="leg3_yoke"/>
    <child link="leg3_lower"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="0" velocity="10"/>
  </joint>
  <!-- Prismatic d_3: joint value = pivot-to-pivot length. ASSUMPTION [0.18, 0.33] m, 500 N. -->
  <joint name="leg3_d" type="prismatic">
    <parent link="leg3_lower"/>
    <child link="leg3_upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.18" upper="0.33" effort="500" velocity="0.05"/>
  </joint>
  <!-- Spherical joint at B_3 as three revolutes (ZYX Euler angles of R_S). ASSUMPTION cone <= 40 deg:
       the loader takes the cone half-angle from the limits of leg3_sph_y and leg3_sph_x. -->
  <joint name="leg3_sph_z" type="continuous">
    <parent link="leg3_upper"/>
    <child link="leg3_sph_a"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="leg3_sph_y" type="revolute">
    <parent link="leg3_sph_a"/>
    <child link="leg3_sph_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="0" velocity="10"/>
  </joint>
  <joint name="leg3_sph_x" type="revolute">
    <parent link="leg3_sph_b"/>
    <child link="leg3_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="0" velocity="10"/>
  </joint>
  <!-- Loop-closure frame on the moving ring: b_3, socket mount C_3 = Rz(phi_3) (R_S = I at home). -->
  <joint name="ring_anchor3_mount" type="fixed">
    <parent link="moving_ring"/>
    <child link="ring_anchor3"/>
    <origin xyz="-0.15 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- ===== Bone fragments (paper V.B, Fig. 4): ASSUMPTION adult femur, transverse mid-shaft fracture.
       Femur axis along z of {F}; hip toward -z, knee toward +z. Box origin = centre, size = full extents. ===== -->
  <link name="proximal_bone">
    <!-- proximal shaft: z_F in [-0.050, 0.150] m, 28 x 28 mm -->
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.028 0.028 0.2"/></geometry><material name="bone"/></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><box size="0.028 0.028 0.2"/></geometry></collision>
    <!-- proximal segment (trochanteric region and neck): z_F in [-0.110, -0.050] m, 70 x 50 mm -->
    <visual><origin xyz="0 0 -0.08"/><geometry><box size="0.07 0.05 0.06"/></geometry><material name="bone"/></visual>
    <collision><origin xyz="0 0 -0.08" rpy="0 0 0"/><geometry><box size="0.07 0.05 0.06"/></geometry></collision>
  </link>
  <joint name="proximal_bone_mount" type="fixed">
    <parent link="fixed_ring"/>
    <child link="proximal_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="distal_bone">
    <!-- distal shaft: z_F in [0.155, 0.305] m at home (5 mm fracture gap), 28 x 28 mm; in {M}: -0.095..0.055 -->
    <visual><origin xyz="0 0 -0.02"/><geometry><box size="0.028 0.028 0.15"/></geometry><material name="bone"/></visual>
    <collision><origin xyz="0 0 -0.02" rpy="0 0 0"/><geometry><box size="0.028 0.028 0.15"/></geometry></collision>
    <!-- distal segment (condyles): z_F in [0.305, 0.350] m at home, 80 x 60 mm -->
    <visual><origin xyz="0 0 0.0775"/><geometry><box size="0.08 0.06 0.045"/></geometry><material name="bone"/></visual>
    <collision><origin xyz="0 0 0.0775" rpy="0 0 0"/><geometry><box size="0.08 0.06 0.045"/></geometry></collision>
  </link>
  <joint name="distal_bone_mount" type="fixed">
    <parent link="moving_ring"/>
    <child link="distal_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
