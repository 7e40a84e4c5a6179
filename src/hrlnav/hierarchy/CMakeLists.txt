# Phase 2: the high-level policy that picks skills (goal relabelling task, the
# hierarchical agent, the trainer), and the factory for every agent spec.
hrlnav_library(hierarchy SOURCES goal_relabelling.cpp hrl_agent.cpp hierarchy_trainer.cpp
  travel_memory.cpp
  DEPS hrlnav::skills hrlnav::baselines)
hrlnav_torch_pch(hrlnav_hierarchy)
