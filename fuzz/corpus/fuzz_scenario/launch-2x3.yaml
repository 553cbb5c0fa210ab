# The launcher tests' swarm: 2 groups x 3 robots (6 agent processes) in a 2 x 2 m arena, lock-step,
# 200 steps. Each test picks its own DDS domain with --set run.domain=NN.
name: launch-2x3
seed: 5
steps: 200
controller: grf
arena:
  half_width: 1.0
groups:
  count: 2
  size: 3
model:
  profile: reference
  sensing_range: 0.5
noise:
  level: 0.0
run:
  mode: lockstep
  transport: shm
