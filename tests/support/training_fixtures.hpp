#pragma once
// Small, fast training setups shared by the trainer tests of both phases.
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/training_config.hpp"

namespace hrlnav::testing {

/// A 10 m walled room with two obstacles, goals 1.5-3 m away, 40 steps per episode.
inline Scenario small_room() {
  Scenario s;
  s.name = "room";
  s.source = "test";
  s.env.world = WorldKind::kOutdoor;
  s.env.outdoor.size = 200;
  s.env.outdoor.obstacles = 2;
  s.env.min_goal_distance = 1.5;
  s.env.max_goal_distance = 3.0;
  s.env.max_steps = 40;
  return s;
}

/// A tiny network and schedule: 60 steps and 5 updates per epoch, no evaluation.
inline TrainingConfig tiny_training(int epochs) {
  TrainingConfig c;
  c.sac.network = {4, 16, 16};
  c.sac.batch_size = 16;
  c.epochs = epochs;
  c.steps_per_epoch = 60;
  c.updates_per_epoch = 5;
  c.warmup_steps = 30;
  c.replay_capacity = 2000;
  c.envs = 2;
  c.eval_every = 0;
  c.threads = 1;
  return c;
}

}  // namespace hrlnav::testing
