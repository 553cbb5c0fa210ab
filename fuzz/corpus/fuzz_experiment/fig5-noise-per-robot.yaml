# Beyond fig5-noise: the 6 % and 10 % levels again with noise.mode per_robot (one noisy copy of
# each robot per step that every observer shares, as the published code drew its noise) instead
# of per_observation (an independent draw for every observer). Same seeds, same initial states.
#   build/experiments/grf-experiment experiments/fig5-noise-per-robot.yaml --out experiments/results/fig5-noise-per-robot
name: fig5-noise-per-robot
runs: 100
first_seed: 1
stop_at_groups: false
metrics_every: 100
methods: [grf]
configurations:
  - {name: noise-6-per-robot, scenario: ../deploy/scenarios/flocking-5x30-noise6.yaml, set: [noise.mode=per_robot]}
  - {name: noise-10-per-robot, scenario: ../deploy/scenarios/flocking-5x30-noise10.yaml, set: [noise.mode=per_robot]}
