# Half the paper's drawn worlds, half SLAM-like ones: `training-slam-wide` with the
# artefacts (ragged wall edges, stray returns near walls, clutter) on a share of 0.5
# of the worlds. The family trained on the paper's generator alone keeps safe skills
# on the SLAM-like worlds and the one trained on them alone does not
# (docs/experiments/2026-12-21-a-crash-the-family-cannot-avoid.md): this mix is the
# distribution between the two.
name: training-mix
map:
  generate:
    type: mixed
    rooms_probability: 0.4
    indoor_probability: 0.7
    corridor_radius: [3, 4]
    door_width: [2.2, 3.0]
    slam: {probability: 0.5, ragged: 0.3, speckle: 0.01, speckle_band: 0.3, clutter_per_100m2: 1.0}
robot: random
humans: {count: [5, 15]}
planning_inflation: 0.5  # kRoomsPlanningInflation (src/hrlnav/map/rooms_world.hpp)
