# Beyond the paper's protocol: Inacio et al.'s PSO + ORCA at GRF's sensing range. Fig. 3 runs it
# as the published launch file does, sensing 1.5 m, three times GRF's 0.5 m; this batch runs all
# five configurations at 0.5 m, the same seeds and initial states, to see how much of its result
# is the range.
#   build/experiments/grf-experiment experiments/fig3-pso-range.yaml --out experiments/results/fig3-pso-range
name: fig3-pso-range
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 100
methods:
  - {name: pso-orca-0.5m, controller: pso-orca, set: [world.walls=open, model.sensing_range=0.5]}
configurations:
  - {name: 5x10, scenario: ../deploy/scenarios/segregation-5x10.yaml}
  - {name: 5x30, scenario: ../deploy/scenarios/segregation-5x30.yaml}
  - {name: 5x60, scenario: ../deploy/scenarios/segregation-5x60.yaml}
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
  - {name: 30x10, scenario: ../deploy/scenarios/segregation-30x10.yaml}
