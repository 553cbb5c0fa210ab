# The paper's Fig. 3 (Rezeck et al., ICRA 2021): segregation with 50 to 300 robots,
# (a) 5 groups of 10 / 30 / 60 robots and (b) 5 / 15 / 30 groups of 10 robots, 100 runs of at
# most 20 000 steps per configuration and method; every method starts from the same initial
# state for a seed. A run stops when it reaches the number of groups (its minimum possible
# cluster count), which the table needs; curves carry a stopped run's last values forward.
#   build/experiments/grf-experiment experiments/fig3-segregation.yaml --out experiments/results/fig3-segregation
name: fig3-segregation
runs: 100
first_seed: 1
stop_at_groups: true
metrics_every: 100
# gradient: descent of the pair and obstacle potentials (the classic potential-field method);
# gradient-energy: descent of the whole GRF energy E(u) in velocity space (drive and consensus
# included). Both readings of "gradient descent on the same energy" are reported.
methods:
  - grf
  - gradient
  - {name: gradient-energy, controller: gradient, set: [gradient.energy=full]}
  - global-potential
  # Mitrano et al.'s ternary-sensor controller as published (baselines.md section 1): the
  # published arena clamps centres 2r = 0.14 m inside the walls and pushes overlapping robots out.
  - {name: minimal, controller: minimal, set: [world.wall_margin=0.14, world.contact=push-out]}
  # Inacio et al.'s PSO behind ORCA as published (baselines.md section 2): no walls, and the
  # published launch file's sensing range, 1.5 m (the PSO's neighbour range and ORCA's).
  - {name: pso-orca, controller: pso-orca, set: [world.walls=open, model.sensing_range=1.5]}
configurations:
  - {name: 5x10, scenario: ../deploy/scenarios/segregation-5x10.yaml}
  - {name: 5x30, scenario: ../deploy/scenarios/segregation-5x30.yaml}
  - {name: 5x60, scenario: ../deploy/scenarios/segregation-5x60.yaml}
  - {name: 15x10, scenario: ../deploy/scenarios/segregation-15x10.yaml}
  - {name: 30x10, scenario: ../deploy/scenarios/segregation-30x10.yaml}
