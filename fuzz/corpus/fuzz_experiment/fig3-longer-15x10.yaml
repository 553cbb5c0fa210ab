# Beyond the paper's protocol: GRF on 15 groups x 10 robots for up to 40 000 steps (twice the
# paper's limit). A run is the same run bit for bit whatever its length, so the first 20 000
# steps are exactly those of fig3-segregation; the question is whether the runs that had not
# reached 15 clusters by step 20 000 are trapped or only slower.
#   build/experiments/grf-experiment experiments/fig3-longer-15x10.yaml --out experiments/results/fig3-longer-15x10
name: fig3-longer-15x10
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 100
methods: [grf]
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml, set: [steps=40000]}
