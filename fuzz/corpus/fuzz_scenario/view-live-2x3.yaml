# The view tests' live swarm: 2 groups x 3 robots in real time at 20 Hz, for as long as the test
# needs (it ends the run itself, with the operator's End). Each test sets its own run.domain.
name: live-2x3
seed: 5
steps: 1000000
arena:
  half_width: 1.0
groups:
  count: 2
  size: 3
model:
  sensing_range: 0.5
run:
  mode: realtime
  rate_hz: 20
  transport: shm
