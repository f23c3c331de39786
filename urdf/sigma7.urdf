<?xml version="1.0"?>
<!--
  Force Dimension sigma.7 haptic leader, right-hand device: delta (3 DoF translation) + wrist with three
  intersecting axes (3 DoF rotation) + grasp (1 DoF). Read by robossis::load_sigma7 (src/urdf/load_sigma7.cpp);
  see docs/sigma7_kinematics.md (the derivations) and docs/references.md (the sources).

  ASSUMPTIONS (Force Dimension publishes none of these numbers; every one is a labelled default of
  docs/sigma7_kinematics.md §4 and §12 and must be replaced or fitted on hardware):
    R_B = 0.060 m   base radius, motor axis to base centre        (arm<i>_motor origin, |xy|)
    r_E = 0.020 m   effector radius, forearm attachment to centre  (effector_arm<i>_mount origin, |xy|)
    L_a = 0.100 m   upper arm, motor axis to elbow                 (arm<i>_elbow_flex origin, x)
    L_b = 0.160 m   parallelogram forearm length                   (arm<i>_effector_swing origin, x)
    phi_i = 0, 120, 240 deg                                        (atan2 of arm<i>_motor origin; = its yaw)
    motor range [-30, 80] deg (model angle theta_i)                (arm<i>_motor <limit>)
    wrist ranges +-117.5, +-70, +-100 deg (datasheet, unverified)  (wrist_<k> <limit>)
    gripper 0..30 deg (CHAI3D), finger radius L_g = 0.048 m        (grasp <limit>, grasp_finger_tip_mount origin)

  FRAMES
    sigma7_device : device frame {D} of the SDK: x toward the operator, y to the operator's right, z up,
                    origin at the workspace centre (docs/sigma7_kinematics.md §3).
    delta_base    : delta frame {Delta}: origin at the base centre, z normal to the base pointing away from
                    the effector. ASSUMPTION TO VERIFY ON HARDWARE: the mapping p_dev = M (p_Delta - c_0)
                    with M = Ry(-90 deg) = [[0,0,-1],[0,1,0],[1,0,0]] and c_0 = (0, 0, -0.150) m, i.e. the
                    delta axis is horizontal, motors at the rear, arm 0 at the top. It is encoded by the
                    joint delta_mount: rotation M, translation -M c_0 = (-0.150, 0, 0).
    effector      : effector centre, axes parallel to delta_base (the parallelograms keep it so).
    handle        : the frame reported by dhdGetPositionAndOrientationFrame: origin at the intersection of
                    the wrist axes (= effector centre), identity rotation in {D} at zero wrist angles.

  LOOP-CLOSURE CONVENTION (a URDF is a tree). Each delta arm i in {0, 1, 2} is an open chain
      delta_base -arm<i>_motor (active, theta_i)-> arm<i>_upper -arm<i>_elbow_flex-> arm<i>_elbow
      -arm<i>_elbow_swing-> arm<i>_forearm -arm<i>_effector_swing-> arm<i>_distal
      -arm<i>_effector_flex-> arm<i>_tip
  and the effector hangs from delta_base by the floating joint effector_floating (its origin is the home
  pose c_0; the closures, not the floating joint, fix the effector). The loops close by name: the link
  arm<i>_tip must coincide (position and orientation) with the link effector_arm<i>, a fixed child of the
  effector. The passive values that close the loops are computed by robossis::delta_arm_joints.
  The elbow pair (flex about y, swing about z) and the distal pair (swing, flex) stand for the parallelogram:
  the distal joints undo the proximal ones, so the parallelogram keeps arm<i>_tip parallel to the motor frame.

  The wrist chain effector -wrist_1-> wrist_link_1 -wrist_2-> wrist_link_2 -wrist_3-> handle has intersecting
  axes (no translations); its axis order and signs are read from the <axis> elements (default x, y, z in
  {D}; an assumption, docs/sigma7_kinematics.md §8: fit on hardware against dhdGetOrientationFrame).
  Handedness is read from the grasp limits: [0, max] right hand, [-max, 0] left hand.
  The <visual> shapes are indicative only (sized for the defaults, not read by the loader).
