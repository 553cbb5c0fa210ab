# Onboard agents (tests/onboard): 2 groups x 2 e-puck-like robots in a 2 x 2 m arena, each agent
# on "its robot" (grf-agent --onboard) with grf-robot-emu standing in for the robots, no world and
# no monitor. Real time at 10 Hz on the wall clock, UDP on loopback. Each test picks its own DDS
# domain with --set run.domain=NN (and robots.drive).
name: onboard-2x2
seed: 4
steps: 3000
controller: grf
arena:
  half_width: 1.0
groups:
  count: 2
  size: 2
model:
  profile: reference
  sensing_range: 0.4
  dt: 0.1
  max_speed: 0.09
sampler:
  sigma: 0.018
init:
  spread: 0.6
metrics:
  cluster_range: 0.3
  robot_radius: 0.037
run:
  mode: realtime
  rate_hz: 10
  source: peer
  transport: udp
robots:
  namespace: robot_{id}
  drive: diff_drive
  pose_timeout_s: 0.3
emulator:
  pose_rate_hz: 50
