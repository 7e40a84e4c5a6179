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
#include "hrlnav/skills/training_metrics.hpp"

namespace hrlnav {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// One environment's running episode as the trainer sees it.
struct EpisodeTrack {
  double return_ = 0;
  int length = 0;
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
      throw InputError(source, "state.envs.slots",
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

nlohmann::json rng_to_json(const Rng& rng) {
  const Rng::State s = rng.state();
  return {{"words", {s.words[0], s.words[1], s.words[2], s.words[3]}}, {"has_spare", s.has_spare}, {"spare", s.spare}};
}

Rng rng_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    Rng::State s{};
    for (int i = 0; i < 4; ++i) s.words[i] = j.at("words").at(static_cast<std::size_t>(i)).get<std::uint64_t>();
    s.has_spare = j.at("has_spare").get<bool>();
    s.spare = j.at("spare").get<double>();
    Rng rng;
    rng.set_state(s);
    return rng;
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.rng", "missing or malformed");
  }
}

/// The best evaluation of a run so far, the one policy_best.pt holds: a higher
/// success rate wins, then fewer collisions; a tie keeps the earlier epoch.
struct BestEvaluation {
  int epoch = 0;  ///< 0: none yet
  double success = -1, collision = 1;
  bool beaten_by(double s, double c) const { return s > success || (s == success && c < collision); }
};

nlohmann::json best_to_json(const BestEvaluation& b) {
  return {{"epoch", b.epoch}, {"success", b.success}, {"collision", b.collision}};
}

BestEvaluation best_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    return {j.at("epoch").get<int>(), j.at("success").get<double>(), j.at("collision").get<double>()};
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.best", "missing or malformed");
  }
}

