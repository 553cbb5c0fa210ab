# The launcher tests' pso-orca swarm: 3 groups x 3 robots (9 agent processes) in a 3 x 3 m arena
# with the method's settings (no walls, the published sensing range 1.5 m), lock-step, 400 steps.
# Each agent's PSO message (its fitness and memory) reaches its neighbours through the world.
name: pso-3x3
seed: 2
steps: 400
controller: pso-orca
arena:
  half_width: 1.5
groups:
  count: 3
  size: 3
world:
  walls: open
model:
  sensing_range: 1.5
run:
  mode: lockstep
  transport: shm
