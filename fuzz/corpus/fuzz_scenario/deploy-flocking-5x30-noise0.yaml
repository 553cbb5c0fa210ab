# Reproduces the paper's flocking-under-noise experiment (Rezeck et al., ICRA 2021, Fig. 5)
# at 0 % noise: 5 groups x 30 robots, vmax 1 m/s, Gaussian noise on the sensed relative
# position and velocity of each neighbour (up to 0 % of the sensing range / vmax at three
# sigma), 20 000 steps; curves of clusters, cohesion and velocity error over steps.
# The paper ran 100 runs per level; vary the seed (--set seed=N) for each run.
name: flocking-5x30-noise0
seed: 1
steps: 20000
controller: grf
arena:
  half_width: 5.0
groups:
  count: 5
  size: 30
model:
  profile: reference
  sensing_range: 0.5
  max_speed: 1.0
noise:
  level: 0.0
  mode: per_observation
