#pragma once
// Evaluation spread over the ranks of an MPI job: rank r runs the episodes k with
// k % ranks == r (each on its own --jobs threads), and the root merges them into the
// run a single process would have produced with the same seed — the same episodes,
// records and files, whatever the number of ranks (episode k's seed depends on k alone).
#include <optional>

#include "hrlnav/distributed/mpi_session.hpp"
#include "hrlnav/eval/evaluation.hpp"

namespace hrlnav {

/// The merged run on the root, none elsewhere. Collective: every rank must call it.
/// Where any rank fails, every rank throws std::runtime_error with the failed ranks'
/// messages, and nothing is returned anywhere (no half result can be written).
std::optional<EvalRun> evaluate_distributed(const Scenario& scenario, const Agent& agent, const EvalOptions& options,
                                            const MpiSession& mpi);

}  // namespace hrlnav
