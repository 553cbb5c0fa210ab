# Bridge mode (tests/system): 2 groups x 3 emulated e-pucks (differential drive, wheel rims at
# 0.128 m/s, look-ahead 3 cm) in a 1 x 1 m arena, real time at 10 Hz through grf-world --mode
# bridge, poses from grf-robot-emu at 50 Hz with 0.5 mm noise, 10 ms latency and 2 % dropouts.
# 200 ticks (20 s). The safety test changes the arena, the stop distance and the robots it runs.
name: bridge-2x3
seed: 1
steps: 200
controller: grf
arena:
  half_width: 0.5
groups:
  count: 2
  size: 3
model:
  profile: reference
  sensing_range: 0.3
  dt: 0.1
  max_speed: 0.09
sampler:
  sigma: 0.018
noise:
  level: 0.0
init:
  spread: 0.8
metrics:
  cluster_range: 0.3
  robot_radius: 0.037
run:
  mode: bridge
  rate_hz: 10
  command_deadline_s: 0.5
  source: sensing
  transport: udp
robots:
  drive: diff_drive
  lookahead: 0.03
  axle_length: 0.053
  wheel_max_speed: 0.128
  pose_timeout_s: 0.3
emulator:
  pose_rate_hz: 50
  position_noise: 0.0005
  heading_noise: 0.005
  latency_s: 0.01
  dropout: 0.02
