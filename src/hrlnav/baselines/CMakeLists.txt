# Learned baselines the paper compares against, trained with PPO: LONG (Long et al.
# 2018) with its stacked-scan inputs, reward, trainer and deployable agent.
hrlnav_library(baselines SOURCES scan_history.cpp long_reward.cpp long_agent.cpp long_config.cpp long_trainer.cpp
  DEPS hrlnav::skills
  PRIVATE_DEPS hrlnav::report fmt::fmt)
