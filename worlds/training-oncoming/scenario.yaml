# The training distribution (`training`: the paper's generator, 5-15 people) with half of
# the people walking at the robot as it sets out (`humans.toward_robot`): the paper's mall
# sends its people down the passage the robot must take, and the families trained without
# such people turn away from them and lose their far goals
# (docs/experiments/2026-12-25-a-high-level-that-remembers.md, "Watching the family").
name: training-oncoming
map: {generate: {type: mixed}}
robot: random
humans: {count: [5, 15], toward_robot: 0.5}
