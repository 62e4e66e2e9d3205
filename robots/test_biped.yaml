# Robot description of robots/test_biped.urdf (format: docs/robot.md).
name: test_biped
urdf: test_biped.urdf
torso_joints: [torso_yaw]
limbs:
  left_leg:  {joints: [l_hip_pitch, l_knee, l_ankle], end_effector: left_foot}
  right_leg: {joints: [r_hip_pitch, r_knee, r_ankle], end_effector: right_foot}
  left_arm:  {joints: [l_shoulder_pitch, l_shoulder_roll, l_elbow, l_wrist], end_effector: left_hand}
  right_arm: {joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow, r_wrist], end_effector: right_hand}
end_effectors:
  left_foot:
    link: l_foot
    kind: foot
    origin: {xyz: [0.03, 0, -0.05]}   # the sole: bottom face of the foot box
    sole: {length: 0.2, width: 0.1}
  right_foot:
    link: r_foot
    kind: foot
    origin: {xyz: [0.03, 0, -0.05]}
    sole: {polygon: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]}   # the same, as a polygon
  left_hand: {link: l_hand, kind: hand, origin: {xyz: [0, 0, -0.04]}}
  right_hand: {link: r_hand, kind: hand, origin: {xyz: [0, 0, -0.04]}}
disabled_collisions:
  - [l_thigh, r_thigh]   # listed to test the list (they are 0.12 m apart at any pitch)
nominal_joints: {}