/// The evaluation saved in a best-policy file's info (a resume continues the
/// comparison from it); none when the file does not exist.
BestEvaluation read_best(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return {};
  const learn::Policy policy = learn::Policy::load(file);
  try {
    const nlohmann::json& e = policy.info().at("evaluation");
    return {e.at("epoch").get<int>(), e.at("success").get<double>(), e.at("collision").get<double>()};
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string(), "info.evaluation", "missing or malformed");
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

TrainSummary run_training(TrainingTask& task, const TrainingConfig& config, const Scenario& scenario,
                          const TrainOptions& options) {
  learn::configure_runtime(config.threads);
  const torch::Device device = learn::parse_device(options.device);
  std::filesystem::create_directories(options.out);
  RunCheckpoints checkpoints(options.out);
  checkpoints.clean();  // what a killed run left half-written
  const std::filesystem::path policy_file = options.out / "policy.pt";
  const std::filesystem::path best_file = options.out / "policy_best.pt";

  const NavEnv prototype = scenario.make_env();
  const int rays = prototype.config().lidar.rays;
  const int features_n = task.feature_dim();
  const int achieved_n = task.achieved_dim();
  const int actions_n = task.action_dim();

  learn::Sac sac({rays, features_n}, actions_n, config.sac, derive_seed(options.seed, 1), device);
  learn::ReplayBuffer buffer({rays, features_n, actions_n, achieved_n}, config.replay_capacity, config.envs);
  Rng rng(derive_seed(options.seed, 2));
  TrainingMetrics metrics(options.out / "metrics.csv");
  TrainSummary summary;
  RunPosition position;
  double wall_before = 0;  // training time of the run before a resume
  std::string init_policy;  // the policy a fine-tuning run started from (kept across resumes)
  BestEvaluation best;
  EpochStats stats;
  std::optional<nlohmann::json> saved_envs;  // where the environments stood (exact resume)
  std::string resumed_from;
  if (options.resume) {
    const std::optional<RunCheckpoints::Generation> generation = checkpoints.current();
    if (!generation) throw InputError((options.out / "checkpoint").string(), "file", "nothing to resume from");
    resumed_from = generation->state.string();
    const nlohmann::json state = sac.load(generation->state);
    try {
      position.epoch = state.at("epochs_done").get<int>();
      summary.env_steps = state.at("env_steps").get<std::int64_t>();
      wall_before = state.value("wall_time_s", 0.0);
    } catch (const nlohmann::json::exception&) {
      throw InputError(resumed_from, "state", "missing epochs_done or env_steps");
    }
    rng = rng_from_json(state.value("rng", nlohmann::json()), resumed_from);
    init_policy = state.value("init_policy", "");
    if (state.value("replay_saved", false)) {
      if (!std::filesystem::exists(generation->replay)) {
        throw InputError(generation->replay.string(), "file",
                         "the checkpoint was saved with its replay buffer, which is missing: resuming without it would "
                         "train on new data only (restore the file, or start a new run)");
      }
      buffer.load(generation->replay);
    } else {
      fmt::print(stderr, "warning: {}: saved without its replay buffer; resuming with an empty one\n", resumed_from);
    }
    if (state.contains("metrics_rows")) {
      metrics.restore(state.at("metrics_rows").get<std::vector<std::string>>());
    } else {
      metrics.keep_rows_before(position.epoch);
    }
    if (state.contains("best")) {
      best = best_from_json(state.at("best"), resumed_from);
      // The file is an output: damaged or gone, the next evaluation writes it again.
      if (best.epoch > 0) {
        try {
          (void)learn::Policy::load(best_file);
        } catch (const InputError& e) {
          fmt::print(stderr, "warning: {}; the next evaluation writes a new best policy\n", e.what());
          best = BestEvaluation{};
        }
      }
    } else {
      best = read_best(best_file);
    }
    if (state.contains("position") && state.contains("envs")) {
      position = position_from_json(state.at("position"), resumed_from);
      stats = EpochStats::from_json(state.at("epoch_stats"), resumed_from);
      saved_envs = state.at("envs");
    }
  } else {
    if (!options.init_policy.empty()) {
      nlohmann::json loaded = sac.load_actor(options.init_policy);
      loaded.erase("evaluation");  // a best-policy file says how it scored; the task is the same
      if (loaded != task.policy_info()) {
        throw InputError(options.init_policy.string(), "info", "the policy was trained for another phase or robot than this run");
      }
      init_policy = options.init_policy.string();
    }
    // A previous run's (after the init above, which may have been read from it): this
    // run has not been evaluated yet.
    std::filesystem::remove(best_file);
    metrics.start_new();
  }
  const int first_epoch = position.epoch;
  summary.epochs_done = position.epoch;
  summary.updates = sac.updates();
  summary.replay_transitions = buffer.transitions();
  summary.wall_time_s = wall_before;

  ProgressLine progress("train " + task.phase(), config.epochs, "epochs", options.progress ? stderr : nullptr);
  progress.resume_from(first_epoch);
  const auto start = Clock::now();
  double update_seconds = 0, collect_seconds = 0;
  std::int64_t updates_timed = 0, steps_timed = 0;
  std::vector<float> signal(static_cast<std::size_t>(config.envs) * static_cast<std::size_t>(rays));
  std::vector<float> features(static_cast<std::size_t>(config.envs) * static_cast<std::size_t>(features_n));
  std::vector<float> achieved(static_cast<std::size_t>(config.envs) * static_cast<std::size_t>(achieved_n));

  // Environments run on across epochs, as in the reference.
  const int threads = std::max(1, torch::get_num_threads());
  VecEnv envs(prototype, config.envs, {threads, true});
  // `threads: 0` (all cores): the updates' thread count follows the machine's load.
  // So does the actor's while collecting (16 ms a call on 2 threads beside a busy
  // process, 0.3 ms on 1).
  std::optional<learn::ThreadTuner> tuner, act_tuner;
  if (config.threads == 0 && device.is_cpu()) {
    tuner.emplace(threads);
    act_tuner.emplace(threads);
  }
  const auto goal_range = [&](int epoch) {
    return goal_distance_range(config.goal_curriculum, prototype.config().min_goal_distance,
                               prototype.config().max_goal_distance, epoch);
  };
  // The curriculum's range for an epoch's new episodes (off: the scenario's own).
  const auto apply_goal_range = [&](int epoch) {
    if (config.goal_curriculum.epochs == 0) return;
    const auto [lo, hi] = goal_range(epoch);
    envs.set_goal_distance_range(lo, hi);
  };
  apply_goal_range(position.epoch);  // before the first episodes are sampled
  std::vector<EpisodeTrack> tracks(static_cast<std::size_t>(config.envs));
  const auto fn = static_cast<std::size_t>(features_n), an = static_cast<std::size_t>(achieved_n);
  const auto view = [&](std::size_t i) {
    return learn::ObservationView{{signal.data() + i * rays, static_cast<std::size_t>(rays)},
                                  {features.data() + i * fn, fn}, {achieved.data() + i * an, an}};
  };
  const auto encode = [&](std::size_t i, const Observation& o, const Pose2& pose) {
    task.encoding().encode_scan(o, {signal.data() + i * rays, static_cast<std::size_t>(rays)});
    task.encode(static_cast<int>(i), o, pose, {features.data() + i * fn, fn}, {achieved.data() + i * an, an});
  };
  if (saved_envs) {
    // The episodes under way when the checkpoint was written, replayed to where they stood.
    const std::vector<Observation> now = restore_envs(envs, task, tracks, *saved_envs, resumed_from);
    for (std::size_t i = 0; i < tracks.size(); ++i) encode(i, now[i], envs.env(static_cast<int>(i)).pose());
  } else {
    // A fresh run, or one resumed from a checkpoint without its environments: new
    // episodes from seeds of the resume point.
    const std::vector<Observation> first = envs.reset(derive_seed(options.seed, 3, static_cast<std::uint64_t>(position.epoch)));
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      task.begin_episode(static_cast<int>(i), rng);
      tracks[i].commands.clear();
      encode(i, first[i], envs.env(static_cast<int>(i)).pose());
      buffer.begin_episode(static_cast<int>(i), view(i));
    }
  }

  const nlohmann::json policy_info = task.policy_info();
  const auto save_all = [&](const RunPosition& at, const EpochStats& stats_at) {
    nlohmann::json state = {{"phase", task.phase()},
                            {"epochs_done", summary.epochs_done},
                            {"env_steps", summary.env_steps},
                            {"wall_time_s", summary.wall_time_s},
                            {"seed", options.seed},
                            {"rng", rng_to_json(rng)},
                            {"replay_saved", config.save_replay},
                            {"config", config.source},
                            {"init_policy", init_policy},
                            {"policy_info", policy_info},
                            {"position", position_to_json(at)},
                            {"epoch_stats", stats_at.to_json()},
                            {"metrics_rows", metrics.rows()},
                            {"best", best_to_json(best)},
                            {"envs", envs_to_json(envs, task, tracks)}};
    checkpoints.save([&](const RunCheckpoints::Generation& into) {
      if (config.save_replay) buffer.save(into.replay);
      sac.save(into.state, state);
    });
  };
  // The next checkpoint needs about what the last one took: refuse to start work that
  // could not be saved.
  const auto check_disk_space = [&] {
    std::error_code ec;
    const std::uintmax_t available = std::filesystem::space(options.out, ec).available;
    const std::uintmax_t needed = checkpoints.current_bytes() + checkpoints.current_bytes() / 10 + (std::uintmax_t{64} << 20);
    if (!ec && available < needed) {
      throw std::runtime_error(fmt::format(
          "{}: {} MB free on its disk, the next checkpoint needs about {} MB; free some space and run again with "
          "--resume (the last checkpoint is intact)",
          options.out.string(), available >> 20, needed >> 20));
    }
  };
  const auto stop_requested = [&] { return options.stop != nullptr && options.stop->load(); };

  for (int epoch = position.epoch; epoch < config.epochs; ++epoch) {
    const bool midway = epoch == position.epoch && (position.round > 0 || position.update > 0);
    if (epoch > first_epoch) apply_goal_range(epoch);
    if (!midway) stats = EpochStats{};
    check_disk_space();
    if (act_tuner) act_tuner->reprobe();
    const auto collect_start = Clock::now();
    const int rounds = (config.steps_per_epoch + config.envs - 1) / config.envs;
    int round = midway ? position.round : 0;
    for (; round < rounds && !stop_requested(); ++round) {
      const torch::Tensor s = torch::from_blob(signal.data(), {config.envs, rays}, torch::kFloat);
      const torch::Tensor f = torch::from_blob(features.data(), {config.envs, features_n}, torch::kFloat);
      torch::Tensor actions;
      if (summary.env_steps < config.warmup_steps) {
        actions = torch::empty({config.envs, actions_n});
        for (std::int64_t k = 0; k < actions.numel(); ++k) actions.data_ptr<float>()[k] = static_cast<float>(rng.uniform(-1, 1));
      } else {
        const auto act = [&] { return sac.act(s, f, false, rng).contiguous(); };
        actions = act_tuner ? act_tuner->run(act) : act();
      }
      const std::vector<Twist> commands = task.commands(actions, s, f);
      const std::vector<StepResult> results = envs.step(commands);
      for (std::size_t i = 0; i < results.size(); ++i) {
        const StepResult& r = results[i];
        EpisodeTrack& track = tracks[i];
        const double reward = task.reward(static_cast<int>(i), r);
        const bool over = r.terminated || r.truncated;
        if (over) {
          encode(i, envs.final_observations()[i], envs.final_poses()[i]);
        } else {
          encode(i, r.observation, envs.env(static_cast<int>(i)).pose());
        }
        const std::span<const float> action(actions.data_ptr<float>() + static_cast<std::int64_t>(i) * actions_n,
                                            static_cast<std::size_t>(actions_n));
        buffer.add_step(static_cast<int>(i), action, static_cast<float>(reward), task.terminal(r), view(i), over);
        track.return_ += reward;
        ++track.length;
        track.commands.push_back(commands[i]);
        if (over) {
          stats.add_episode(track.return_, track.length, r.info.success, r.info.crash);
          track = EpisodeTrack{};
          task.begin_episode(static_cast<int>(i), rng);
          encode(i, r.observation, envs.env(static_cast<int>(i)).pose());
          buffer.begin_episode(static_cast<int>(i), view(i));
        }
      }
      summary.env_steps += config.envs;
    }
    collect_seconds += seconds_since(collect_start);
    steps_timed += static_cast<std::int64_t>(round - (midway ? position.round : 0)) * config.envs;

    const auto update_start = Clock::now();
    int update = midway ? position.update : 0;
    if (summary.env_steps >= config.warmup_steps && round == rounds) {
      if (tuner) tuner->reprobe();  // each epoch: the machine's load may have changed
      for (; update < config.updates_per_epoch && !stop_requested(); ++update) {
        const bool train_actor = init_policy.empty() || sac.updates() >= config.critic_warmup_updates;
        const auto step = [&] {
          return sac.update(buffer.sample(config.sac.batch_size, rng, task.relabelling()), rng, train_actor);
        };
        stats.add_update(tuner ? tuner->run(step) : step());
        ++updates_timed;
      }
      if (tuner) torch::set_num_threads(threads);  // what runs between tuned units (evaluation) keeps all of them
    }
    update_seconds += seconds_since(update_start);
    summary.updates = sac.updates();
    summary.replay_transitions = buffer.transitions();
    summary.wall_time_s = wall_before + seconds_since(start);
    const bool epoch_complete =
        round == rounds && (update == config.updates_per_epoch || summary.env_steps < config.warmup_steps);
    if (!epoch_complete) {
      // Stopped at a step or an update: the checkpoint records where, and a resume
      // continues from there, as if the run had never stopped.
      sac.save_policy(policy_file, policy_info);
      save_all({epoch, round, update}, stats);
      summary.interrupted = true;
      break;
    }
    // The epoch's policy, its evaluation and its metrics row first, the checkpoint
    // last: a run killed in between resumes from the checkpoint before and redoes them.
    summary.epochs_done = epoch + 1;
    sac.save_policy(policy_file, policy_info);
    double eval_success = -1, eval_crash = -1;
    if (config.eval_every > 0 && ((epoch + 1) % config.eval_every == 0 || epoch + 1 == config.epochs)) {
      const std::unique_ptr<Agent> agent = task.evaluation_agent(policy_file);
      EvalOptions eo;
      eo.episodes = config.eval_episodes;
      eo.seed = derive_seed(options.seed, 4);  // the same episodes every time: comparable points on the curve
      eo.progress = false;
      const EvalSummary es = summarize(evaluate(scenario, *agent, eo));
      eval_success = es.success.value;
      eval_crash = es.collision.value;
      summary.last_eval_success = eval_success;
      if (best.beaten_by(eval_success, eval_crash)) {
        best = {epoch + 1, eval_success, eval_crash};
        nlohmann::json info = policy_info;
        info["evaluation"] = {{"epoch", best.epoch}, {"success", best.success}, {"collision", best.collision},
                              {"episodes", config.eval_episodes}};
        sac.save_policy(best_file, info);  // the weights policy.pt got this epoch
      }
    }
    summary.wall_time_s = wall_before + seconds_since(start);
    summary.updates_per_s = updates_timed > 0 ? static_cast<double>(updates_timed) / update_seconds : 0;
    summary.env_steps_per_s = steps_timed > 0 ? static_cast<double>(steps_timed) / collect_seconds : 0;
    metrics.append(epoch + 1, summary.env_steps, summary.updates, stats, sac.alpha(), summary.updates_per_s,
                   summary.env_steps_per_s, eval_success, eval_crash, summary.wall_time_s);
    metrics.plot(options.out);
    save_all({epoch + 1, 0, 0}, EpochStats{});
    if (options.progress) {
      const auto [goal_lo, goal_hi] = goal_range(epoch);
      fmt::print(stderr, "\nepoch {}: return {:.2f}, success {:.2f}, crash {:.2f}{}, alpha {:.3f}, {:.1f} updates/s{}\n",
                 epoch + 1, stats.mean_return(), stats.success_rate(), stats.crash_rate(),
                 eval_success >= 0 ? fmt::format(", eval success {:.2f}", eval_success) : "", sac.alpha(),
                 summary.updates_per_s,
                 config.goal_curriculum.epochs > 0 ? fmt::format(", goals {:.1f}-{:.1f} m", goal_lo, goal_hi) : "");
    }
    progress.advance();
  }
  progress.finish();
  metrics.plot(options.out);  // also after a resume with nothing left to do
  summary.best_eval_epoch = best.epoch;
  summary.best_eval_success = best.success;
  return summary;
}

}  // namespace hrlnav
