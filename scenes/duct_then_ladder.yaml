# Two portals in sequence (issue 16, point 3): the start hall (west, x 0..4) is closed by a wall 2.5 m high,
# crossed only by a low passage with a 0.8 m ceiling (crawling); beyond it (east, x 4.15..10) a vertical
# ladder of 7 rungs climbs to a deck 2.10 m up, where the goal is. Every route to the goal crawls, stands,
# walks to the ladder, climbs it and steps off onto the deck. Goal 'hall_goal' (east, on the ground) needs
# the passage only.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: duct_then_ladder

ground: {min: [0, 0], max: [10, 5], z: 0, thickness: 0.1}

low_passages:
  - name: duct                         # free space x 3.5..4.5, y 2.0..3.0, z 0..0.8
    length: 1.0
    width: 1.0
    clearance: 0.8
    ceiling_thickness: 0.2
    wall_thickness: 0.2
    pose: {x: 4.0, y: 2.5, yaw: 0}

platforms:
  - name: deck                         # x 7.7..9.7, y 1.0..4.0, top 2.10 m
    size: [2.0, 3.0]
    thickness: 0.2
    pose: {x: 8.7, y: 2.5, z: 2.1}

ladders:
  - name: ladder_east                  # climbs +x at x = 7.5, rungs at 0.30 .. 2.10 m
    rungs: 7
    spacing: 0.3
    rung_radius: 0.02
    width: 0.5
    incline: 0
    pose: {x: 7.5, y: 2.5, yaw: 0}
    rails: {width: 0.05, depth: 0.06, extension: 1.0}

boxes:
  # the dividing wall (x 3.85..4.15), on both sides of the passage and above it
  - {name: wall_south, size: [0.3, 1.8, 2.5], pose: {x: 4.0, y: 0.9, z: 1.25}}
  - {name: wall_north, size: [0.3, 1.8, 2.5], pose: {x: 4.0, y: 4.1, z: 1.25}}
  - {name: lintel, size: [0.3, 1.4, 1.5], pose: {x: 4.0, y: 2.5, z: 1.75}}

goals:
  - {name: deck_goal, pose: {x: 8.7, y: 2.5, z: 2.1, yaw: 0}}
  - {name: hall_goal, pose: {x: 6.0, y: 2.5, z: 0, yaw: 0}}

start: {min: [0.5, 0.5], max: [3.0, 4.5], z: 0}
