# A small two-level test scene for the multi-representation planner
# (representations/multirep): a platform 1.40 m up at the east end of a
# 5 x 3 m ground, reached by two routes side by side: a short flight of 6
# deep treads (rise 0.20 m, run 0.40 m, so a coarse footstep lattice of 0.05 m
# fits two or three sole positions on each tread) and a ladder of 5 rungs
# whose top rung is level with the platform. Small enough for an exhaustive
# (w = 1) search over both routes on a coarse lattice with a reduced footstep
# set: tests/multirep/test_multirep_routes.cpp.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: two_routes

ground: {min: [0, 0], max: [5, 3], z: 0, thickness: 0.1}

staircases:
  - name: short_flight                 # climbs +x, treads x 1.1..3.5, y 0.2..1.4, onto the platform's west edge
    steps: 6
    rise: 0.2
    run: 0.4
    width: 1.2
    pose: {x: 1.1, y: 0.8, yaw: 0}

platforms:
  - name: upper                        # x 3.5..5.0, y 0..3, top 1.40 m
    size: [1.5, 3.0]
    thickness: 0.2
    pose: {x: 4.25, y: 1.5, z: 1.4}

ladders:
  - name: short_ladder                 # climbs +x at x = 3.3 (0.2 m in front of the platform's edge), rungs at 0.20 .. 1.40 m
    rungs: 5
    spacing: 0.3
    first_rung: 0.2
    rung_radius: 0.02
    width: 0.5
    incline: 0
    pose: {x: 3.3, y: 2.3, yaw: 0}
    rails: {width: 0.05, depth: 0.06, extension: 1.0}

goals:
  - {name: platform, pose: {x: 4.3, y: 1.6, z: 1.4, yaw: 0}}

start: {min: [0.3, 0.4], max: [0.8, 2.6], z: 0}   # west of the flight's foot (x 1.1)
