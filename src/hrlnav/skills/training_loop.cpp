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
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/learn/runtime.hpp"
#include "hrlnav/report/report.hpp"
#include "hrlnav/sim/vec_env.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/run_checkpoints.hpp"
#include "hrlnav/skills/run_state.hpp"
#include "hrlnav/skills/training_metrics.hpp"

namespace hrlnav {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// One environment's running episode as the trainer sees it.
struct EpisodeTrack {
  double return_ = 0;
  int length = 0;
  bool crashed = false;         ///< at any step (where a crash does not end the episode)
  std::vector<Twist> commands;  ///< what the episode has done so far: replayed on an exact resume
};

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

nlohmann::json range_to_json(const std::optional<std::pair<double, double>>& r) {
  return r ? nlohmann::json::array({r->first, r->second}) : nlohmann::json(nullptr);
}

std::optional<std::pair<double, double>> range_from_json(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return std::pair{j.at(0).get<double>(), j.at(1).get<double>()};
}

/// The environments and their open episodes: slot states, the episodes' commands so
/// far, returns and lengths, and what the task drew for them.
nlohmann::json envs_to_json(const VecEnv& envs, const TrainingTask& task, const std::vector<EpisodeTrack>& tracks) {
  nlohmann::json slots = nlohmann::json::array();
  const std::vector<VecEnvSlotState> states = envs.slot_states();
  for (std::size_t i = 0; i < states.size(); ++i) {
    nlohmann::json commands = nlohmann::json::array();
    for (const Twist& c : tracks[i].commands) commands.push_back({c.v, c.w});
    slots.push_back({{"episode", states[i].episode},
                     {"active_range", range_to_json(states[i].active_range)},
                     {"next_range", range_to_json(states[i].next_range)},
                     {"commands", std::move(commands)},
                     {"return", tracks[i].return_},
                     {"length", tracks[i].length},
                     {"crashed", tracks[i].crashed},
                     {"task", task.episode_state(static_cast<int>(i))}});
  }
  return {{"seed", envs.seed()}, {"slots", std::move(slots)}};
}

/// Puts the environments, the tracks and the task back where envs_to_json found them;
/// returns each environment's current observation.
std::vector<Observation> restore_envs(VecEnv& envs, TrainingTask& task, std::vector<EpisodeTrack>& tracks,
                                      const nlohmann::json& j, const std::string& source) {
  std::vector<VecEnvSlotState> states;
  std::vector<std::vector<Twist>> commands;
  try {
    const nlohmann::json& slots = j.at("slots");
    if (slots.size() != tracks.size()) {
      throw InputError(
          source, "state.envs.slots",
          "has " + std::to_string(slots.size()) + " environments, this run " + std::to_string(tracks.size()));
    }
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const nlohmann::json& s = slots[i];
      states.push_back({s.at("episode").get<std::uint64_t>(), range_from_json(s.at("active_range")),
                        range_from_json(s.at("next_range"))});
      std::vector<Twist> taken;
      for (const auto& c : s.at("commands")) taken.push_back({c.at(0).get<double>(), c.at(1).get<double>()});
      commands.push_back(std::move(taken));
      tracks[i].return_ = s.at("return").get<double>();
      tracks[i].length = s.at("length").get<int>();
      tracks[i].crashed = s.value("crashed", false);
      task.restore_episode_state(static_cast<int>(i), s.at("task"), source);
    }
    const std::uint64_t seed = j.at("seed").get<std::uint64_t>();
    std::vector<Observation> now = envs.restore(seed, states, commands);
    for (std::size_t i = 0; i < tracks.size(); ++i) tracks[i].commands = std::move(commands[i]);
    return now;
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.envs", "missing or malformed");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e) != nullptr) throw;
    throw InputError(source, "state.envs", e.what());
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
        buffer_({rays_, features_n_, actions_n_, achieved_n_}, config.replay_capacity, config.envs),
        rng_(derive_seed(options.seed, 2)),
        metrics_(options.out / "metrics.csv"),
        threads_(std::max(1, torch::get_num_threads())),
        envs_(prototype_, config.envs, {threads_, true}),
        tracks_(static_cast<std::size_t>(config.envs)),
        signal_(static_cast<std::size_t>(config.envs) * static_cast<std::size_t>(rays_)),
        features_(static_cast<std::size_t>(config.envs) * static_cast<std::size_t>(features_n_)),
        achieved_(static_cast<std::size_t>(config.envs) * static_cast<std::size_t>(achieved_n_)),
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
      const int update = round == rounds ? train_critics_and_actor(midway ? position_.update : 0) : 0;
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

  void start_new() {
    if (!options_.init_policy.empty()) {
      nlohmann::json loaded = sac_.load_actor(options_.init_policy);
      loaded.erase("evaluation");  // a best-policy file says how it scored; the task is the same
      if (loaded != task_.policy_info()) {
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
    envs_.set_goal_distance_range(lo, hi);
  }

  /// Environment i's slots in the batch buffers the actor reads.
  std::span<float> signal_of(std::size_t i) { return {signal_.data() + i * rays_, static_cast<std::size_t>(rays_)}; }
  std::span<float> features_of(std::size_t i) {
    return {features_.data() + i * features_n_, static_cast<std::size_t>(features_n_)};
  }
  std::span<float> achieved_of(std::size_t i) {
    return {achieved_.data() + i * achieved_n_, static_cast<std::size_t>(achieved_n_)};
  }
  learn::ObservationView view(std::size_t i) { return {signal_of(i), features_of(i), achieved_of(i)}; }

  void encode(std::size_t i, const Observation& o, const Pose2& pose) {
    task_.encoding().encode_scan(o, signal_of(i));
    task_.encode(static_cast<int>(i), o, pose, features_of(i), achieved_of(i));
  }

  /// Environments run on across epochs, as in the reference.
  void prepare_environments() {
    if (saved_envs_) {
      // The episodes under way when the checkpoint was written, replayed to where they stood.
      const std::vector<Observation> now = restore_envs(envs_, task_, tracks_, *saved_envs_, resumed_from_);
      for (std::size_t i = 0; i < tracks_.size(); ++i) encode(i, now[i], envs_.env(static_cast<int>(i)).pose());
      return;
    }
    // A fresh run, or one resumed from a checkpoint without its environments: new
    // episodes from seeds of the resume point.
    const std::vector<Observation> first =
        envs_.reset(derive_seed(options_.seed, 3, static_cast<std::uint64_t>(position_.epoch)));
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      task_.begin_episode(static_cast<int>(i), rng_);
      tracks_[i].commands.clear();
      encode(i, first[i], envs_.env(static_cast<int>(i)).pose());
      buffer_.begin_episode(static_cast<int>(i), view(i));
    }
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
                            {"envs", envs_to_json(envs_, task_, tracks_)}};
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
    const int first_round = round;
    for (; round < rounds && !stop_requested(); ++round) collect_round();
    collect_seconds_ += seconds_since(collect_start);
    steps_timed_ += static_cast<std::int64_t>(round - first_round) * config_.envs;
    return round;
  }

  void collect_round() {
    const torch::Tensor s = torch::from_blob(signal_.data(), {config_.envs, rays_}, torch::kFloat);
    const torch::Tensor f = torch::from_blob(features_.data(), {config_.envs, features_n_}, torch::kFloat);
    torch::Tensor actions;
    if (summary_.env_steps < config_.warmup_steps) {
      actions = torch::empty({config_.envs, actions_n_});
      for (std::int64_t k = 0; k < actions.numel(); ++k)
        actions.data_ptr<float>()[k] = static_cast<float>(rng_.uniform(-1, 1));
    } else {
      const auto act = [&] { return sac_.act(s, f, false, rng_).contiguous(); };
      actions = act_tuner_ ? act_tuner_->run(act) : act();
    }
    const std::vector<Twist> commands = task_.commands(actions, s, f);
    const std::vector<StepResult> results = envs_.step(commands);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const StepResult& r = results[i];
      EpisodeTrack& track = tracks_[i];
      const double reward = task_.reward(static_cast<int>(i), r);
      const bool over = r.terminated || r.truncated;
      if (over) {
        encode(i, envs_.final_observations()[i], envs_.final_poses()[i]);
      } else {
        encode(i, r.observation, envs_.env(static_cast<int>(i)).pose());
      }
      const std::span<const float> action(actions.data_ptr<float>() + static_cast<std::int64_t>(i) * actions_n_,
                                          static_cast<std::size_t>(actions_n_));
      buffer_.add_step(static_cast<int>(i), action, static_cast<float>(reward), task_.terminal(r), view(i), over);
      track.return_ += reward;
      ++track.length;
      track.crashed = track.crashed || r.info.crash;
      track.commands.push_back(commands[i]);
      if (over) {
        stats_.add_episode(track.return_, track.length, r.info.success, track.crashed);
        track = EpisodeTrack{};
        task_.begin_episode(static_cast<int>(i), rng_);
        encode(i, r.observation, envs_.env(static_cast<int>(i)).pose());
        buffer_.begin_episode(static_cast<int>(i), view(i));
      }
    }
    summary_.env_steps += config_.envs;
  }

