# A short bridge test: 6 emulated e-pucks (2 groups x 3) with the physics of
# epuck-bridge-5x6.yaml (same arena, model and sampler constants; see that file for why they
# differ from the reference profile), at 10 Hz, one command period per step. Measured with
# grf-sim (holonomic, noise 0): over seeds 1..10, clusters first equal 2 at step median 41,
# max 77 (4 s and 8 s at 10 Hz), and stay at 2 to step 3000 in all ten; over seeds 1..30,
# median 47, max 114. Collisions (centres closer than 75 mm): only the random initial
# placement's overlaps (0-1 pair at step 0, gone by step 3), none after that. 300 steps
# (30 s) is 4x the slowest of seeds 1..10.
name: epuck-bridge-2x3
seed: 1
steps: 300                 # 30 s at 10 Hz
controller: grf
arena:
  half_width: 0.6          # [-0.6, 0.6]^2 m: the 5x6 arena
groups:
  count: 2
  size: 3
model:
  profile: reference
  dt: 0.1                  # one command period at 10 Hz: the prediction horizon of a step
  max_speed: 0.09          # box limit: up to sqrt(2) x 0.09 = 0.127 m/s, the wheels' 0.128
  sensing_range: 0.8       # neighbours from the motion-capture poses, not on-board sensors
  # The reference geometry shrunk by 0.45 (the e-puck's 0.009 m step over the simulation's 0.02):
  pair_scale: 1.7778       # 0.8 / 0.45: the group-mate well at 0.117 m instead of 0.26 m
  obstacle_scale: 1.1111   # 0.5 / 0.45
  safe_range: 0.135        # 0.3 x 0.45: other groups repel within this
  obstacle_range: 0.135    # 0.3 x 0.45
  obstacle_spacing: 0.045  # 0.1 x 0.45
  # The kinetic terms in the e-puck's velocity units (0.09 m/s for the simulation's 1 m/s):
  mass: 37                 # 0.3 / 0.09^2
  consensus_limit: 0.09    # 1.0 x 0.09
sampler:
  sigma: 0.036             # 0.4 x max_speed
noise:
  level: 0.0               # motion capture: the real sensing error is what it is
init:
  spread: 0.9
metrics:
  cluster_range: 0.3
  robot_radius: 0.037      # e-puck diameter 75 mm
run:
  mode: bridge
  rate_hz: 10
  command_deadline_s: 0.5  # a command older than five periods stops the robot
  source: sensing
  transport: udp           # robots and the world on a LAN
robots:                    # e-pucks: 53 mm axle, 0.128 m/s at the rims (1000 steps/s)
  drive: diff_drive
  lookahead: 0.03
  axle_length: 0.053
  wheel_max_speed: 0.128
  pose_timeout_s: 0.3
  stop_distance: 0.08      # bridge stop within 8 cm (contact at 7.4 cm; group mates settle at 10-11 cm)
emulator:                  # grf-robot-emu: motion capture at 50 Hz, 0.5 mm and 0.3 degree noise, 10 ms, 2 % lost
  pose_rate_hz: 50
  position_noise: 0.0005
  heading_noise: 0.005
  latency_s: 0.01
  dropout: 0.02
