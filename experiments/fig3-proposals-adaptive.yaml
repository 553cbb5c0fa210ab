# Issue 13, point 8, beyond the paper: an adaptive step. Each robot's proposal sigma starts at
# 0.2 and after every step is scaled by exp(0.05 (accepted share - 0.6)), within [0.1, 0.45]
# (sampler.proposal: adaptive; 0.6 is about the share sigma 0.3 accepts overall, so the scale
# follows each robot's landscape instead of being one number); grf-adaptive-0.7 aims at 0.7
# (about sigma 0.25's share). The same seeds as
# fig3-proposals.yaml (15 x 10) and fig3-proposals-control.yaml (5 x 30), whose grf,
# grf-published and grf-sigma-0.3 runs it is compared with:
#   build/experiments/grf-experiment experiments/fig3-proposals-adaptive.yaml --out experiments/results/fig3-proposals-adaptive
#   experiments/analysis/proposal_study.py experiments/results/fig3-proposals experiments/results/fig3-proposals-control experiments/results/fig3-proposals-adaptive
name: fig3-proposals-adaptive
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 20
methods:
  - {name: grf-adaptive, controller: grf, set: [sampler.proposal=adaptive]}
  - {name: grf-adaptive-0.7, controller: grf, set: [sampler.proposal=adaptive, sampler.adaptive_target=0.7]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
  - {name: 5x30, scenario: ../deploy/scenarios/segregation-5x30.yaml}
