# The cross-vendor bridge test's swarm (bridge_test.sh): 2 groups x 4 holonomic robots in a
# 1.2 x 1.2 m arena, run by grf-world --mode bridge against grf-cyclone-robots (Cyclone DDS),
# over UDP. Measured with grf-sim (dt = 1 / rate_hz): from 4-8 clusters at the start, seeds 1-8
# all reach 2 clusters and stay there, within 0.3-21 s of simulated time (most within 5 s);
# 400 ticks at 20 Hz are 20 s of real time (seed 3 reached 2 clusters at ticks 18-49 in five runs).
name: crossvendor-bridge
seed: 3
steps: 400
controller: grf
arena:
  half_width: 0.6
groups:
  count: 2
  size: 4
model:
  profile: reference
  sensing_range: 0.8
  dt: 0.05
noise:
  level: 0.0
init:
  spread: 0.9
run:
  mode: bridge
  rate_hz: 20
  transport: udp
robots:
  drive: holonomic
  command_frame: world
  pose_topic: pose
  cmd_topic: cmd_vel
