# A small test scene for the crawl representation (docs/crawl.md): a hall of
# 8 x 5 m cut in two by a wall 2 m high from one edge of the floor to the
# other; the only way from the start (west) to the goal (east) is crawl_gap, a
# low passage through the wall with a 0.80 m ceiling, 1.0 m wide and 1.0 m
# long, which only a crawling robot fits through (a standing Atlas is 1.8 m tall).
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: crawl_only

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

goals:
  - {name: east, pose: {x: 6.5, y: 2.5, z: 0, yaw: 0}}

start: {min: [0.5, 0.5], max: [3.0, 4.5], z: 0}
