# A small demonstration run, not a paper configuration: 3 groups x 6 robots in a 2 x 2 m
# arena (ten times the paper's density, so groups meet quickly), 3 000 steps (60 s of
# simulated time at dt = 0.02 s). It should segregate visibly within about a minute on two
# cores. The values are a starting point; tune them after measuring.
name: default
seed: 1
steps: 3000
controller: grf
arena:
  half_width: 1.0          # [-1, 1]^2 m
groups:
  count: 3
  size: 6
model:
  profile: reference
  sensing_range: 0.5
noise:
  level: 0.0
init:
  spread: 0.9
run:
  mode: lockstep
  transport: star
