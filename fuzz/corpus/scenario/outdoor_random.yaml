map: {generate: {type: outdoor, seed: 3, size: 300}}
robot: {random: true, min_goal_distance: 2, max_goal_distance: 5}
humans: {count: [0, 3]}
human_speed: [0.2, 0.8]
