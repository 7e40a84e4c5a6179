// hrlnav train low|high: phase-1 training of the skill family (PAPER.md §4) and
// phase-2 training of the high-level policy on top of it (§5).
// Ctrl-C or SIGTERM writes a checkpoint and exits with 130; --resume continues from it.
// Under an MPI launcher (mpirun -n R hrlnav train low|high ...), rank 0 learns and
// writes the run and every rank collects experience for it (docs/CLUSTER.md).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "commands.hpp"
#include "hrlnav/baselines/ppo_trainer.hpp"
#include "hrlnav/hierarchy/hierarchy_trainer.hpp"
#include "hrlnav/learn/networks.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/collector_link.hpp"
#include "hrlnav/skills/skill_trainer.hpp"
#include "option_checks.hpp"
#ifdef HRLNAV_HAVE_MPI
#include "hrlnav/distributed/distributed_training.hpp"
#endif

namespace hrlnav::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

struct TrainArgs {
  std::string config = "cpu";
  std::string out;
  bool resume = false;
  std::uint64_t seed = 0;
  std::string device = "cpu";
  std::string low;             ///< phase 2: the skill family's policy file
  std::string init;            ///< fine-tuning: the policy the actor starts from
  std::optional<int> threads;  ///< replaces the config's `threads`
};

/// `unit`: what the trainer counts (epoch, iteration).
void report(const TrainSummary& s, const std::string& out, const char* unit) {
  fmt::print(
      "{} after {} {}s: {} environment steps, {} updates, {:.0f} s ({:.1f} updates/s, {:.0f} env steps/s); "
      "policy in {}/policy.pt\n",
      s.interrupted ? "interrupted" : "done", s.epochs_done, unit, s.env_steps, s.updates, s.wall_time_s,
      s.updates_per_s, s.env_steps_per_s, out);
  if (s.collector_steps > 0) {
    fmt::print("collectors sent {} steps in {:.1f} MB ({} bytes a step)\n", s.collector_steps,
               static_cast<double>(s.collector_bytes) / 1e6, s.collector_bytes / s.collector_steps);
  }
  if (s.best_eval_epoch > 0) {
    fmt::print("best evaluation: {} {}, success {:.0f} %; its policy in {}/policy_best.pt\n", unit, s.best_eval_epoch,
               100 * s.best_eval_success, out);
  }
}

void add_common(CLI::App* cmd, TrainArgs& a, bool fine_tuning = true) {
  cmd->add_option("--config", a.config, "preset (paper, cpu) or a YAML file")->capture_default_str();
  cmd->add_option("--out", a.out, "output folder (checkpoint, policy, metrics, curves)")
      ->required()
      ->check(output_folder());
  cmd->add_flag("--resume", a.resume,
                "continue from OUT/checkpoint/ where the run stopped (SAC runs with their replay buffer)");
  cmd->add_option("--seed", a.seed, "run seed")->check(seed_check())->capture_default_str();
  cmd->add_option("--device", a.device, "cpu, cuda or cuda:N")->capture_default_str();
  cmd->add_option("--threads", a.threads,
                  "CPU threads for the updates (replaces the config's `threads`; 0: $OMP_NUM_THREADS or all cores, "
                  "fewer while another process is busy)")
      ->check(CLI::Range(0, kMaxJobs));
  if (!fine_tuning) return;
  cmd->add_option("--init", a.init,
                  "fine-tune: start the actor from this policy file (same phase; its critics first learn alone "
                  "for schedule.critic_warmup_updates)");
}

/// The encoders' precision a config asks for, and the field that says it.
std::pair<learn::Precision, const char*> encoder_precision(const TrainingConfig& c) {
  return {c.sac.encoder_precision, "sac.encoder_precision"};
}
std::pair<learn::Precision, const char*> encoder_precision(const BaselineTrainingConfig& c) {
  return {c.ppo.encoder_precision, "ppo.encoder_precision"};
}

