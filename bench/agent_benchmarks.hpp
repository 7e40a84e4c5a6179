#pragma once
// Benchmarks of the agents' decision step (the hot path of evaluations).

namespace hrlnav::bench {

/// Registers: agent/dwa (one DwaAgent::act on a mall observation).
void register_agent_benchmarks();

}  // namespace hrlnav::bench
