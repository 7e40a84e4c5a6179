// hrlnav eval --agent SPEC --scenario NAME|FILE --episodes N --seed S --jobs J --out DIR [--json]
// Under an MPI launcher (mpirun -n R hrlnav eval ...), the episodes are split over the
// ranks and rank 0 writes and prints the merged result, the same as one process's.
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "episode_options.hpp"
#include "hrlnav/eval/evaluation.hpp"
#ifdef HRLNAV_HAVE_MPI
#include "hrlnav/distributed/distributed_eval.hpp"
#endif

namespace hrlnav::cli {

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate an agent: many episodes in parallel, metrics to CSV/JSON");
  struct Args : EpisodeOptions {
    Args() {
      scenario = "mall";
      agent = "dwa";
      episodes = 100;
    }
    int jobs = 0;
    std::string out;
    bool json = false;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  add_episode_options(cmd, *args);
  cmd->add_option("--jobs", args->jobs, "parallel episodes (default: all cores; never more than --episodes)")
      ->check(CLI::Range(0, kMaxJobs));
  cmd->add_option("--out", args->out, "output folder: episodes.csv, trajectories.csv, summary.json")
      ->check(output_folder());
  cmd->add_flag("--json", args->json, "print the summary as JSON");
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args] {
    const DeploymentProfile profile = args->deployment();
    const Scenario scenario = args->load_scenario(profile);
    const std::unique_ptr<Agent> agent = args->make_agent_for(scenario, profile);
    EvalOptions options;
    options.episodes = args->episodes;
    options.seed = args->seed;
    options.jobs =
        std::min(args->episodes,
                 args->jobs > 0 ? args->jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency())));
    options.progress = !args->quiet;
    options.route = profile.route;
    std::optional<EvalRun> evaluated;
#ifdef HRLNAV_HAVE_MPI
    std::optional<MpiSession> mpi;
    if (MpiSession::launched_with_ranks()) {
      mpi.emplace();
      evaluated = evaluate_distributed(scenario, *agent, options, *mpi);
      if (!mpi->root()) return;  // the root writes and prints the merged run
    }
#endif
    if (!evaluated) evaluated = evaluate(scenario, *agent, options);
    const EvalRun& run = *evaluated;
    const EvalSummary s = summarize(run);
    if (!args->out.empty()) write_eval(run, s, args->out);
    if (args->json) {
      fmt::print("{}", summary_json(run, s));
      return;
    }
    fmt::print("{} / {}: {} episodes in {:.1f} s ({} jobs)\n", run.scenario, run.agent, s.episodes, run.wall_time_s,
               run.options.jobs);
    fmt::print("  success    {:5.1f} %  [{:.1f}, {:.1f}]\n", 100 * s.success.value, 100 * s.success.lo,
               100 * s.success.hi);
    fmt::print("  collision  {:5.1f} %  [{:.1f}, {:.1f}]", 100 * s.collision.value, 100 * s.collision.lo,
               100 * s.collision.hi);
    if (s.collision.value > 0.0) {
      fmt::print("  (with pedestrians {:.1f} %, standing {:.1f} %)", 100 * s.collision_with_pedestrian.value,
                 100 * s.collision_while_stopped.value);
    }
    fmt::print("\n");
    fmt::print("  timeout    {:5.1f} %  [{:.1f}, {:.1f}]\n", 100 * s.timeout.value, 100 * s.timeout.lo,
               100 * s.timeout.hi);
    if (s.time_s.n > 0) {
      fmt::print("  time       {:.1f} ± {:.1f} s (CI ±{:.1f})\n", s.time_s.mean, s.time_s.std, s.time_s.ci95);
      fmt::print("  path       {:.2f} ± {:.2f} m (CI ±{:.2f})\n", s.path_length_m.mean, s.path_length_m.std,
                 s.path_length_m.ci95);
    }
    if (s.min_pedestrian_distance_m.n > 0) {
      fmt::print("  min gap to pedestrians {:.2f} m, personal-space intrusions {:.2f} per episode\n",
                 s.min_pedestrian_distance_m.mean, s.personal_space_intrusions.mean);
    }
    for (std::size_t i = 0; i < run.explanation_names.size() && i < s.explanation.size(); ++i) {
      fmt::print("  {:<10} {:.3f} ± {:.3f}", run.explanation_names[i], s.explanation[i].mean, s.explanation[i].std);
      if (i < s.explanation_at_bound.size())
        fmt::print("  (at a bound {:.0f} % of steps)", 100 * s.explanation_at_bound[i]);
      fmt::print("\n");
    }
    if (!args->out.empty()) fmt::print("wrote {}/summary.json and episodes.csv\n", args->out);
  });
}

}  // namespace hrlnav::cli
