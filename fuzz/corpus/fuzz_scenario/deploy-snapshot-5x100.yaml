# Reproduces the paper's snapshot figure (Rezeck et al., ICRA 2021, Fig. 4): 5 groups x 100
# robots (500 robots) in the 10 x 10 m arena, reference profile, no noise, 3 500 steps.
# The figure shows the swarm coloured by group at steps 0, 50, 200, 500, 1000 and 3500
# (ask the run for its trajectory and draw those steps).
name: snapshot-5x100
seed: 1
steps: 3500
controller: grf
arena:
  half_width: 5.0
groups:
  count: 5
  size: 100
model:
  profile: reference
  sensing_range: 0.5
noise:
  level: 0.0
