# Peer mode (tests/system): 3 groups x 6 robots in a 2.4 x 2.4 m arena; each agent learns its
# neighbours from the others' grf/state samples through a ContentFilteredTopic box of half side
# lambda + 0.25 m. grf-sim segregates this seed at step 244.
name: peer-3x6
seed: 2
steps: 1000
arena:
  half_width: 1.2
groups:
  count: 3
  size: 6
run:
  mode: lockstep
  source: peer
  transport: shm
