# Overhead structure below head height (issue 16, point 1): a cable tray 1.20-1.35 m above the floor spans the
# hall from its south wall to 1 m short of its north wall. Atlas (1.92 m) cannot walk under it: every route
# goes round its north end. A walk field with a fixed 1.0 m of headroom led the search straight under the
# tray; the field's headroom now comes from the robot's body (docs/heuristics.md).
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: cable_tray

ground: {min: [0, 0], max: [10, 6], z: 0, thickness: 0.1}

boxes:
  - {name: cable_tray, size: [0.5, 5.0, 0.15], pose: {x: 5.0, y: 2.5, z: 1.275}}
  - {name: tray_post_south, size: [0.1, 0.1, 1.2], pose: {x: 5.0, y: 0.1, z: 0.6}}
  - {name: tray_post_mid, size: [0.1, 0.1, 1.2], pose: {x: 5.0, y: 2.5, z: 0.6}}

goals:
  - {name: east, pose: {x: 8.5, y: 2.5, z: 0, yaw: 0}}

start: {min: [0.5, 0.5], max: [2.0, 4.5], z: 0}
