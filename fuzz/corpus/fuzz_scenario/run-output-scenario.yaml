# Scenario 'tiny' with every key at its effective value.
# source: tests/view/data/tiny.yaml
name: "tiny"
seed: 3
steps: 120
controller: grf
arena:
  half_width: 0.6
  obstacles: []
groups:
  count: 2
  size: 3
model:
  profile: reference
  dt: 0.02
  max_speed: 1
  sensing_range: 0.5
  potential:
    epsilon: 0.04
    epsilon0: 0.04
    r0: 0.8
    alpha: 1
    distance_floor: 1e-09
  pair_scale: 0.8
  obstacle_scale: 0.5
  charge_same: -16
  charge_other: 16
  charge_obstacle: 16
  obstacle_range: 0.3
  obstacle_spacing: 0.1
  safe_range: 0.3
  break_energy: 10000
  mass: 0.3
  consensus_limit: 1
  kinetic_floor: 1e-09
  speed_limit: box
sampler:
  proposals: 100
  sigma: 0.2
  temperature: 1
  schedule: constant
  cooling_rate: 1
  temperature_min: 0.001
  burn_in: 0.6
  output: mean
noise:
  level: 0
  mode: per_observation
init:
  spread: 0.8
metrics:
  cluster_range: 0.3
  robot_radius: 0.07
run:
  mode: lockstep
  rate_hz: 20
  command_timeout_s: 2
  command_deadline_s: 0.5
  source: sensing
  transport: "star"
  domain: 0
gradient:
  energy: potential
  potential_gain: 0.001
  step_gain: 0.05
  difference: 1e-04
global_potential:
  same_distance: 0.3
  other_distance: 1.2
  gain: 1
  damping: 0.5
robots:
  namespace: "robot_{id}"
  pose_topic: "pose"
  pose_type: pose_stamped
  cmd_topic: "cmd_vel"
  drive: holonomic
  command_frame: world
  lookahead: 0.03
  axle_length: 0.053
  wheel_max_speed: 0.128
  pose_timeout_s: 0.3
  stop_distance: 0
emulator:
  pose_rate_hz: 50
  integration_hz: 200
  position_noise: 0
  heading_noise: 0
  latency_s: 0
  dropout: 0