/// Arms Ctrl-C, trains with the config's scenario and reports.
template <typename Config>
void run_with(Config config, const TrainArgs& a, const char* unit,
              const std::function<TrainSummary(const Config&, const Scenario&, const TrainOptions&)>& train) {
  if (a.threads) config.threads = *a.threads;
  const auto [precision, field] = encoder_precision(config);
  if (precision == learn::Precision::bfloat16 && a.device == "cpu" &&
      learn::native_precision() != learn::Precision::bfloat16) {
    // LibTorch emulates it: 0.8 updates/s against 9.8 in float32 (batch 128), measured on an AVX2 EPYC.
    spdlog::warn(
        "{}: {} is bfloat16, which this CPU (no AVX512-BF16) only emulates, about 10x slower; "
        "'auto' chooses float32 here",
        a.config, field);
  }
  const Scenario scenario = resolve_scenario(config.scenario);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  TrainOptions options{a.out, a.resume, a.seed, a.device, true, &g_stop, a.init};
#ifdef HRLNAV_HAVE_MPI
  std::optional<MpiSession> mpi;
  std::optional<MpiCollectorLink> link;
  if (MpiSession::launched_with_ranks()) {
    mpi.emplace();
    link.emplace(*mpi);
    options.link = &*link;
    options.progress = mpi->root();
  }
#endif
  const TrainSummary summary = train(config, scenario, options);
  if (options.link != nullptr && options.link->rank() > 0) return;  // a collector: the learner reports
  report(summary, a.out, unit);
  // 130, as shells report a SIGINT: scripts can tell a stopped run from a finished one.
  if (summary.interrupted) throw CLI::RuntimeError(130);
}

/// Loads the phase's config, then as run_with.
void run_phase(const std::string& phase, const TrainArgs& a,
               const std::function<TrainSummary(const TrainingConfig&, const Scenario&, const TrainOptions&)>& train) {
  run_with(load_training_config(phase, a.config), a, "epoch", train);
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto* train = app.add_subcommand("train", "Train the skill family (low) or the high-level policy (high)");
  train->require_subcommand(1);
  auto* low = train->add_subcommand("low", "Phase 1: one network for the whole family of navigation skills (SAC)");
  auto args = std::make_shared<TrainArgs>();
  add_common(low, *args);
  low->callback([args] {
    run_phase("low", *args, [](const TrainingConfig& config, const Scenario& scenario, const TrainOptions& options) {
      return train_skills(config, scenario, options);
    });
  });
  auto* high =
      train->add_subcommand("high", "Phase 2: the high-level policy that picks a skill vector every step (SAC + HER)");
  auto high_args = std::make_shared<TrainArgs>();
  add_common(high, *high_args);
  high->add_option("--low", high_args->low, "the skill family's policy file (from train low)")->required();
  high->callback([high_args] {
    run_phase("high", *high_args,
              [&](const TrainingConfig& config, const Scenario& scenario, const TrainOptions& options) {
                return train_hierarchy(config, scenario, high_args->low, options);
              });
  });
  const auto add_baseline = [train](const char* method, const char* description) {
    auto* cmd = train->add_subcommand(method, description);
    auto baseline_args = std::make_shared<TrainArgs>();
    baseline_args->config = "paper";
    add_common(cmd, *baseline_args, false);
    cmd->callback([baseline_args, method = std::string(method)] {
      run_with<BaselineTrainingConfig>(load_baseline_config(method, baseline_args->config), *baseline_args, "iteration",
                                       train_baseline);
    });
  };
  add_baseline("long", "The LONG baseline (Long et al. 2018): PPO on stacked scans, deployed as long:OUT/policy.pt");
  add_baseline("gring",
               "The GRING baseline (Guldenring et al. 2020): PPO on the scan and the next waypoint, deployed as "
               "gring:OUT/policy.pt");
}

}  // namespace hrlnav::cli
