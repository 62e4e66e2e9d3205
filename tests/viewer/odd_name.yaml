# tests/viewer: the stairs scene under a name a page must escape (the 3D viewer's browser test, viewer.scene_odd_name):
# the HTML and script specials, both quotes and a non-ASCII letter. Otherwise scenes/stairs.yaml.
# A staircase onto a platform, for footstep planning (thesis Fig. 2.11): the
# robot starts on the ground (start region, west) and its goal is on the
# platform (east), 1.35 m up, reached only by the flight of 8 steps.
# Units: metres and radians. Format: docs/scenes.md.
version: 1
name: "odd </script><!-- & \"quoted\" 'x' \u00fc"

ground: {min: [0, 0], max: [10, 5], z: 0, thickness: 0.1}

staircases:
  - name: flight                       # climbs +x onto the platform's west edge
    steps: 8
    rise: 0.15
    run: 0.28
    width: 1.2
    pose: {x: 4.0, y: 2.5, yaw: 0}
    handrails: both

platforms:
  - name: landing                      # x 6.24..9.24, y 1..4
    size: [3, 3]
    thickness: 0.2
    pose: {x: 7.74, y: 2.5, z: 1.35}
    legs: {size: 0.2}

boxes:
  - {name: crate, size: [0.8, 0.8, 0.8], pose: {x: 2.0, y: 1.2, z: 0.4}}

goals:
  - {name: upstairs, pose: {x: 8.0, y: 2.5, z: 1.35, yaw: 0}}
  - {name: floor, pose: {x: 1.0, y: 4.0, z: 0, yaw: 3.141592653589793}}

start: {min: [0.5, 0.5], max: [3.2, 4.5], z: 0}
