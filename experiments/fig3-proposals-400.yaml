# Issue 13, point 8, with more seeds: the proposal study's reference and its best candidate on
# 15 x 10, 400 seeds each (fig3-proposals.yaml ran 100, where sigma 0.3's lead was within its
# interval): `grf` (the keyed normal batches, sigma 0.2) and `grf-sigma-0.3` (every offset 1.5
# times wider). Seeds 1-100 are fig3-proposals.yaml's runs again (the same bits). The published
# draws' emulation stays at fig3-proposals.yaml's 100 seeds: it costs about four times as much
# per robot-step (the polar method over minstd_rand0), too much for this session's machine.
#   build/experiments/grf-experiment experiments/fig3-proposals-400.yaml --out experiments/results/fig3-proposals-400
#   experiments/analysis/proposal_study.py experiments/results/fig3-proposals-400
name: fig3-proposals-400
runs: 400
first_seed: 1
stop_at_groups: true
metrics_every: 20
methods:
  - grf
  - {name: grf-sigma-0.3, controller: grf, set: [sampler.sigma=0.3]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
