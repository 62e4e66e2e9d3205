# Robot description of Atlas v3 without head (Boston Dynamics / DRC), the URDF
# and meshes shipped by Debian's dart-doc (BSD-2-clause, the DART copyright).
# Format: docs/robot.md. 27 revolute joints + 6 fixed camera joints; with the
# floating base 33 degrees of freedom.
name: atlas_v3
urdf: /usr/share/doc/dart/data/sdf/atlas/atlas_v3_no_head.urdf

torso_joints: [back_bkz, back_bky, back_bkx]

limbs:
  left_leg:
    joints: [l_leg_hpz, l_leg_hpx, l_leg_hpy, l_leg_kny, l_leg_aky, l_leg_akx]
    end_effector: left_foot
  right_leg:
    joints: [r_leg_hpz, r_leg_hpx, r_leg_hpy, r_leg_kny, r_leg_aky, r_leg_akx]
    end_effector: right_foot
  left_arm:
    joints: [l_arm_shy, l_arm_shx, l_arm_ely, l_arm_elx, l_arm_wry, l_arm_wrx]
    end_effector: left_hand
  right_arm:
    joints: [r_arm_shy, r_arm_shx, r_arm_ely, r_arm_elx, r_arm_wry, r_arm_wrx]
    end_effector: right_hand

end_effectors:
  # The sole: the flat bottom of l_foot.stl / r_foot.stl (126 vertices within
  # 2 mm of the lowest), x in [-0.084, 0.180], y in [-0.065, 0.066]; its plane
  # at the lowest vertex, z = -0.080970 (left) and -0.081351 (right) in the
  # foot frame: the two meshes differ by 0.38 mm (measured on the meshes).
  left_foot:
    link: l_foot
    kind: foot
    origin: {xyz: [0.0475, 0.0, -0.080970]}
    sole: {length: 0.263, width: 0.13}
  right_foot:
    link: r_foot
    kind: foot
    origin: {xyz: [0.0475, 0.0, -0.081351]}
    sole: {length: 0.263, width: 0.13}
  # Grasp point: the palm centre, 0.1 m out along the hand's y axis (l_hand.stl
  # spans y in [-0.035, 0.125]; the right hand mirrors it).
  left_hand:
    link: l_hand
    kind: hand
    origin: {xyz: [0.0, 0.1, 0.0]}
  right_hand:
    link: r_hand
    kind: hand
    origin: {xyz: [0.0, -0.1, 0.0]}

# Standing: knees bent a little, each hip rolled out by 0.1 rad (the thigh
# meshes overlap by 4 mm when the legs are parallel, and their capsules need
# about 0.1 rad to part), feet flat, arms in the walking posture below.
nominal_joints:
  l_leg_hpx: 0.1
  l_leg_akx: -0.1
  r_leg_hpx: -0.1
  r_leg_akx: 0.1
  l_leg_hpy: -0.3
  l_leg_kny: 0.6
  l_leg_aky: -0.3
  r_leg_hpy: -0.3
  r_leg_kny: 0.6
  r_leg_aky: -0.3
  # Arms close to the body, elbows bent and forearms forward (the walking
  # posture): the widest point is the shoulders (0.77 m across the capsules),
  # so the robot fits between the handrails of 1 m stairs.
  l_arm_shx: -1.5
  r_arm_shx: 1.5
  l_arm_shy: -0.3
  r_arm_shy: -0.3
  l_arm_ely: 1.57
  r_arm_ely: 1.57
  l_arm_elx: 0.5
  r_arm_elx: -0.5

# The tracking phase (full-body search on stairs) starts with the elbows bent
# further (forearms up): in the walking posture the hands hang in front of the
# thighs, and a thigh raised by more than 0.85 rad (stepping up a tread) hits
# its hand; with elx 1.5 it rises 1.55 rad free and the body is no wider
# (measured with the fast geometry).
tracking_joints:
  l_arm_elx: 1.5
  r_arm_elx: -1.5

collision:
  max_capsules_per_mesh: 3
  capsule_padding: 0.0

# Besides adjacent links (always skipped), the pairs that meet in one joint
# housing and overlap there at any joint value (MoveIt: "Default"/"Always"), and
# the shoulder links the upper torso holds that never reached anything else in
# sampling ("Never"). Measured with 2000 seeded random configurations in exact
# mode: pelvis-lglut 2000/2000, pelvis-mtorso 1414, pelvis-uleg ~690, ltorso-r_lglut
# 410, uglut-uleg 18-66, lleg-foot 5-7 (all inside the hip, torso or ankle
# housings); utorso-scap and scap-larm 0.
disabled_collisions:
  # torso housing (pelvis - ltorso - mtorso - utorso)
  - [pelvis, mtorso]
  - [pelvis, utorso]
  # hip housings (pelvis - uglut - lglut - uleg), and the lower torso inside the pelvis
  - [pelvis, l_lglut]
  - [pelvis, r_lglut]
  - [pelvis, l_uleg]
  - [pelvis, r_uleg]
  - [l_uglut, l_uleg]
  - [r_uglut, r_uleg]
  - [ltorso, l_uglut]
  - [ltorso, r_uglut]
  - [ltorso, l_lglut]
  - [ltorso, r_lglut]
  # ankle housings (lleg - talus - foot)
  - [l_lleg, l_foot]
  - [r_lleg, r_foot]
  # shoulders (utorso - clav - scap - uarm - larm)
  - [utorso, l_scap]
  - [utorso, r_scap]
  - [l_scap, l_larm]
  - [r_scap, r_larm]
