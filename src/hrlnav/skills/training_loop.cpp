#include "hrlnav/skills/training_loop.hpp"

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/core.h>
#include <torch/torch.h>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/progress.hpp"
#include "hrlnav/eval/evaluation.hpp"
#include "hrlnav/learn/networks.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/learn/runtime.hpp"
#include "hrlnav/learn/transition_log.hpp"
#include "hrlnav/report/report.hpp"
#include "hrlnav/sim/vec_env.hpp"
#include "hrlnav/skills/collector_link.hpp"
#include "hrlnav/skills/experience_collection.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/run_checkpoints.hpp"
#include "hrlnav/skills/run_state.hpp"
#include "hrlnav/skills/training_metrics.hpp"

namespace hrlnav {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Warm-up actions [rows, cols], uniform in [-1, 1].
torch::Tensor uniform_actions(int rows, int cols, Rng& rng) {
  torch::Tensor actions = torch::empty({rows, cols});
  for (std::int64_t k = 0; k < actions.numel(); ++k)
    actions.data_ptr<float>()[k] = static_cast<float>(rng.uniform(-1, 1));
  return actions;
}

/// Where a run stands: in `epoch` (0-based), after `round` collection rounds and
/// `update` updates of it. An epoch's start is {epoch, 0, 0}.
struct RunPosition {
  int epoch = 0;
  int round = 0;
  int update = 0;
};

nlohmann::json position_to_json(const RunPosition& p) {
  return {{"epoch", p.epoch}, {"round", p.round}, {"update", p.update}};
}

RunPosition position_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    const RunPosition p{j.at("epoch").get<int>(), j.at("round").get<int>(), j.at("update").get<int>()};
    if (p.epoch < 0 || p.round < 0 || p.update < 0) throw InputError(source, "state.position", "negative");
    return p;
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.position", "missing or malformed");
  }
}

}  // namespace

std::vector<Twist> twists_from_actions(const ObservationEncoding& encoding, const torch::Tensor& actions) {
  const torch::Tensor a = actions.contiguous();
  std::vector<Twist> twists(static_cast<std::size_t>(a.size(0)));
  const float* p = a.data_ptr<float>();
  for (std::size_t i = 0; i < twists.size(); ++i) twists[i] = encoding.action_to_twist(p[2 * i], p[2 * i + 1]);
  return twists;
}

torch::Device prepare_training_runtime(int threads, const TrainOptions& options) {
  learn::configure_runtime(threads);
  std::filesystem::create_directories(options.out);
  return learn::parse_device(options.device);
}

namespace {

/// One training run of either phase: its state, restored or new, and the steps of an
/// epoch (collect, update, evaluate, checkpoint).
class TrainingRun {
 public:
  TrainingRun(TrainingTask& task, const TrainingConfig& config, const Scenario& scenario, const TrainOptions& options)
      : task_(task),
        config_(config),
        scenario_(scenario),
        options_(options),
        device_(prepare_training_runtime(config.threads, options)),
        checkpoints_(options.out),
        policy_file_(options.out / "policy.pt"),
        best_file_(options.out / "policy_best.pt"),
        prototype_(scenario.make_env()),
        rays_(prototype_.config().lidar.rays),
        features_n_(task.feature_dim()),
        achieved_n_(task.achieved_dim()),
        actions_n_(task.action_dim()),
        sac_({rays_, features_n_}, actions_n_, config.sac, derive_seed(options.seed, 1), device_),
        ranks_(options.link != nullptr ? options.link->ranks() : 1),
        // A stream per environment of every process: episodes stay contiguous.
        buffer_({rays_, features_n_, actions_n_, achieved_n_}, config.replay_capacity, config.envs * ranks_),
        rng_(derive_seed(options.seed, 2)),
        metrics_(options.out / "metrics.csv"),
        threads_(std::max(1, torch::get_num_threads())),
        collection_(task, prototype_, config.envs, threads_),
        policy_info_(task.policy_info()) {
    checkpoints_.clean();  // what a killed run left half-written
    // `threads: 0` (all cores): the updates' thread count follows the machine's load.
    // So does the actor's while collecting (16 ms a call on 2 threads beside a busy
    // process, 0.3 ms on 1).
    if (config.threads == 0 && device_.is_cpu()) {
      tuner_.emplace(threads_);
      act_tuner_.emplace(threads_);
    }
  }

