name: obstacles
arena:
  half_width: 2.0
  obstacles:
    - circle: {x: 0.5, y: -0.5, radius: 0.25}
    - polygon: [[-1, -1], [-0.5, -1], [-0.5, -0.5], [-1, -0.5]]
    - segment: [[0, 1], [1, 1.5]]
    - polygon: [[1, 0], [1.5, 0], [1, 0.5], [1.5, 0.5]]
groups:
  sizes: [1, 2, 3]
model:
  potential: {alpha: 2.5, r0: 0.6}
sampler: {proposals: 8, schedule: geometric, cooling_rate: 0.99, output: sample}
noise: {level: 0.05, mode: per_robot}
run: {mode: realtime, rate_hz: 30, source: sensing, transport: shm, domain: 7}
gradient: {energy: full}
robots: {drive: diff_drive, command_frame: body, pose_type: odometry}
emulator: {dropout: 0.1, latency_s: 0.02}
