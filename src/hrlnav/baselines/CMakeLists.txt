# Learned baselines the paper compares against, trained with PPO: LONG (Long et al.
# 2018) and GRING (Guldenring et al. 2020) — their inputs and rewards, one trainer and
# one deployable agent for both; and the paper's crowd, steered by a LONG policy.
hrlnav_library(baselines SOURCES scan_history.cpp long_baseline.cpp gring_baseline.cpp baseline_agent.cpp
  baseline_config.cpp ppo_trainer.cpp learned_crowd.cpp
  DEPS hrlnav::skills
  PRIVATE_DEPS hrlnav::report fmt::fmt)
hrlnav_torch_pch(hrlnav_baselines)