  TrainSummary train() {
    if (options_.resume) {
      resume();
    } else {
      start_new();
    }
    const int first_epoch = position_.epoch;
    summary_.epochs_done = position_.epoch;
    summary_.updates = sac_.updates();
    summary_.replay_transitions = buffer_.transitions();
    summary_.wall_time_s = wall_before_;
    ProgressLine progress("train " + task_.phase(), config_.epochs, "epochs", options_.progress ? stderr : nullptr);
    progress.resume_from(first_epoch);
    start_ = Clock::now();
    apply_goal_range(position_.epoch);  // before the first episodes are sampled
    prepare_environments();

    for (int epoch = position_.epoch; epoch < config_.epochs; ++epoch) {
      const bool midway = epoch == position_.epoch && (position_.round > 0 || position_.update > 0);
      if (epoch > first_epoch) apply_goal_range(epoch);
      if (!midway) stats_ = EpochStats{};
      check_disk_space();
      const int rounds = (config_.steps_per_epoch + config_.envs - 1) / config_.envs;
      const int round = collect(midway ? position_.round : 0, rounds);
      const int update = round == rounds ? train_critics_and_actor(epoch, midway ? position_.update : 0) : 0;
      summary_.updates = sac_.updates();
      summary_.replay_transitions = buffer_.transitions();
      summary_.wall_time_s = wall_before_ + seconds_since(start_);
      const bool epoch_complete =
          round == rounds && (update == config_.updates_per_epoch || summary_.env_steps < config_.warmup_steps);
      if (!epoch_complete) {
        // Stopped at a step or an update: the checkpoint records where, and a resume
        // continues from there, as if the run had never stopped.
        sac_.save_policy(policy_file_, policy_info_);
        save_all({epoch, round, update}, stats_);
        summary_.interrupted = true;
        break;
      }
      end_epoch(epoch);
      progress.advance();
    }
    progress.finish();
    metrics_.plot(options_.out);  // also after a resume with nothing left to do
    summary_.best_eval_epoch = best_.epoch;
    summary_.best_eval_success = best_.success;
    return summary_;
  }

 private:
  /// Everything the current checkpoint holds, so that the run goes on as if it had never stopped.
  void resume() {
    const std::optional<RunCheckpoints::Generation> generation = checkpoints_.current();
    if (!generation) throw InputError((options_.out / "checkpoint").string(), "file", "nothing to resume from");
    resumed_from_ = generation->state.string();
    const nlohmann::json state = sac_.load(generation->state);
    try {
      position_.epoch = state.at("epochs_done").get<int>();
      summary_.env_steps = state.at("env_steps").get<std::int64_t>();
      wall_before_ = state.value("wall_time_s", 0.0);
    } catch (const nlohmann::json::exception&) {
      throw InputError(resumed_from_, "state", "missing epochs_done or env_steps");
    }
    rng_ = rng_from_json(state.value("rng", nlohmann::json()), resumed_from_);
    // The replay buffer has a stream per environment of every process.
    if (const int saved_ranks = state.value("ranks", 1); saved_ranks != ranks_) {
      throw InputError(resumed_from_, "state.ranks",
                       fmt::format("the run was collected by {} process(es), this one has {}: resume it with as many",
                                   saved_ranks, ranks_));
    }
    init_policy_ = state.value("init_policy", "");
    if (state.value("replay_saved", false)) {
      if (!std::filesystem::exists(generation->replay)) {
        throw InputError(generation->replay.string(), "file",
                         "the checkpoint was saved with its replay buffer, which is missing: resuming without it would "
                         "train on new data only (restore the file, or start a new run)");
      }
      buffer_.load(generation->replay);
    } else {
      fmt::print(stderr, "warning: {}: saved without its replay buffer; resuming with an empty one\n", resumed_from_);
    }
    if (state.contains("metrics_rows")) {
      metrics_.restore(state.at("metrics_rows").get<std::vector<std::string>>());
    } else {
      metrics_.keep_rows_before(position_.epoch);
    }
    if (state.contains("best")) {
      best_ = best_from_json(state.at("best"), resumed_from_);
      // The file is an output: damaged or gone, the next evaluation writes it again.
      if (best_.epoch > 0) {
        try {
          (void)learn::Policy::load(best_file_);
        } catch (const InputError& e) {
          fmt::print(stderr, "warning: {}; the next evaluation writes a new best policy\n", e.what());
          best_ = BestEvaluation{};
        }
      }
    } else {
      best_ = read_best(best_file_);
    }
    if (state.contains("position") && state.contains("envs")) {
      position_ = position_from_json(state.at("position"), resumed_from_);
      stats_ = EpochStats::from_json(state.at("epoch_stats"), resumed_from_);
      saved_envs_ = state.at("envs");
    }
  }

