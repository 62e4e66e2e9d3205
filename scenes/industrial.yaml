# The default humanoid scene, in the spirit of thesis Fig. 2.1 and 2.9: an
# industrial hall of 20 x 14 m for an Atlas-sized robot (1.8 m tall, feet
# about 0.25 x 0.13 m).
#
#  - platform_a (top 2.40 m, north-east) is reached from the ground by
#    stairs_a (14 treads, rise 0.16, run 0.28: the 15th rise is the platform)
#    and by ladder_a (8 rungs 0.30 apart, the top one level with the platform,
#    leaning 0.2 rad). goal1 is on it.
#  - platform_b (top 2.88 m, north-west) is reached only by stairs_b
#    (15 treads, rise 0.18, run 0.27). goal2 is on it.
#  - Both staircases are 1.4 m wide (1.3 m between the handrails): Atlas
#    is 0.77 m across its shoulders and sways 0.13 m towards each foot to
#    stand on it at its 0.34 m stance; between the handrails of a 1.0 m
#    flight its forearm hits the rail whenever the feet are wider than
#    0.18 m (measured with footstep::lift_single_support), and at 0.18 m its
#    thighs touch (docs/footsteps.md).
#  - The pump room (south-west, walls 2.5 m high) is entered only through
#    crawl_duct, a low passage with a 0.80 m ceiling: only crawling passes.
#  - Clutter: crates (one stacked), a pallet, a cabinet, drums, pumps, a pipe
#    lying on the floor and a tank under platform_a.
# Random starts are drawn from the start region on the ground.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: industrial

ground: {min: [0, 0], max: [20, 14], z: 0, thickness: 0.1}

platforms:
  - name: platform_a
    size: [6, 4]                       # x 12..18, y 8.5..12.5
    thickness: 0.2
    pose: {x: 15, y: 10.5, z: 2.4}     # centre of the top face
    legs: {size: 0.2}
  - name: platform_b
    size: [5, 3.5]                     # x 1.5..6.5, y 9.25..12.75
    thickness: 0.2
    pose: {x: 4, y: 11, z: 2.88}
    legs: {size: 0.2}

staircases:
  - name: stairs_a                     # climbs +y onto platform_a's south edge
    steps: 14
    rise: 0.16
    run: 0.28
    width: 1.4
    pose: {x: 13, y: 4.58, yaw: 1.5707963267948966}
    handrails: both
  - name: stairs_b                     # climbs -x onto platform_b's east edge
    steps: 15
    rise: 0.18
    run: 0.27
    width: 1.4
    pose: {x: 10.55, y: 10, yaw: 3.141592653589793}
    handrails: both

ladders:
  - name: ladder_a                     # leans on platform_a's south edge
    rungs: 8
    spacing: 0.3
    rung_radius: 0.02
    width: 0.6
    incline: 0.2
    pose: {x: 16.5, y: 7.94, yaw: 1.5707963267948966}
    rails: {width: 0.05, depth: 0.06, extension: 1.0}

handrails:
  # platform_a, posts 2.5 cm in from the edges; gaps for stairs_a and ladder_a
  - {name: rail_a_north, from: [12.025, 12.475, 2.4], to: [17.975, 12.475, 2.4]}
  - {name: rail_a_east, from: [17.975, 8.525, 2.4], to: [17.975, 12.4, 2.4]}
  - {name: rail_a_west, from: [12.025, 8.525, 2.4], to: [12.025, 12.4, 2.4]}
  - {name: rail_a_south_1, from: [13.75, 8.525, 2.4], to: [16.0, 8.525, 2.4]}
  - {name: rail_a_south_2, from: [17.0, 8.525, 2.4], to: [17.9, 8.525, 2.4]}
  # platform_b; a gap for stairs_b on the east edge
  - {name: rail_b_north, from: [1.525, 12.725, 2.88], to: [6.475, 12.725, 2.88]}
  - {name: rail_b_west, from: [1.525, 9.275, 2.88], to: [1.525, 12.65, 2.88]}
  - {name: rail_b_south, from: [1.6, 9.275, 2.88], to: [6.475, 9.275, 2.88]}
  - {name: rail_b_east, from: [6.475, 10.75, 2.88], to: [6.475, 12.65, 2.88]}

low_passages:
  - name: crawl_duct                   # through the pump room's north wall
    length: 1.2
    width: 1.0
    clearance: 0.8
    ceiling_thickness: 0.2
    wall_thickness: 0.2
    pose: {x: 3.5, y: 4.5, yaw: 1.5707963267948966}

boxes:
  # pump room walls (2.5 m high, 0.3 m thick) around x 0..7, y 0..4.35
  - {name: room_wall_north_1, size: [2.8, 0.3, 2.5], pose: {x: 1.4, y: 4.5, z: 1.25}}
  - {name: room_wall_north_2, size: [2.8, 0.3, 2.5], pose: {x: 5.6, y: 4.5, z: 1.25}}
  - {name: room_lintel, size: [1.4, 0.3, 1.5], pose: {x: 3.5, y: 4.5, z: 1.75}}
  - {name: room_wall_east, size: [0.3, 4.65, 2.5], pose: {x: 7.15, y: 2.325, z: 1.25}}
  # clutter in the hall
  - {name: crate_1, size: [1.0, 1.0, 0.8], pose: {x: 9.0, y: 2.0, z: 0.4, yaw: 0.3}}
  - {name: crate_2, size: [1.2, 0.8, 0.6], pose: {x: 11.0, y: 1.2, z: 0.3}}
  - {name: crate_3, size: [0.8, 0.8, 0.8], pose: {x: 11.0, y: 1.2, z: 1.0, yaw: 0.4}}
  - {name: pallet, size: [1.2, 1.0, 0.15], pose: {x: 15.5, y: 5.5, z: 0.075}}
  - {name: cabinet, size: [0.6, 1.5, 1.8], pose: {x: 19.6, y: 6.0, z: 0.9}}

obstacles:
  - {name: pump_1, shape: cylinder, radius: 0.4, length: 1.0, pose: {x: 1.5, y: 2.0, z: 0.5}}
  - {name: pump_2, shape: cylinder, radius: 0.35, length: 0.9, pose: {x: 5.0, y: 1.5, z: 0.45}}
  - {name: pipe, shape: cylinder, radius: 0.15, length: 2.5, pose: {x: 9.5, y: 6.75, z: 0.15, roll: 1.5707963267948966}}
  - {name: drum_1, shape: cylinder, radius: 0.3, length: 0.9, pose: {x: 17.5, y: 3.0, z: 0.45}}
  - {name: drum_2, shape: cylinder, radius: 0.3, length: 0.9, pose: {x: 18.2, y: 3.3, z: 0.45}}
  - {name: tank, shape: cylinder, radius: 0.6, length: 1.8, pose: {x: 15.0, y: 11.0, z: 0.9}}

goals:
  - {name: goal1, pose: {x: 15.5, y: 11.0, z: 2.4, yaw: 1.5707963267948966}}
  - {name: goal2, pose: {x: 3.0, y: 11.5, z: 2.88, yaw: 3.141592653589793}}

start: {min: [0.5, 0.5], max: [19.5, 7.5], z: 0}
