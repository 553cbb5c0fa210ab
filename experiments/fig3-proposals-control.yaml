# Issue 13, point 8, the control of fig3-proposals.yaml: the same two draws of GRF's proposals
# (`grf`, the keyed normal batches; `grf-published`, the published code's clock-seeded
# minstd_rand0 pairs emulated) on 5 groups of 30 (150 robots as in 15 x 10, few groups), where
# neither the published code nor this project had a difference to explain.
#   build/experiments/grf-experiment experiments/fig3-proposals-control.yaml --out experiments/results/fig3-proposals-control
name: fig3-proposals-control
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 20
methods:
  - grf
  - {name: grf-published, controller: grf, set: [sampler.proposal=published]}
configurations:
  - {name: 5x30, scenario: ../deploy/scenarios/segregation-5x30.yaml}
