--set model.potential.alpha=6
--set groups=3
name: "bad name"
seed: -1
steps: 1.5
arena: {half_width: .inf}
unknown: 1
