# Lock-step parity (tests/system): 20 robots, 300 steps. The distributed run (world + monitor +
# 20 agent processes) must write a trajectory.csv byte-identical to grf-sim's. The noise run
# adds --set noise.level=0.06.
name: parity-20
seed: 7
steps: 300
arena:
  half_width: 1.2
groups:
  count: 4
  size: 5
noise:
  level: 0.0
run:
  mode: lockstep
  transport: shm
