# Issue 13, point 8: the published draws' emulation on seeds 101-400 of 15 x 10, so that it
# has 400 seeds beside fig3-proposals-400.yaml's grf and grf-sigma-0.3 (seeds 1-100 are
# fig3-proposals.yaml's grf-published runs). The same seed gives every method the same
# initial state, so proposal_study.py also compares methods seed by seed (paired).
#   build/experiments/grf-experiment experiments/fig3-proposals-published-400.yaml --out experiments/results/fig3-proposals-published-400
#   experiments/analysis/proposal_study.py experiments/results/fig3-proposals experiments/results/fig3-proposals-published-400 experiments/results/fig3-proposals-400
name: fig3-proposals-published-400
runs: 300
first_seed: 101
stop_at_groups: true
metrics_every: 20
methods:
  - {name: grf-published, controller: grf, set: [sampler.proposal=published]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
