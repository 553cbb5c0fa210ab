# Beyond the paper's protocol: GRF on 30 groups x 10 robots for up to 60 000 steps (three times
# the paper's limit), seeds 1-20: does it reach 30 clusters given time? The first 20 000 steps
# are exactly those of fig3-segregation.
#   build/experiments/grf-experiment experiments/fig3-longer-30x10.yaml --out experiments/results/fig3-longer-30x10
name: fig3-longer-30x10
runs: 20
first_seed: 1
stop_at_groups: true
metrics_every: 100
methods: [grf]
configurations:
  - {name: 30x10, scenario: ../deploy/scenarios/segregation-30x10.yaml, set: [steps=60000]}
