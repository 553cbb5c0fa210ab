name: errors
runs: 0
first_seed: -3
methods: [nope, {name: "a b", controller: grf}]
configurations:
  - {name: x, scenario: missing.yaml}
  - {name: x, scenario: /nonexistent/s.yaml, set: [model.dt=0]}
