# Turned and rotated stairs with a landing (issue 16's scene classes): two flights of 6 treads (rise 0.16,
# run 0.28, 1.4 m wide) joined by a 1.6 x 1.5 m landing at 1.12 m, the second flight turned 90 degrees
# left of the first; it climbs onto a 3 x 2.5 m deck at 2.24 m. The whole assembly is turned 0.35 rad
# (20 degrees) off the hall's axes, so no flight, tread or edge is axis-aligned. Every route to
# 'deck_goal' climbs flight_1, turns on the landing and climbs flight_2; 'landing_goal' stands on the
# landing facing up flight_2. Poses to 4 decimals: a flight joins a landing whose edge is within 0.1 mm of its
# end (SupportSurfaces::kJoinTolerance).
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: turned_stairs

ground: {min: [-2.5, 0], max: [9, 11.5], z: 0, thickness: 0.1}

staircases:
  - name: flight_1                     # climbs along yaw 0.35 onto the landing
    steps: 6
    rise: 0.16
    run: 0.28
    width: 1.4
    pose: {x: 1.7233, y: 2.9931, z: 0, yaw: 0.35}
    handrails: right
  - name: flight_2                     # climbs along yaw 1.92 (90 degrees left) from the landing onto the deck
    steps: 6
    rise: 0.16
    run: 0.28
    width: 1.4
    pose: {x: 3.7957, y: 4.548, z: 1.12, yaw: 1.9208}
    handrails: right

platforms:
  - name: landing
    size: [1.6, 1.5]
    thickness: 0.2
    pose: {x: 4.0529, y: 3.8435, z: 1.12, yaw: 0.35}
    legs: {size: 0.1}
  - name: deck
    size: [3.0, 2.5]
    thickness: 0.2
    pose: {x: 2.791, y: 7.3004, z: 2.24, yaw: 0.35}
    legs: {size: 0.15}

goals:
  - {name: deck_goal, pose: {x: 2.6882, y: 7.5822, z: 2.24, yaw: 1.9208}}
  - {name: landing_goal, pose: {x: 3.865, y: 3.7749, z: 1.12, yaw: 1.9208}}

start: {min: [4.5, 0.5], max: [8.5, 2.5], z: 0}
