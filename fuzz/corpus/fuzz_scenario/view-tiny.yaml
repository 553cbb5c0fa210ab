# The tiny run committed in tests/view/data/tiny-run (for the replay tests): 2 groups x 3 robots,
# 120 steps. Made with: grf-sim tests/view/data/tiny.yaml --out tests/view/data/tiny-run --trajectory
name: tiny
seed: 3
steps: 120
arena:
  half_width: 0.6
groups:
  count: 2
  size: 3
model:
  sensing_range: 0.5
init:
  spread: 0.8