  /// The epoch's gradient steps from `update` (none during warm-up); returns the update reached.
  int train_critics_and_actor(int update) {
    if (summary_.env_steps < config_.warmup_steps) return update;
    const auto update_start = Clock::now();
    if (tuner_) tuner_->reprobe();  // each epoch: the machine's load may have changed
    for (; update < config_.updates_per_epoch && !stop_requested(); ++update) {
      const bool train_actor = init_policy_.empty() || sac_.updates() >= config_.critic_warmup_updates;
      const auto step = [&] {
        return sac_.update(buffer_.sample(config_.sac.batch_size, rng_, task_.relabelling()), rng_, train_actor);
      };
      stats_.add_update(tuner_ ? tuner_->run(step) : step());
      ++updates_timed_;
    }
    if (tuner_) torch::set_num_threads(threads_);  // what runs between tuned units (evaluation) keeps all of them
    update_seconds_ += seconds_since(update_start);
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
                    summary_.env_steps_per_s, eval_success, eval_crash, summary_.wall_time_s);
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
  learn::ReplayBuffer buffer_;
  Rng rng_;
  TrainingMetrics metrics_;
  int threads_;
  VecEnv envs_;
  std::vector<EpisodeTrack> tracks_;
  std::vector<float> signal_;
  std::vector<float> features_;
  std::vector<float> achieved_;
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
};

}  // namespace

TrainSummary run_training(TrainingTask& task, const TrainingConfig& config, const Scenario& scenario,
                          const TrainOptions& options) {
  TrainingRun run(task, config, scenario, options);
  return run.train();
}

}  // namespace hrlnav
