# Faults (tests/system): a small real-time swarm whose agents are killed and restarted.
name: fault-2x4
seed: 2
steps: 400
arena:
  half_width: 1.0
groups:
  count: 2
  size: 4
run:
  mode: realtime
  rate_hz: 20
  command_deadline_s: 0.5
  command_timeout_s: 1.0
  transport: shm