-->
<robot name="sigma7_right">
  <link name="sigma7_device"/>
  <link name="delta_base">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.01"/></geometry>
    </visual>
  </link>
  <joint name="delta_mount" type="fixed">
    <parent link="sigma7_device"/>
    <child link="delta_base"/>
    <!-- ASSUMPTION: M = Ry(-pi/2), c_0 = (0, 0, -0.150) m in {Delta}; xyz = -M c_0 -->
    <origin xyz="-0.150 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>

  <!-- arm 0: phi_0 = 0 deg -->
  <link name="arm0_upper">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.012 0.012"/></geometry>
    </visual>
  </link>
  <link name="arm0_elbow"/>
  <link name="arm0_forearm">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.08 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.004" length="0.16"/></geometry>
    </visual>
  </link>
  <link name="arm0_distal"/>
  <link name="arm0_tip"/>
  <joint name="arm0_motor" type="revolute">
    <parent link="delta_base"/>
    <child link="arm0_upper"/>
    <!-- R_B (cos phi, sin phi, 0), yaw phi: the motor axis (y) is tangent (ASSUMPTION R_B = 0.060 m) -->
    <origin xyz="0.06 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="1.3962634015954636" effort="2.0" velocity="20.0"/>
  </joint>
  <joint name="arm0_elbow_flex" type="continuous">
    <parent link="arm0_upper"/>
    <child link="arm0_elbow"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>  <!-- L_a (ASSUMPTION) -->
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="arm0_elbow_swing" type="continuous">
    <parent link="arm0_elbow"/>
    <child link="arm0_forearm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="arm0_effector_swing" type="continuous">
    <parent link="arm0_forearm"/>
    <child link="arm0_distal"/>
    <origin xyz="0.16 0 0" rpy="0 0 0"/>  <!-- L_b (ASSUMPTION) -->
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="arm0_effector_flex" type="continuous">
    <parent link="arm0_distal"/>
    <child link="arm0_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- arm 1: phi_1 = 120 deg -->
  <link name="arm1_upper">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.012 0.012"/></geometry>
    </visual>
  </link>
  <link name="arm1_elbow"/>
  <link name="arm1_forearm">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.08 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.004" length="0.16"/></geometry>
    </visual>
  </link>
  <link name="arm1_distal"/>
  <link name="arm1_tip"/>
  <joint name="arm1_motor" type="revolute">
    <parent link="delta_base"/>
    <child link="arm1_upper"/>
    <!-- R_B (cos phi, sin phi, 0), yaw phi: the motor axis (y) is tangent (ASSUMPTION R_B = 0.060 m) -->
    <origin xyz="-0.03 0.05196152422706632 0" rpy="0 0 2.0943951023931953"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="1.3962634015954636" effort="2.0" velocity="20.0"/>
  </joint>
  <joint name="arm1_elbow_flex" type="continuous">
    <parent link="arm1_upper"/>
    <child link="arm1_elbow"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>  <!-- L_a (ASSUMPTION) -->
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="arm1_elbow_swing" type="continuous">
    <parent link="arm1_elbow"/>
    <child link="arm1_forearm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="arm1_effector_swing" type="continuous">
    <parent link="arm1_forearm"/>
    <child link="arm1_distal"/>
    <origin xyz="0.16 0 0" rpy="0 0 0"/>  <!-- L_b (ASSUMPTION) -->
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="arm1_effector_flex" type="continuous">
    <parent link="arm1_distal"/>
    <child link="arm1_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- arm 2: phi_2 = 240 deg -->
  <link name="arm2_upper">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.012 0.012"/></geometry>
    </visual>
  </link>
  <link name="arm2_elbow"/>
  <link name="arm2_forearm">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.08 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.004" length="0.16"/></geometry>
    </visual>
  </link>
  <link name="arm2_distal"/>
  <link name="arm2_tip"/>
  <joint name="arm2_motor" type="revolute">
    <parent link="delta_base"/>
    <child link="arm2_upper"/>
    <!-- R_B (cos phi, sin phi, 0), yaw phi: the motor axis (y) is tangent (ASSUMPTION R_B = 0.060 m) -->
    <origin xyz="-0.03000000000000003 -0.0519615242270663 0" rpy="0 0 4.1887902047863905"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="1.3962634015954636" effort="2.0" velocity="20.0"/>
  </joint>
  <joint name="arm2_elbow_flex" type="continuous">
    <parent link="arm2_upper"/>
    <child link="arm2_elbow"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>  <!-- L_a (ASSUMPTION) -->
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="arm2_elbow_swing" type="continuous">
    <parent link="arm2_elbow"/>
    <child link="arm2_forearm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="arm2_effector_swing" type="continuous">
    <parent link="arm2_forearm"/>
    <child link="arm2_distal"/>
    <origin xyz="0.16 0 0" rpy="0 0 0"/>  <!-- L_b (ASSUMPTION) -->
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="arm2_effector_flex" type="continuous">
    <parent link="arm2_distal"/>
    <child link="arm2_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- effector: placed in the tree by a floating joint at its home pose c_0; fixed by the loop closures -->
  <link name="effector">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.008"/></geometry>
    </visual>
  </link>
  <joint name="effector_floating" type="floating">
    <parent link="delta_base"/>
    <child link="effector"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
  </joint>
  <link name="effector_arm0"/>
  <joint name="effector_arm0_mount" type="fixed">
    <parent link="effector"/>
    <child link="effector_arm0"/>
    <!-- r_E (cos phi, sin phi, 0), yaw phi (ASSUMPTION r_E = 0.020 m); must coincide with arm0_tip -->
    <origin xyz="0.02 0 0" rpy="0 0 0"/>
  </joint>
  <link name="effector_arm1"/>
  <joint name="effector_arm1_mount" type="fixed">
    <parent link="effector"/>
    <child link="effector_arm1"/>
    <!-- r_E (cos phi, sin phi, 0), yaw phi (ASSUMPTION r_E = 0.020 m); must coincide with arm1_tip -->
    <origin xyz="-0.01 0.01732050807568877 0" rpy="0 0 2.0943951023931953"/>
  </joint>
  <link name="effector_arm2"/>
  <joint name="effector_arm2_mount" type="fixed">
    <parent link="effector"/>
    <child link="effector_arm2"/>
    <!-- r_E (cos phi, sin phi, 0), yaw phi (ASSUMPTION r_E = 0.020 m); must coincide with arm2_tip -->
    <origin xyz="-0.01 -0.01732050807568877 0" rpy="0 0 4.1887902047863905"/>
  </joint>

  <!-- wrist: three intersecting axes, order x-y-z in {D} (ASSUMPTION, docs/sigma7_kinematics.md §8) -->
  <link name="wrist_link_1"/>
  <link name="wrist_link_2"/>
  <link name="handle">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.04 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.012" length="0.08"/></geometry>
    </visual>
  </link>
  <joint name="wrist_1" type="revolute">
    <parent link="effector"/>
    <child link="wrist_link_1"/>
    <!-- rotation M^T = Ry(+pi/2): the wrist frame is the identity in {D} at zero angles -->
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0507" upper="2.0507" effort="0.4" velocity="20.0"/>
  </joint>
  <joint name="wrist_2" type="revolute">
    <parent link="wrist_link_1"/>
    <child link="wrist_link_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217" upper="1.2217" effort="0.4" velocity="20.0"/>
  </joint>
  <joint name="wrist_3" type="revolute">
    <parent link="wrist_link_2"/>
    <child link="handle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453" upper="1.7453" effort="0.4" velocity="20.0"/>
  </joint>

  <!-- grasp: right hand opens toward positive angles (docs/sigma7_kinematics.md §3); pivot position ASSUMED -->
  <link name="grasp_finger">
    <visual>  <!-- indicative shape for viewers; not read by the loader -->
      <origin xyz="0.024 0 0" rpy="0 0 0"/>
      <geometry><box size="0.048 0.01 0.004"/></geometry>
    </visual>
  </link>
  <link name="grasp_finger_tip"/>
  <joint name="grasp" type="revolute">
    <parent link="handle"/>
    <child link="grasp_finger"/>
    <origin xyz="0.020 0 -0.030" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5235987755982988" effort="0.4" velocity="20.0"/>
  </joint>
  <joint name="grasp_finger_tip_mount" type="fixed">
    <parent link="grasp_finger"/>
    <child link="grasp_finger_tip"/>
    <!-- L_g = 0.048 m from the grasp axis (ASSUMPTION): gap = 2 L_g sin(angle / 2) -->
    <origin xyz="0.048 0 0" rpy="0 0 0"/>
  </joint>
</robot>
