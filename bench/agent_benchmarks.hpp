#pragma once
// Benchmarks of the agents' decision step (the hot path of evaluations).

namespace hrlnav::bench {

/// Registers: agent/dwa (one DwaAgent::act on a mall observation), shield/pass_mall
/// (SafetyShield::filter on DWA's mall commands), shield/veto_wall (the search for a
/// safe command in front of a wall), route/plan_mall
/// (one A* route across the mall), route/target_mall (one waypoint lookup) and, where
/// the paper's maps are on $HRLNAV_MAP_PATH, scenario/load_paper_building and
/// scenario/load_paper_mall (loading and validating a scenario on a real SLAM map).
void register_agent_benchmarks();

}  // namespace hrlnav::bench
