# Issue 13, point 8: wider proposals than the study's, on the first 40 seeds of 15 x 10. The
# textbook rule for random-walk Metropolis (an acceptance rate of about 0.44 in one dimension,
# 0.35 in two) would ask for a wider step than sigma 0.2, whose chains accept about 75 % of
# proposals here; sigma 0.4 and 0.5 accept about 52 % and 44 %. This batch tests whether that
# rule speeds up segregation.
#   build/experiments/grf-experiment experiments/fig3-proposals-wide.yaml --out experiments/results/fig3-proposals-wide
name: fig3-proposals-wide
runs: 40
first_seed: 1
stop_at_groups: true
metrics_every: 20
methods:
  - {name: grf-sigma-0.4, controller: grf, set: [sampler.sigma=0.4]}
  - {name: grf-sigma-0.5, controller: grf, set: [sampler.sigma=0.5]}
configurations:
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
