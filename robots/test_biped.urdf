<?xml version="1.0"?>
<!-- A small biped for the tests (tests/humanoid): boxes, cylinders and spheres only,
     so every distance is easy to compute by hand. Pelvis (root) 0.9 m above the
     soles at the zero pose; legs of hip pitch, knee, ankle pitch; arms of shoulder
     pitch, shoulder roll, elbow, wrist roll; a torso yaw joint. x forward, y left,
     z up. Masses: 10 + 20 + 2 * (3 + 2 + 1) + 2 * (1.5 + 1 + 0.5) = 48 kg.
     Zero pose, pelvis frame: pelvis box x, y in [-0.1, 0.1], z [-0.05, 0.05];
     torso box x [-0.1, 0.1], y [-0.15, 0.15], z [0.1, 0.5]; arms (radius 0.03)
     hang at y = +-0.27 from the shoulders at z = 0.45, hands (spheres of 0.04)
     centred at z = -0.19; thighs and shins (radius 0.04) at y = +-0.1; soles at
     z = -0.9, x [-0.07, 0.13], |y| in [0.05, 0.15]. The arms stand clear of
     the torso and pelvis capsules too, so the zero pose is free in both modes. -->
<robot name="test_biped">
  <link name="pelvis">
    <inertial><mass value="10"/><origin xyz="0 0 0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="torso_yaw" type="revolute">
    <parent link="pelvis"/><child link="torso"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="torso">
    <inertial><mass value="20"/><origin xyz="0 0 0.25"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><box size="0.2 0.3 0.4"/></geometry></collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="pelvis"/><child link="l_thigh"/>
    <origin xyz="0 0.1 -0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="l_thigh">
    <inertial><mass value="3"/><origin xyz="0 0 -0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shin"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="l_shin">
    <inertial><mass value="2"/><origin xyz="0 0 -0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="l_ankle" type="revolute">
    <parent link="l_shin"/><child link="l_foot"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="l_foot">
    <inertial><mass value="1"/><origin xyz="0.03 0 -0.025"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0.03 0 -0.025"/><geometry><box size="0.2 0.1 0.05"/></geometry></collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="pelvis"/><child link="r_thigh"/>
    <origin xyz="0 -0.1 -0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_thigh">
    <inertial><mass value="3"/><origin xyz="0 0 -0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shin"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_shin">
    <inertial><mass value="2"/><origin xyz="0 0 -0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="r_ankle" type="revolute">
    <parent link="r_shin"/><child link="r_foot"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_foot">
    <inertial><mass value="1"/><origin xyz="0.03 0 -0.025"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0.03 0 -0.025"/><geometry><box size="0.2 0.1 0.05"/></geometry></collision>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="l_shoulder"/>
    <origin xyz="0 0.27 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="l_shoulder"/>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder"/><child link="l_upper_arm"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <link name="l_upper_arm">
    <inertial><mass value="1.5"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <origin xyz="0 0 -0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.0" effort="100" velocity="5"/>
  </joint>
  <link name="l_forearm">
    <inertial><mass value="1"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <joint name="l_wrist" type="revolute">
    <parent link="l_forearm"/><child link="l_hand"/>
    <origin xyz="0 0 -0.3"/><axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="l_hand">
    <inertial><mass value="0.5"/><origin xyz="0 0 -0.04"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="r_shoulder"/>
    <origin xyz="0 -0.27 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_shoulder"/>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder"/><child link="r_upper_arm"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_upper_arm">
    <inertial><mass value="1.5"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0 0 -0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_forearm">
    <inertial><mass value="1"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <joint name="r_wrist" type="revolute">
    <parent link="r_forearm"/><child link="r_hand"/>
    <origin xyz="0 0 -0.3"/><axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="r_hand">
    <inertial><mass value="0.5"/><origin xyz="0 0 -0.04"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
</robot>
