# The thesis experiment of chapter 3 (section 3.6): one flight of stairs, rise 0.25 m, run 0.30 m (8 treads,
# onto a landing 2.25 m up). Not in the macro-action data set (rises 0.10-0.20 m). Format: docs/scenes.md.
version: 1
name: stairs_thesis
ground: {min: [0, 0], max: [12, 5], z: 0, thickness: 0.1}
staircases:
  - {name: flight, steps: 8, rise: 0.250, run: 0.300, width: 1.2, pose: {x: 4.000, y: 2.5, yaw: 0}, handrails: both}
platforms:
  - {name: landing, size: [3, 3], thickness: 0.2, pose: {x: 7.9000, y: 2.5, z: 2.2500}, legs: {size: 0.2}}
goals:
  - {name: upstairs, pose: {x: 8.2000, y: 2.5, z: 2.2500, yaw: 0}}
start: {min: [0.5, 0.5], max: [3.2, 4.5], z: 0}
