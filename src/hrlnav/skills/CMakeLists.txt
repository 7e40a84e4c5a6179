# Phase 1: the skill family (observation encoding, skill rewards, the trainer,
# the fixed-skill agent). Glue between the simulator and the learning core.
hrlnav_library(skills SOURCES skill_vector.cpp observation_encoding.cpp skill_agent.cpp training_config.cpp goal_curriculum.cpp
  skill_relabelling.cpp training_metrics.cpp run_checkpoints.cpp run_state.cpp collector_link.cpp experience_collection.cpp training_loop.cpp skill_trainer.cpp
  DEPS hrlnav::agents hrlnav::learn hrlnav::scenario hrlnav::eval
  PRIVATE_DEPS hrlnav::report fmt::fmt)
target_compile_definitions(hrlnav_skills PRIVATE HRLNAV_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
hrlnav_torch_pch(hrlnav_skills)
