--set model.sensing_range=0.3
--set groups.sizes=[2, 3, 1]
--set run.source=peer
--set run.transport=udp
--set arena.obstacles=[{circle: {x: 0.1, y: 0.2, radius: 0.05}}]
name: overrides
groups:
  count: 3
  size: 6