  /// A family saved before the goal-distance clip carries none. Where this run's goals are
  /// never farther than the clip, it reads the same inputs with or without it, so it is
  /// fine-tuned as if it had been saved with the clip (and its file then records it).
  void adopt_goal_clip(nlohmann::json& loaded) const {
    if (loaded.contains("goal_distance_clip") || !policy_info_.contains("goal_distance_clip")) return;
    const double clip = policy_info_.at("goal_distance_clip").get<double>();
    if (clip == 0.0 || prototype_.config().max_goal_distance <= clip) loaded["goal_distance_clip"] = clip;
  }

  void start_new() {
    if (!options_.init_policy.empty()) {
      nlohmann::json loaded = sac_.load_actor(options_.init_policy);
      loaded.erase("evaluation");  // a best-policy file says how it scored; the task is the same
      adopt_goal_clip(loaded);
      if (loaded != policy_info_) {
        throw InputError(options_.init_policy.string(), "info",
                         "the policy was trained for another phase or robot than this run");
      }
      init_policy_ = options_.init_policy.string();
    }
    // A previous run's (after the init above, which may have been read from it): this
    // run has not been evaluated yet.
    std::filesystem::remove(best_file_);
    metrics_.start_new();
  }

  std::pair<double, double> goal_range(int epoch) const {
    return goal_distance_range(config_.goal_curriculum, prototype_.config().min_goal_distance,
                               prototype_.config().max_goal_distance, epoch);
  }

  /// The curriculum's range for an epoch's new episodes (off: the scenario's own).
  void apply_goal_range(int epoch) {
    if (config_.goal_curriculum.epochs == 0) return;
    const auto [lo, hi] = goal_range(epoch);
    collection_.set_goal_distance_range(lo, hi);
  }

  /// Environments run on across epochs, as in the reference.
  void prepare_environments() {
    if (saved_envs_) {
      // The episodes under way when the checkpoint was written, replayed to where they stood.
      collection_.restore(*saved_envs_, resumed_from_);
      return;
    }
    // A fresh run, or one resumed from a checkpoint without its environments: new
    // episodes from seeds of the resume point.
    collection_.start(derive_seed(options_.seed, 3, static_cast<std::uint64_t>(position_.epoch)), rng_, buffer_);
  }

  void save_all(const RunPosition& at, const EpochStats& stats_at) {
    nlohmann::json state = {{"phase", task_.phase()},
                            {"epochs_done", summary_.epochs_done},
                            {"env_steps", summary_.env_steps},
                            {"wall_time_s", summary_.wall_time_s},
                            {"seed", options_.seed},
                            {"rng", rng_to_json(rng_)},
                            {"replay_saved", config_.save_replay},
                            {"config", config_.source},
                            {"init_policy", init_policy_},
                            {"policy_info", policy_info_},
                            {"position", position_to_json(at)},
                            {"epoch_stats", stats_at.to_json()},
                            {"metrics_rows", metrics_.rows()},
                            {"best", best_to_json(best_)},
                            {"envs", collection_.to_json()},
                            {"ranks", ranks_}};
    checkpoints_.save([&](const RunCheckpoints::Generation& into) {
      if (config_.save_replay) buffer_.save(into.replay);
      sac_.save(into.state, state);
    });
  }

  /// The next checkpoint needs about what the last one took: refuse to start work that
  /// could not be saved.
  void check_disk_space() const {
    std::error_code ec;
    const std::uintmax_t available = std::filesystem::space(options_.out, ec).available;
    const std::uintmax_t needed =
        checkpoints_.current_bytes() + checkpoints_.current_bytes() / 10 + (std::uintmax_t{64} << 20);
    if (!ec && available < needed) {
      throw std::runtime_error(fmt::format(
          "{}: {} MB free on its disk, the next checkpoint needs about {} MB; free some space and run again with "
          "--resume (the last checkpoint is intact)",
          options_.out.string(), available >> 20, needed >> 20));
    }
  }

  bool stop_requested() const { return options_.stop != nullptr && options_.stop->load(); }

