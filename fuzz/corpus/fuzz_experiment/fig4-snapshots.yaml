# The paper's Fig. 4: 5 groups x 100 robots at steps 0, 50, 200, 500, 1000 and 3500 (one run).
#   build/experiments/grf-experiment experiments/fig4-snapshots.yaml --out experiments/results/fig4-snapshots
name: fig4-snapshots
runs: 1
first_seed: 1
stop_at_groups: false
metrics_every: 10
snapshot_steps: [0, 50, 200, 500, 1000, 3500]
methods: [grf]
configurations:
  - {name: 5x100, scenario: ../deploy/scenarios/snapshot-5x100.yaml}
