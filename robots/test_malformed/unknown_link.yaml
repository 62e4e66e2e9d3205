# A description naming a link the URDF does not have (line 14: l_fot).
urdf: ../test_biped.urdf
torso_joints: [torso_yaw]
limbs:
  left_leg:  {joints: [l_hip_pitch, l_knee, l_ankle], end_effector: left_foot}
  right_leg: {joints: [r_hip_pitch, r_knee, r_ankle], end_effector: right_foot}
  left_arm:  {joints: [l_shoulder_pitch, l_shoulder_roll, l_elbow, l_wrist], end_effector: left_hand}
  right_arm: {joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow, r_wrist], end_effector: right_hand}
end_effectors:
  left_hand: {link: l_hand, kind: hand}
  right_hand: {link: r_hand, kind: hand}
  right_foot: {link: r_foot, kind: foot, sole: {length: 0.2, width: 0.1}}
  left_foot:
    link: l_fot
    kind: foot
    sole: {length: 0.2, width: 0.1}
