# A small demonstration of the minimal baseline, Mitrano et al.'s ternary-sensor controller as
# published (baselines.md section 1), not a paper configuration: 3 groups x 6 robots in a
# 3 x 3 m arena, 3 000 steps (60 s of simulated time at dt = 0.02 s). Each robot senses only
# whether the nearest robot in a 15-degree cone ahead is of its group, of another or absent,
# at any distance, and drives one of three fixed arcs. The published arena keeps centres
# 2r = 0.14 m inside the walls and pushes overlapping robots out, robot by robot.
name: minimal-demo
seed: 1
steps: 3000
controller: minimal
arena:
  half_width: 1.5          # [-1.5, 1.5]^2 m
groups:
  count: 3
  size: 6
world:
  walls: solid
  wall_margin: 0.14        # 2 x the body radius 0.07 m
  contact: push-out
  contact_distance: 0.14
minimal:
  initial_heading: zero    # the code's (uninitialised) heading; velocity: atan2 of the initial velocity
  range: unlimited         # the code; sensing: only robots within model.sensing_range
  wrap: false              # the code's unwrapped bearing; true: wrapped to [-pi, pi)
noise:
  level: 0.0
init:
  spread: 0.9
run:
  mode: lockstep
  transport: star
