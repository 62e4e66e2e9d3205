# robots/atlas_v3_footsteps.yaml (the derived default) with max_step_up and max_step_down 0.26 m instead of
# 0.23 m, for the 0.25 m risers of scenes/stairs_thesis.yaml (thesis 3.6; docs/macro_actions.md, "The thesis's
# experiment"). Everything else is the default's.
name: atlas_v3_rise25
steps:                # [dx, dy, dtheta] of the left foot in the right (stance) foot's frame
  - [0.1, 0.34, 0]
  - [0.2, 0.34, 0]
  - [0.3, 0.34, 0]
  - [0.4, 0.34, 0]
  - [-0.1, 0.34, 0]
  - [0, 0.34, 0]
  - [0, 0.42, 0]
  - [0.1, 0.42, 0]
  - [0, 0.26, 0]
  - [0.1, 0.34, 0.39269908169872414]
  - [0, 0.38, 0.39269908169872414]
  - [0.2, 0.34, 0.39269908169872414]
limits:
  max_length: 0.41
  min_width: 0.26
  max_width: 0.5
  max_rotation: 0.45
  max_toe_in: 0.32
  max_step_up: 0.26
  max_step_down: 0.26
  foot_gap: 0.01
costs:
  step: 0.2
  up: 1
  down: 0.5
snap:
  window: 0.04
swing:
  height: 0.15
