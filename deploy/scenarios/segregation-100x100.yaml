# 10 000 robots: 100 groups x 100 in an arena scaled to keep the density of the paper's
# segregation runs (150 robots in 10 x 10 m: 82 x 82 m holds 10 000 at about the same
# 1.5 robots per square metre). Not a paper experiment: the scale test of issue 13.
#   grf-sim deploy/scenarios/segregation-100x100.yaml --steps 200 --threads 2 --metrics-stride 10
name: segregation-100x100
seed: 1
steps: 20000
controller: grf
arena:
  half_width: 41.0         # [-41, 41]^2 m
groups:
  count: 100
  size: 100
model:
  profile: reference
  sensing_range: 0.5
noise:
  level: 0.0
