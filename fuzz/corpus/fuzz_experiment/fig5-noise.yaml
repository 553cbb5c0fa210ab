# The paper's Fig. 5: flocking under sensing noise, 5 groups x 30 robots, noise 0 / 2 / 6 / 10 %
# on relative position and velocity, 100 runs of 20 000 steps each (no early stop: the curves
# of clusters, cohesion and velocity error run the whole length).
#   build/experiments/grf-experiment experiments/fig5-noise.yaml --out experiments/results/fig5-noise
name: fig5-noise
runs: 100
first_seed: 1
stop_at_groups: false
metrics_every: 100
methods: [grf]
configurations:
  - {name: noise-0, scenario: ../deploy/scenarios/flocking-5x30-noise0.yaml}
  - {name: noise-2, scenario: ../deploy/scenarios/flocking-5x30-noise2.yaml}
  - {name: noise-6, scenario: ../deploy/scenarios/flocking-5x30-noise6.yaml}
  - {name: noise-10, scenario: ../deploy/scenarios/flocking-5x30-noise10.yaml}
