# Reproduces the paper's segregation experiment (Rezeck et al., ICRA 2021, Fig. 3 (a) and (b)):
# 5 groups x 10 robots (50 robots) in the 10 x 10 m arena, sensing range 0.5 m,
# reference profile, no sensing noise, at most 20 000 steps. The paper ran 100 runs per
# configuration; vary the seed (--set seed=N) for each run.
name: segregation-5x10
seed: 1
steps: 20000
controller: grf            # baselines: --set controller=gradient | global-potential
arena:
  half_width: 5.0          # [-5, 5]^2 m; the four walls are obstacles
groups:
  count: 5
  size: 10
model:
  profile: reference
  sensing_range: 0.5
noise:
  level: 0.0
