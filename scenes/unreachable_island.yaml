# A scene of the reachability analysis (docs/multirep.md, "Reachability"): crawl_only.yaml's wall with
# its low passage, and an island deck 2.0 m up that nothing leads to. Goal 'east' is reached by crawling
# through the passage; 'island_goal' by nothing: the plan ends as no_solution before any expansion.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: unreachable_island

ground: {min: [0, 0], max: [8, 5], z: 0, thickness: 0.1}

low_passages:
  - name: crawl_gap                    # free space x 3.5..4.5, y 2.0..3.0, z 0..0.8
    length: 1.0
    width: 1.0
    clearance: 0.8
    ceiling_thickness: 0.2
    wall_thickness: 0.2
    pose: {x: 4.0, y: 2.5, yaw: 0}

boxes:
  # the dividing wall (x 3.85..4.15), on both sides of the passage and above it
  - {name: wall_south, size: [0.3, 1.8, 2.0], pose: {x: 4.0, y: 0.9, z: 1.0}}
  - {name: wall_north, size: [0.3, 1.8, 2.0], pose: {x: 4.0, y: 4.1, z: 1.0}}
  - {name: lintel, size: [0.3, 1.4, 1.0], pose: {x: 4.0, y: 2.5, z: 1.5}}

platforms:
  # an island: a deck 2.0 m up with no stairs, ladder or passage to it (issue 16, point 4)
  - name: island
    size: [1.5, 1.0]
    thickness: 0.2
    pose: {x: 6.5, y: 4.0, z: 2.0}

goals:
  - {name: east, pose: {x: 6.5, y: 2.5, z: 0, yaw: 0}}
  - {name: island_goal, pose: {x: 6.5, y: 4.0, z: 2.0, yaw: 0}}

start: {min: [0.5, 0.5], max: [3.0, 4.5], z: 0}
