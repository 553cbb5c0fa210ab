# Issue 13, point 8: why the published code reaches 15 groups sooner. The same GRF (energy,
# chain, accept draws) with its proposals' offsets drawn two ways: `grf`, the run's keyed
# normal batches (independent offsets), and `grf-published`, an emulation of the published
# code's draws (two clock-seeded minstd_rand0 engines per chain a few tens of ns apart, a
# fresh std::normal_distribution per offset: common/core/include/grf/published_draws.hpp).
# 15 x 10 is the question; 5 x 30 the control (150 robots as well, few groups). Beyond the
# paper, `grf-mixture`: the same energy and chain, one proposal in ten drawn 2.5 times wider
# (sampler.proposal: mixture; the other nine as `grf`'s).
#   build/experiments/grf-experiment experiments/fig3-proposals.yaml --out experiments/results/fig3-proposals
name: fig3-proposals
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 20
methods:
  - grf
  - {name: grf-published, controller: grf, set: [sampler.proposal=published]}
  - {name: grf-mixture, controller: grf, set: [sampler.proposal=mixture, sampler.wide_sigma=0.5, sampler.wide_every=10]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
  - {name: 5x30, scenario: ../deploy/scenarios/segregation-5x30.yaml}