  /// Steps every environment from `round` until `rounds` (or a stop); returns the round reached.
  int collect(int round, int rounds) {
    if (act_tuner_) act_tuner_->reprobe();
    const auto collect_start = Clock::now();
    const std::int64_t steps_before = summary_.env_steps;
    if (ranks_ > 1) {
      round = collect_with_collectors(round, rounds);
    } else {
      for (; round < rounds && !stop_requested(); ++round) {
        collection_.step(round_actions(summary_.env_steps < config_.warmup_steps), rng_, buffer_, stats_);
        summary_.env_steps += config_.envs;
      }
    }
    collect_seconds_ += seconds_since(collect_start);
    steps_timed_ += summary_.env_steps - steps_before;
    return round;
  }

  /// Uniform in [-1, 1] during warm-up, else the actor's draws for the current observations.
  torch::Tensor round_actions(bool random) {
    if (random) return uniform_actions(config_.envs, actions_n_, rng_);
    const auto act = [&] { return sac_.act(collection_.signal(), collection_.features(), false, rng_).contiguous(); };
    return act_tuner_ ? act_tuner_->run(act) : act();
  }

  /// The epoch's collection spread over every process: each steps its environments
  /// for its share of the rounds with this actor, then the learner replays the others'
  /// transitions into its buffer in rank order. Not stopped midway (the others'
  /// steps would be lost): a stop takes effect in the updates that follow.
  int collect_with_collectors(int round, int rounds) {
    if (round >= rounds) return round;  // resumed after this epoch's collection
    const int share = (rounds + ranks_ - 1) / ranks_;
    const bool random = summary_.env_steps < config_.warmup_steps;
    nlohmann::json job = {
        {"op", "collect"}, {"rounds", share}, {"random", random}, {"epoch", position_.epoch}, {"goal_range", nullptr}};
    if (config_.goal_curriculum.epochs > 0) {
      const auto [lo, hi] = goal_range(position_.epoch);
      job["goal_range"] = {lo, hi};
    }
    collectors_waiting_ = false;
    options_.link->broadcast(pack_message(job, learn::parameter_bytes(*sac_.actor())));
    for (int k = 0; k < share; ++k) {
      collection_.step(round_actions(random), rng_, buffer_, stats_);
      summary_.env_steps += config_.envs;
    }
    const std::vector<std::vector<std::uint8_t>> replies = options_.link->gather({});
    collectors_waiting_ = true;
    std::string failures;
    for (std::size_t r = 1; r < replies.size(); ++r) {
      const std::string source = "collector rank " + std::to_string(r);
      const auto [head, payload] = unpack_message(replies[r], source);
      if (!head.value("error", std::string()).empty()) {
        failures += (failures.empty() ? "" : "; ") + source + ": " + head.at("error").get<std::string>();
        continue;
      }
      const learn::TransitionLog log = learn::TransitionLog::from_bytes(payload, buffer_.layout(), source);
      if (log.streams() > config_.envs) {
        throw InputError(source, "env.envs",
                         fmt::format("steps {} environments, the learner {}: every process must run the same config",
                                     log.streams(), config_.envs));
      }
      log.replay_into(buffer_, static_cast<int>(r) * config_.envs);
      stats_.merge(EpochStats::from_json(head.at("stats"), source));
      summary_.env_steps += log.steps();
      summary_.collector_bytes += static_cast<std::int64_t>(replies[r].size());
      summary_.collector_steps += log.steps();
    }
    if (!failures.empty()) throw std::runtime_error(failures);
    return rounds;
  }

  /// The gradient steps of `epoch` (0-based) from `update` (none during warm-up); returns the update reached.
  int train_critics_and_actor(int epoch, int update) {
    if (summary_.env_steps < config_.warmup_steps) return update;
    const learn::GoalRelabelling* relabelling = epoch + 1 >= config_.her_from_epoch ? task_.relabelling() : nullptr;
    const auto update_start = Clock::now();
    if (tuner_) tuner_->reprobe();  // each epoch: the machine's load may have changed
    for (; update < config_.updates_per_epoch && !stop_requested(); ++update) {
      const bool train_actor = init_policy_.empty() || sac_.updates() >= config_.critic_warmup_updates;
      const auto step = [&] {
        return sac_.update(
            buffer_.sample(config_.sac.batch_size, rng_, relabelling, {config_.sac.n_step, config_.sac.gamma}), rng_,
            train_actor);
      };
      stats_.add_update(tuner_ ? tuner_->run(step) : step());
      ++updates_timed_;
      ++epoch_updates_timed_;
    }
    if (tuner_) torch::set_num_threads(threads_);  // what runs between tuned units (evaluation) keeps all of them
    const double seconds = seconds_since(update_start);
    update_seconds_ += seconds;
    epoch_update_seconds_ += seconds;
    return update;
  }

