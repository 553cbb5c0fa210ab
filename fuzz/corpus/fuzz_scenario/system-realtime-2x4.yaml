# Real-time mode (tests/system): 2 groups x 4 robots in a 2 x 2 m arena at 20 Hz. grf-sim
# segregates this seed at step 218; the test gives the real-time run 600 ticks (30 s).
name: realtime-2x4
seed: 2
steps: 600
arena:
  half_width: 1.0
groups:
  count: 2
  size: 4
run:
  mode: realtime
  rate_hz: 20
  command_deadline_s: 0.5
  transport: shm
