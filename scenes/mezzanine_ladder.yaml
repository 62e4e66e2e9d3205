# A ladder standing on a mezzanine and facing away from the way up (issue 16's scene classes): stairs (7 treads,
# rise 0.15, run 0.28) climb +x onto a 4 x 4 m mezzanine at 1.20 m; on it, a vertical ladder of 7 rungs
# faces west (yaw pi: the climber stands east of it, facing -x) and leads onto a roof deck at 3.30 m that
# spans the mezzanine's west half. The deck leaves 1.90 m under it, less than Atlas's 1.92 m: from the top of
# the stairs the robot walks round the deck's north end to the ladder's east side, turns to face west and
# climbs. 'roof_goal' is on the deck, 'mezzanine_goal' behind the ladder on the mezzanine.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: mezzanine_ladder

ground: {min: [0, 0], max: [10, 6], z: 0, thickness: 0.1}

staircases:
  - name: stairs                       # climbs +x onto the mezzanine's west edge (x = 4)
    steps: 7
    rise: 0.15
    run: 0.28
    width: 1.2
    pose: {x: 2.04, y: 4.2, yaw: 0}
    handrails: both

platforms:
  - name: mezzanine                    # x 4..8, y 1..5, top 1.20 m
    size: [4.0, 4.0]
    thickness: 0.2
    pose: {x: 6.0, y: 3.0, z: 1.2}
    legs: {size: 0.2}
  - name: roof_deck                    # x 4.3..6.3, y 1.0..3.5, top 3.30 m
    size: [2.0, 2.5]
    thickness: 0.2
    pose: {x: 5.3, y: 2.25, z: 3.3}
    legs: {size: 0.15, base: 1.2}

ladders:
  - name: roof_ladder                  # on the mezzanine at x = 6.5, climber facing -x; rungs 1.50 .. 3.30 m
    rungs: 7
    spacing: 0.3
    rung_radius: 0.02
    width: 0.5
    incline: 0
    pose: {x: 6.5, y: 2.25, z: 1.2, yaw: 3.141592653589793}
    rails: {width: 0.05, depth: 0.06, extension: 1.0}

goals:
  - {name: roof_goal, pose: {x: 5.0, y: 2.25, z: 3.3, yaw: 3.141592653589793}}
  - {name: mezzanine_goal, pose: {x: 7.4, y: 1.8, z: 1.2, yaw: 0}}

start: {min: [0.5, 0.5], max: [3.0, 5.5], z: 0}
