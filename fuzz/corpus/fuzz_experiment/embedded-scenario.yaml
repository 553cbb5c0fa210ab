name: embedded
runs: 2
first_seed: 5
stop_at_groups: true
metrics_every: 10
snapshot_steps: [0, 5]
methods:
  - grf
  - {name: gradient-full, controller: gradient, set: [gradient.energy=full]}
configurations:
  - {name: a, scenario: s.yaml, set: [steps=5]}
  - name: b
    scenario: sub/../s.yaml
#%scenario
name: s
steps: 10
groups: {sizes: [1, 2]}