  /// The epoch's policy, its evaluation and its metrics row first, the checkpoint
  /// last: a run killed in between resumes from the checkpoint before and redoes them.
  void end_epoch(int epoch) {
    summary_.epochs_done = epoch + 1;
    sac_.save_policy(policy_file_, policy_info_);
    double eval_success = -1, eval_crash = -1;
    if (config_.eval_every > 0 && ((epoch + 1) % config_.eval_every == 0 || epoch + 1 == config_.epochs)) {
      std::tie(eval_success, eval_crash) = evaluate_epoch(epoch);
    }
    summary_.wall_time_s = wall_before_ + seconds_since(start_);
    summary_.updates_per_s = updates_timed_ > 0 ? static_cast<double>(updates_timed_) / update_seconds_ : 0;
    summary_.env_steps_per_s = steps_timed_ > 0 ? static_cast<double>(steps_timed_) / collect_seconds_ : 0;
    metrics_.append(epoch + 1, summary_.env_steps, summary_.updates, stats_, sac_.alpha(), summary_.updates_per_s,
                    summary_.env_steps_per_s, eval_success, eval_crash, summary_.wall_time_s,
                    epoch_updates_timed_ > 0 ? static_cast<double>(epoch_updates_timed_) / epoch_update_seconds_ : -1);
    epoch_updates_timed_ = 0;
    epoch_update_seconds_ = 0;
    metrics_.plot(options_.out);
    save_all({epoch + 1, 0, 0}, EpochStats{});
    if (options_.progress) {
      const auto [goal_lo, goal_hi] = goal_range(epoch);
      fmt::print(stderr,
                 "\nepoch {}: return {:.2f}, success {:.2f}, crash {:.2f}{}, alpha {:.3f}, {:.1f} updates/s{}\n",
                 epoch + 1, stats_.mean_return(), stats_.success_rate(), stats_.crash_rate(),
                 eval_success >= 0 ? fmt::format(", eval success {:.2f}", eval_success) : "", sac_.alpha(),
                 summary_.updates_per_s,
                 config_.goal_curriculum.epochs > 0 ? fmt::format(", goals {:.1f}-{:.1f} m", goal_lo, goal_hi) : "");
    }
  }

  /// Success and collision rates of this epoch's policy; the best so far is kept beside it.
  std::pair<double, double> evaluate_epoch(int epoch) {
    const std::unique_ptr<Agent> agent = task_.evaluation_agent(policy_file_);
    EvalOptions eo;
    eo.episodes = config_.eval_episodes;
    eo.seed = derive_seed(options_.seed, 4);  // the same episodes every time: comparable points on the curve
    eo.progress = false;
    const EvalSummary es = summarize(evaluate(scenario_, *agent, eo));
    summary_.last_eval_success = es.success.value;
    if (best_.beaten_by(es.success.value, es.collision.value)) {
      best_ = {epoch + 1, es.success.value, es.collision.value};
      nlohmann::json info = policy_info_;
      info["evaluation"] = {{"epoch", best_.epoch},
                            {"success", best_.success},
                            {"collision", best_.collision},
                            {"episodes", config_.eval_episodes}};
      sac_.save_policy(best_file_, info);  // the weights policy.pt got this epoch
    }
    return {es.success.value, es.collision.value};
  }

  TrainingTask& task_;
  const TrainingConfig& config_;
  const Scenario& scenario_;
  const TrainOptions& options_;
  torch::Device device_;
  RunCheckpoints checkpoints_;
  std::filesystem::path policy_file_;
  std::filesystem::path best_file_;
  NavEnv prototype_;
  int rays_;
  int features_n_;
  int achieved_n_;
  int actions_n_;
  learn::Sac sac_;
  int ranks_;  ///< processes collecting for this run (1: this one alone)
  learn::ReplayBuffer buffer_;
  Rng rng_;
  TrainingMetrics metrics_;
  int threads_;
  ExperienceCollection collection_;
  nlohmann::json policy_info_;
  std::optional<learn::ThreadTuner> tuner_, act_tuner_;

