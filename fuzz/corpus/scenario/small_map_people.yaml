map: {file: small_map.yaml, resolution_scale: 1.5, origin: [0, 0]}
robot: {start: [1, 1, 0], goal: [3, 3], goal_tolerance: 0.5}
humans: [{start: [2, 1], goal: [2, 4], speed: 0.5}]
max_steps: 100
