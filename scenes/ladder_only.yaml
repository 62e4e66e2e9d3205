# A small test scene for the ladder representation (docs/ladder.md): a vertical
# ladder of 7 rungs (0.30 m apart, 0.50 m wide) up to a deck whose top is level
# with the top rung (2.10 m). The deck's edge stands 0.20 m behind the rung
# plane (the clearance a foot needs behind the rungs: Atlas's sole is 0.263 m
# long), so the ladder stands free of it; nothing else is near.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: ladder_only

ground: {min: [0, 0], max: [6, 4], z: 0, thickness: 0.1}

platforms:
  - name: deck                         # x 3.2..5.2, y 0.5..3.5, top 2.10 m
    size: [2.0, 3.0]
    thickness: 0.2
    pose: {x: 4.2, y: 2.0, z: 2.1}

ladders:
  - name: ladder_v                     # climbs +x at x = 3.0, rungs at 0.30 .. 2.10 m
    rungs: 7
    spacing: 0.3
    rung_radius: 0.02
    width: 0.5
    incline: 0
    pose: {x: 3.0, y: 2.0, yaw: 0}
    rails: {width: 0.05, depth: 0.06, extension: 1.0}

goals:
  - {name: deck_goal, pose: {x: 4.2, y: 2.0, z: 2.1, yaw: 0}}

start: {min: [0.5, 1.0], max: [2.5, 3.0], z: 0}
