# A hall with clutter and a cable tray (issue 16's scene classes): crates, drums and a pallet spread over a
# 12 x 8 m floor with gaps from 0.7 m (too narrow for Atlas's 0.77 m body) to 1.4 m between them, and a cable
# tray 1.55-1.70 m above the floor across the hall's middle, with a 1.5 m opening at its north end. 'far_goal'
# lies beyond the tray, past three drums (1.2 m between them and the tray); 'nook_goal' in a nook between
# crates, entered through a 1.1 m gap, facing out of it. Both are reached only through the tray's opening.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: cluttered_hall

ground: {min: [0, 0], max: [12, 8], z: 0, thickness: 0.1}

boxes:
  - {name: crate_1, size: [1.2, 1.2, 1.0], pose: {x: 3.0, y: 2.0, z: 0.5}}
  - {name: crate_2, size: [1.2, 1.2, 1.0], pose: {x: 3.0, y: 3.9, z: 0.5}}         # 0.7 m slot to crate_1
  - {name: crate_3, size: [1.0, 1.8, 1.2], pose: {x: 4.6, y: 0.9, z: 0.6}}
  - {name: pallet, size: [1.2, 1.0, 0.15], pose: {x: 2.0, y: 6.0, z: 0.075}}
  - {name: cable_tray, size: [0.5, 6.5, 0.15], pose: {x: 6.0, y: 3.25, z: 1.625}}   # y 0 .. 6.5
  - {name: tray_post_south, size: [0.1, 0.1, 1.55], pose: {x: 6.0, y: 0.2, z: 0.775}}
  - {name: tray_post_mid, size: [0.1, 0.1, 1.55], pose: {x: 6.0, y: 3.2, z: 0.775}}
  - {name: tray_post_north, size: [0.1, 0.1, 1.55], pose: {x: 6.0, y: 6.3, z: 0.775}}
  # the nook: three crates round a 1.6 x 1.6 m space at x 9.2..10.8, y 1.0..2.6, open to the west by 1.1 m
  - {name: nook_south, size: [2.6, 0.8, 1.2], pose: {x: 10.0, y: 0.6, z: 0.6}}
  - {name: nook_east, size: [0.8, 2.4, 1.2], pose: {x: 11.2, y: 2.2, z: 0.6}}
  - {name: nook_north, size: [2.6, 0.8, 1.2], pose: {x: 10.0, y: 3.0, z: 0.6}}
  - {name: nook_west_stub, size: [0.5, 0.5, 1.2], pose: {x: 8.95, y: 1.25, z: 0.6}}

obstacles:
  - {name: drum_1, shape: cylinder, radius: 0.3, length: 0.9, pose: {x: 7.8, y: 5.0, z: 0.45}}
  - {name: drum_2, shape: cylinder, radius: 0.3, length: 0.9, pose: {x: 8.5, y: 5.2, z: 0.45}}
  - {name: drum_3, shape: cylinder, radius: 0.3, length: 0.9, pose: {x: 8.1, y: 6.3, z: 0.45}}
  - {name: pipe, shape: cylinder, radius: 0.1, length: 3.0, pose: {x: 9.5, y: 7.2, z: 0.1, roll: 1.5707963267948966, yaw: 1.5707963267948966}}

goals:
  - {name: far_goal, pose: {x: 10.5, y: 5.5, z: 0, yaw: 0}}
  - {name: nook_goal, pose: {x: 10.0, y: 1.8, z: 0, yaw: 3.141592653589793}}

start: {min: [0.5, 0.5], max: [2.2, 7.5], z: 0}
