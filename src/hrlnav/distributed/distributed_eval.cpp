#include "hrlnav/distributed/distributed_eval.hpp"

#include <algorithm>
#include <stdexcept>

#include "hrlnav/eval/record_codec.hpp"

namespace hrlnav {

std::optional<EvalRun> evaluate_distributed(const Scenario& scenario, const Agent& agent, const EvalOptions& options,
                                            const MpiSession& mpi) {
  EvalOptions mine = options;
  mine.shard_index = mpi.rank();
  mine.shard_count = mpi.size();
  mine.progress = options.progress && mpi.root();
  EvalRun run;
  std::string failure;
  try {
    run = evaluate(scenario, agent, mine);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const std::vector<std::string> failures = mpi.failures(failure);
  std::string message;
  for (std::size_t r = 0; r < failures.size(); ++r) {
    if (!failures[r].empty())
      message += (message.empty() ? "" : "; ") + ("rank " + std::to_string(r) + ": ") + failures[r];
  }
  if (!message.empty()) throw std::runtime_error("distributed evaluation failed: " + message);

  const long long workers = mpi.sum(std::max(1, options.jobs));
  const double wall = mpi.max(run.wall_time_s);
  const std::vector<std::vector<std::uint8_t>> blocks = mpi.gather(encode_records(run.episodes));
  if (!mpi.root()) return std::nullopt;
  run.episodes.clear();
  for (std::size_t r = 0; r < blocks.size(); ++r) {
    std::vector<EpisodeRecord> part = decode_records(blocks[r], "rank " + std::to_string(r));
    run.episodes.insert(run.episodes.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
  }
  std::sort(run.episodes.begin(), run.episodes.end(),
            [](const EpisodeRecord& a, const EpisodeRecord& b) { return a.episode < b.episode; });
  if (static_cast<int>(run.episodes.size()) != options.episodes) {
    throw std::runtime_error("distributed evaluation: gathered " + std::to_string(run.episodes.size()) +
                             " episodes, expected " + std::to_string(options.episodes));
  }
  run.options = options;
  run.options.jobs = static_cast<int>(workers);  // every rank's workers together
  run.wall_time_s = wall;
  return run;
}

}  // namespace hrlnav
