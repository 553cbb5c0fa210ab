# Issue 13, point 8: why the published code reaches 15 groups sooner. The same GRF (energy,
# chain, accept draws) with its proposals' offsets drawn two ways: `grf`, the run's keyed
# normal batches (independent offsets), and `grf-published`, an emulation of the published
# code's draws (two clock-seeded minstd_rand0 engines per chain a few tens of ns apart, a
# fresh std::normal_distribution per offset: common/core/include/grf/published_draws.hpp).
# 15 x 10 is the question (5 x 30, the control, is fig3-proposals-control.yaml). Beyond the
# paper, with the same energy and chain: the proposal's covariance tuned wider, every offset's
# sigma 0.25 or 0.3 instead of 0.2. (Two earlier candidates, a mixture with one proposal in ten
# 2.5 times wider and sigma 0.15, are in the report; add them back to rerun them:
#   - {name: grf-mixture, controller: grf, set: [sampler.proposal=mixture, sampler.wide_sigma=0.5, sampler.wide_every=10]}
#   - {name: grf-sigma-0.15, controller: grf, set: [sampler.sigma=0.15]})
#   build/experiments/grf-experiment experiments/fig3-proposals.yaml --out experiments/results/fig3-proposals
#   experiments/analysis/proposal_study.py experiments/results/fig3-proposals experiments/results/fig3-proposals-control
name: fig3-proposals
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 20
methods:
  - grf
  - {name: grf-published, controller: grf, set: [sampler.proposal=published]}
  - {name: grf-sigma-0.25, controller: grf, set: [sampler.sigma=0.25]}
  - {name: grf-sigma-0.3, controller: grf, set: [sampler.sigma=0.3]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