  TrainSummary summary_;
  RunPosition position_;
  double wall_before_ = 0;   // training time of the run before a resume
  std::string init_policy_;  // the policy a fine-tuning run started from (kept across resumes)
  BestEvaluation best_;
  EpochStats stats_;
  std::optional<nlohmann::json> saved_envs_;  // where the environments stood (exact resume)
  std::string resumed_from_;
  Clock::time_point start_;
  double update_seconds_ = 0, collect_seconds_ = 0;
  std::int64_t updates_timed_ = 0, steps_timed_ = 0;
  double epoch_update_seconds_ = 0;  // this epoch's update phase in this process
  std::int64_t epoch_updates_timed_ = 0;
  bool collectors_waiting_ = true;  ///< the other processes wait for the next job (not mid-collection)

 public:
  /// After a failure: the other processes are told to stop where they wait for a job,
  /// and ended at once where they are collecting.
  void release_collectors(const std::string& failure) const {
    if (ranks_ == 1) return;
    if (!collectors_waiting_) options_.link->abort(failure);
    options_.link->broadcast(pack_message({{"op", "stop"}}, {}));
  }
  /// The end of a run: the other processes stop.
  void stop_collectors() const { release_collectors(""); }
};

/// A collector process of a distributed run (rank > 0): for every job the learner
/// broadcasts, it steps its own environments with the job's actor and sends back the
/// transitions and episode statistics, until the learner says stop. It writes nothing.
void collect_for_learner(TrainingTask& task, const TrainingConfig& config, const Scenario& scenario,
                         const TrainOptions& options, const CollectorLink& link) {
  const std::uint64_t rank = static_cast<std::uint64_t>(link.rank());
  std::optional<NavEnv> prototype;
  std::optional<learn::Sac> sac;
  std::optional<ExperienceCollection> collection;
  try {
    learn::configure_runtime(config.threads);
    prototype.emplace(scenario.make_env());
    const int rays = prototype->config().lidar.rays;
    sac.emplace(learn::ObservationShape{rays, task.feature_dim()}, task.action_dim(), config.sac,
                derive_seed(options.seed, 1), learn::parse_device(options.device));
    collection.emplace(task, *prototype, config.envs, std::max(1, torch::get_num_threads()));
  } catch (const std::exception& e) {
    link.abort("collector rank " + std::to_string(rank) + ": " + e.what());  // the learner waits for its steps
  }
  Rng rng(derive_seed(options.seed, 2, rank));
  learn::TransitionLog log(
      {prototype->config().lidar.rays, task.feature_dim(), task.action_dim(), task.achieved_dim()});
  bool started = false;
  for (;;) {
    const std::vector<std::uint8_t> message = link.broadcast({});
    nlohmann::json reply;
    try {
      const auto [job, weights] = unpack_message(message, "the learner's job");
      if (job.at("op") == "stop") return;
      learn::load_parameter_bytes(*sac->actor(), weights);
      if (!job.at("goal_range").is_null()) {
        collection->set_goal_distance_range(job.at("goal_range").at(0).get<double>(),
                                            job.at("goal_range").at(1).get<double>());
      }
      if (!started) {
        collection->start(derive_seed(derive_seed(options.seed, 3, job.at("epoch").get<std::uint64_t>()), rank), rng,
                          log);
        started = true;
      }
      const bool random = job.at("random").get<bool>();
      EpochStats stats;
      for (int k = job.at("rounds").get<int>(); k > 0; --k) {
        const torch::Tensor actions =
            random ? uniform_actions(collection->size(), task.action_dim(), rng)
                   : sac->act(collection->signal(), collection->features(), false, rng).contiguous();
        collection->step(actions, rng, log, stats);
      }
      reply = {{"stats", stats.to_json()}};
    } catch (const std::exception& e) {
      reply = {{"error", e.what()}};
      log.clear();
    }
    (void)link.gather(pack_message(reply, log.to_bytes()));
    log.clear();
  }
}

}  // namespace

TrainSummary run_training(TrainingTask& task, const TrainingConfig& config, const Scenario& scenario,
                          const TrainOptions& options) {
  const CollectorLink* link = options.link;
  if (link != nullptr && link->rank() > 0) {
    collect_for_learner(task, config, scenario, options, *link);
    return {};
  }
  std::optional<TrainingRun> run;
  try {
    run.emplace(task, config, scenario, options);
  } catch (const std::exception& e) {
    if (link != nullptr && link->ranks() > 1) link->abort(e.what());  // the others wait for a first job
    throw;
  }
  try {
    const TrainSummary summary = run->train();
    run->stop_collectors();
    return summary;
  } catch (const std::exception& e) {
    run->release_collectors(e.what());
    throw;
  }
}

}  // namespace hrlnav
