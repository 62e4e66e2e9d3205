# Heading in tight spaces (issue 16, point 5): an L-shaped aisle 1.3 m wide between 2 m walls, entered from the
# open hall through a 1.2 m door, runs east and turns north. Goals inside the aisle face along it (east_leg,
# facing east: walking in forwards) or against it (east_leg_back, facing west: the robot turns round in the
# aisle, or walks in backwards). Why not the 1.0 m aisle and 0.9 m door of the issue: the footstep planner's
# body box (0.83 m across Atlas's arms, swaying 0.13 m towards the stance foot on flat ground,
# docs/footsteps.md) needs 1.09 m to walk forwards, so a 1.0 m aisle is walked sideways only and a 0.9 m door
# (less than the box's 0.91 m depth) not at all.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: aisle_door

ground: {min: [0, 0], max: [12, 8], z: 0, thickness: 0.1}

boxes:
  # The aisle's east leg: y 1.0..2.3, x 3.0..9.3; its north leg: x 8.0..9.3, y 2.3..7.0.
  - {name: wall_south, size: [6.5, 0.2, 2.0], pose: {x: 6.25, y: 0.9, z: 1.0}}
  - {name: wall_north_a, size: [5.0, 0.2, 2.0], pose: {x: 5.5, y: 2.4, z: 1.0}}
  - {name: wall_east, size: [0.2, 6.4, 2.0], pose: {x: 9.4, y: 4.0, z: 1.0}}
  - {name: wall_west_north, size: [0.2, 4.6, 2.0], pose: {x: 7.9, y: 4.8, z: 1.0}}
  # The door: the aisle's west end is closed but for 1.2 m (y 1.05..2.25).
  - {name: door_post_s, size: [0.2, 0.05, 2.0], pose: {x: 2.9, y: 1.025, z: 1.0}}
  - {name: door_post_n, size: [0.2, 0.05, 2.0], pose: {x: 2.9, y: 2.275, z: 1.0}}

goals:
  - {name: east_leg, pose: {x: 6.5, y: 1.65, z: 0, yaw: 0}}
  - {name: east_leg_back, pose: {x: 6.5, y: 1.65, z: 0, yaw: 3.141592653589793}}
  - {name: north_leg, pose: {x: 8.65, y: 5.5, z: 0, yaw: 1.5707963267948966}}

start: {min: [0.5, 3.0], max: [2.5, 7.5], z: 0}
