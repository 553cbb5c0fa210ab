# The paper's real-robot setup (Rezeck et al., ICRA 2021, experiments with e-pucks): 5 e-pucks
# in a 2 x 2 m arena, sensing range 0.3 m, two groups of 2 + 3 robots (for the single-group
# run use --set groups.sizes=[5]), poses from motion capture, velocity commands over the
# network at 10 Hz in real time.
name: epuck-5
seed: 1
steps: 3000                # 5 minutes at 10 Hz
controller: grf
arena:
  half_width: 1.0          # [-1, 1]^2 m
groups:
  sizes: [2, 3]
model:
  profile: reference
  sensing_range: 0.3
  dt: 0.1                  # one command period at 10 Hz: the prediction horizon of a step
  max_speed: 0.09          # e-puck wheels reach ~0.13 m/s; the box limit allows sqrt(2) x this
sampler:
  sigma: 0.018             # same ratio to max_speed as the simulation's 0.2 to 1.0
noise:
  level: 0.0               # motion capture: the real sensing error is what it is
init:
  spread: 0.8
metrics:
  cluster_range: 0.3
  robot_radius: 0.037      # e-puck diameter 75 mm
run:
  mode: realtime
  rate_hz: 10
  command_deadline_s: 0.5  # a command older than five periods stops the robot
  source: sensing
  transport: udp           # robots and the world on a LAN
