# Issue 13, point 8, a confirmation on fresh seeds. fig3-proposals-400 and
# fig3-proposals-published-400 (seeds 1-400) found sigma 0.3 faster than the independent draws
# (Mann-Whitney p = 0.023) and than the published draws in share (McNemar p = 0.026) but not in
# steps (p = 0.096). Stated before this batch ran (2026-12-25, 14:00 UTC): on seeds 401-700,
# which no earlier batch used, the three are compared by the same tests, two-sided at 0.05, and
# these seeds are reported on their own first; seeds 1-700 pooled second.
#   build/experiments/grf-experiment experiments/fig3-proposals-confirm.yaml --out experiments/results/fig3-proposals-confirm
#   experiments/analysis/proposal_study.py experiments/results/fig3-proposals-confirm
name: fig3-proposals-confirm
runs: 300
first_seed: 401
stop_at_groups: true
metrics_every: 20
methods:
  - grf
  - {name: grf-published, controller: grf, set: [sampler.proposal=published]}
  - {name: grf-sigma-0.3, controller: grf, set: [sampler.sigma=0.3]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
