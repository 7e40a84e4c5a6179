#include "hrlnav/baselines/ppo_trainer.hpp"

#include <chrono>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/core.h>
#include <torch/torch.h>

#include "hrlnav/baselines/baseline_agent.hpp"
#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/progress.hpp"
#include "hrlnav/eval/evaluation.hpp"
#include "hrlnav/report/report.hpp"
#include "hrlnav/sim/vec_env.hpp"
#include "hrlnav/skills/run_checkpoints.hpp"
#include "hrlnav/skills/run_state.hpp"
#include "hrlnav/skills/training_loop.hpp"

namespace hrlnav {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr const char* kMetricsHeader =
    "iteration,env_steps,episodes,return_mean,episode_length_mean,success_rate,crash_rate,policy_loss,value_loss,"
    "entropy,approx_kl,clip_fraction,explained_variance,env_steps_per_s,update_s,eval_success,eval_crash,wall_s";

/// The episodes that ended during one iteration.
struct IterationStats {
  int episodes = 0, successes = 0, crashes = 0;
  double return_sum = 0, length_sum = 0;
  double rate(int n) const { return episodes > 0 ? static_cast<double>(n) / episodes : 0.0; }
  double mean(double sum) const { return episodes > 0 ? sum / episodes : 0.0; }
};

struct EpisodeTrack {
  double return_ = 0;
  int length = 0;
};

class BaselineRun {
 public:
  BaselineRun(const BaselineTrainingConfig& config, const Scenario& scenario, const TrainOptions& options)
      : config_(config),
        scenario_(scenario),
        options_(options),
        device_(prepare_training_runtime(config.threads, options)),
        checkpoints_(options.out),
        policy_file_(options.out / "policy.pt"),
        best_file_(options.out / "policy_best.pt"),
        prototype_(scenario.make_env()),
        rays_(prototype_.config().lidar.rays),
        method_(config.make_method(prototype_.config().robot)),
        shape_(method_->shape(rays_)),
        ppo_(shape_, 2, config.ppo, derive_seed(options.seed, 1), device_),
        rng_(derive_seed(options.seed, 2)),
        envs_(prototype_, config.envs, {std::max(1, torch::get_num_threads()), true}),
        tracks_(static_cast<std::size_t>(config.envs)),
        rounds_((config.steps_per_iteration + config.envs - 1) / config.envs) {
    checkpoints_.clean();
    encoding_.robot = prototype_.config().robot;
    for (int i = 0; i < config.envs; ++i) {
      inputs_.push_back(method_->inputs(rays_));
      rewards_.push_back(method_->reward(prototype_.config()));
    }
  }

  TrainSummary train() {
    if (options_.resume) {
      resume();
    } else {
      write_metrics();
    }
    summary_.epochs_done = iteration_;
    summary_.updates = ppo_.updates();
    summary_.wall_time_s = wall_before_;
    start_ = Clock::now();
    apply_goal_range();
    // Episodes of a resumed run are new ones: on-policy data does not outlive its iteration.
    const std::vector<Observation> first = envs_.reset(derive_seed(options_.seed, 3, iteration_));
    for (std::size_t i = 0; i < first.size(); ++i) begin_episode(i, first[i]);
    ProgressLine progress("train " + method_->name(), config_.iterations, "iterations",
                          options_.progress ? stderr : nullptr);
    progress.resume_from(iteration_);
    while (iteration_ < config_.iterations) {
      IterationStats stats;
      const auto collect_start = Clock::now();
      std::optional<learn::Rollout> rollout = collect(stats);
      if (!rollout) {
        summary_.interrupted = true;
        break;
      }
      const double collect_s = seconds_since(collect_start);
      const auto update_start = Clock::now();
      const learn::PpoMetrics m = ppo_.update(*rollout, rng_);
      const double update_s = seconds_since(update_start);
      collect_seconds_ += collect_s;
      update_seconds_ += update_s;
      ++iterations_timed_;
      env_steps_ += static_cast<std::int64_t>(rounds_) * config_.envs;
      ++iteration_;
      apply_goal_range();
      end_iteration(stats, m, static_cast<double>(rounds_) * config_.envs / collect_s, update_s);
      progress.advance();
    }
    progress.finish();
    plot();
    summary_.epochs_done = iteration_;
    summary_.env_steps = env_steps_;
    summary_.updates = ppo_.updates();
    summary_.wall_time_s = wall_before_ + seconds_since(start_);
    summary_.best_eval_epoch = best_.epoch;
    summary_.best_eval_success = best_.success;
    if (iterations_timed_ > 0) {
      summary_.updates_per_s = iterations_timed_ / update_seconds_;
      summary_.env_steps_per_s = iterations_timed_ * static_cast<double>(rounds_) * config_.envs / collect_seconds_;
    }
    return summary_;
  }

 private:
  void begin_episode(std::size_t i, const Observation& obs) {
    inputs_[i]->begin(obs);
    rewards_[i]->begin(obs);
  }

  /// The curriculum's goal range for the coming iteration's new episodes.
  void apply_goal_range() {
    if (config_.goal_curriculum.epochs == 0) return;
    const auto [lo, hi] = goal_distance_range(config_.goal_curriculum, prototype_.config().min_goal_distance,
                                              prototype_.config().max_goal_distance, iteration_);
    envs_.set_goal_distance_range(lo, hi);
  }

  bool stop_requested() const { return options_.stop != nullptr && options_.stop->load(); }

  /// One iteration's rollout, or none when a stop was requested during it.
  std::optional<learn::Rollout> collect(IterationStats& stats) {
    const std::int64_t n = config_.envs, t_max = rounds_;
    const std::int64_t width = static_cast<std::int64_t>(shape_.signal_channels) * shape_.signal_length;
    const std::int64_t feats = shape_.feature_dim;
    learn::Rollout out;
    out.signal = torch::empty({t_max * n, width});
    out.features = torch::empty({t_max * n, feats});
    out.pre_tanh = torch::empty({t_max * n, 2});
    out.log_prob = torch::empty({t_max * n});
    torch::Tensor values = torch::empty({t_max, n}), rewards = torch::zeros({t_max, n});
    torch::Tensor terminal = torch::zeros({t_max, n}), ended = torch::zeros({t_max, n});
    torch::Tensor bootstrap = torch::zeros({t_max, n});  // V(final observation) of time-limited episodes
    float* signal = out.signal.data_ptr<float>();
    float* features = out.features.data_ptr<float>();
    const auto write_row = [&](std::int64_t row, const BaselineInputs& o) {
      o.write({signal + row * width, static_cast<std::size_t>(width)},
              {features + row * feats, static_cast<std::size_t>(feats)});
    };
    torch::Tensor next_signal = torch::empty({1, width}), next_features = torch::empty({1, feats});
    for (std::int64_t t = 0; t < t_max; ++t) {
      if (stop_requested()) return std::nullopt;
      for (std::int64_t i = 0; i < n; ++i) write_row(t * n + i, *inputs_[static_cast<std::size_t>(i)]);
      const learn::Ppo::Step step =
          ppo_.act(out.signal.narrow(0, t * n, n), out.features.narrow(0, t * n, n), false, rng_);
      out.pre_tanh.narrow(0, t * n, n).copy_(step.pre_tanh);
      out.log_prob.narrow(0, t * n, n).copy_(step.log_prob);
      values[t].copy_(step.value);
      const std::vector<StepResult> results = envs_.step(twists_from_actions(encoding_, step.action));
      for (std::size_t i = 0; i < results.size(); ++i) {
        const StepResult& r = results[i];
        const bool over = r.terminated || r.truncated;
        const double reward = rewards_[i]->reward(r, over ? nullptr : &envs_.env(static_cast<int>(i)));
        rewards[t][static_cast<std::int64_t>(i)] = reward;
        EpisodeTrack& track = tracks_[i];
        track.return_ += reward;
        ++track.length;
        if (!over) {
          inputs_[i]->observe(r.observation);
          continue;
        }
        terminal[t][static_cast<std::int64_t>(i)] = r.terminated ? 1.0 : 0.0;
        ended[t][static_cast<std::int64_t>(i)] = 1.0;
        if (!r.terminated) {  // the time limit: the state still has a future worth V
          const std::unique_ptr<BaselineInputs> final_inputs = inputs_[i]->clone();
          final_inputs->observe(envs_.final_observations()[i]);
          final_inputs->write({next_signal.data_ptr<float>(), static_cast<std::size_t>(width)},
                              {next_features.data_ptr<float>(), static_cast<std::size_t>(feats)});
          bootstrap[t][static_cast<std::int64_t>(i)] = ppo_.value(next_signal, next_features)[0];
        }
        ++stats.episodes;
        stats.successes += r.info.success ? 1 : 0;
        stats.crashes += r.info.crash ? 1 : 0;
        stats.return_sum += track.return_;
        stats.length_sum += track.length;
        track = EpisodeTrack{};
        begin_episode(i, r.observation);  // auto-reset: the next episode's first observation
      }
    }
    // V(s_{t+1}): the next row's value within an episode, the bootstrap where one ended.
    torch::Tensor next_values = torch::empty({t_max, n});
    if (t_max > 1) next_values.narrow(0, 0, t_max - 1).copy_(values.narrow(0, 1, t_max - 1));
    {
      torch::Tensor last_signal = torch::empty({n, width}), last_features = torch::empty({n, feats});
      for (std::int64_t i = 0; i < n; ++i) {
        inputs_[static_cast<std::size_t>(i)]->write(
            {last_signal.data_ptr<float>() + i * width, static_cast<std::size_t>(width)},
            {last_features.data_ptr<float>() + i * feats, static_cast<std::size_t>(feats)});
      }
      next_values[t_max - 1].copy_(ppo_.value(last_signal, last_features));
    }
    next_values = torch::where(ended > 0.5, bootstrap, next_values);
    auto [advantages, returns] = learn::generalised_advantages(rewards, values, next_values, terminal, ended,
                                                               config_.ppo.gamma, config_.ppo.gae_lambda);
    out.advantages = advantages.reshape({-1});
    out.returns = returns.reshape({-1});
    return out;
  }

  void end_iteration(const IterationStats& s, const learn::PpoMetrics& m, double env_steps_per_s, double update_s) {
    const nlohmann::json info = method_->policy_info();
    ppo_.save_policy(policy_file_, info);
    double eval_success = -1, eval_crash = -1;
    if (config_.eval_every > 0 && (iteration_ % config_.eval_every == 0 || iteration_ == config_.iterations)) {
      std::tie(eval_success, eval_crash) = evaluate(info);
    }
    const double wall = wall_before_ + seconds_since(start_);
    const auto optional = [](double v) { return v < 0 ? std::string() : fmt::format("{:.4f}", v); };
    rows_.push_back(fmt::format(
        "{},{},{},{:.4f},{:.1f},{:.4f},{:.4f},{:.5g},{:.5g},{:.4g},{:.4g},{:.4f},{:.4f},{:.1f},{:.2f},{},{},{:.1f}",
        iteration_, env_steps_, s.episodes, s.mean(s.return_sum), s.mean(s.length_sum), s.rate(s.successes),
        s.rate(s.crashes), m.policy_loss, m.value_loss, m.entropy, m.approx_kl, m.clip_fraction, m.explained_variance,
        env_steps_per_s, update_s, optional(eval_success), optional(eval_crash), wall));
    write_metrics();
    plot();
    checkpoints_.save([&](const RunCheckpoints::Generation& into) {
      ppo_.save(into.state, {{"iterations_done", iteration_},
                             {"env_steps", env_steps_},
                             {"wall_time_s", wall},
                             {"rng", rng_to_json(rng_)},
                             {"metrics_rows", rows_},
                             {"best", best_to_json(best_)},
                             {"config", config_.source}});
    });
    if (options_.progress) {
      fmt::print(stderr,
                 "\niteration {}: return {:.2f}, success {:.2f}, crash {:.2f}{}, entropy {:.2f}, kl {:.4f}, "
                 "explained variance {:.2f}, {:.0f} env steps/s, update {:.1f} s\n",
                 iteration_, s.mean(s.return_sum), s.rate(s.successes), s.rate(s.crashes),
                 eval_success >= 0 ? fmt::format(", eval success {:.2f}", eval_success) : "", m.entropy, m.approx_kl,
                 m.explained_variance, env_steps_per_s, update_s);
    }
  }

  std::pair<double, double> evaluate(const nlohmann::json& info) {
    auto policy = std::make_shared<const learn::Policy>(learn::Policy::load(policy_file_));
    const BaselineAgent agent(method_->name(), policy, method_->name() + ":" + policy_file_.string(), rays_);
    EvalOptions eo;
    eo.episodes = config_.eval_episodes;
    eo.seed = derive_seed(options_.seed, 4);  // the same episodes every time: comparable points on the curve
    eo.progress = false;
    const EvalSummary es = summarize(hrlnav::evaluate(scenario_, agent, eo));
    summary_.last_eval_success = es.success.value;
    if (best_.beaten_by(es.success.value, es.collision.value)) {
      best_ = {iteration_, es.success.value, es.collision.value};
      nlohmann::json best_info = info;
      best_info["evaluation"] = {{"iteration", best_.epoch},
                                 {"epoch", best_.epoch},
                                 {"success", best_.success},
                                 {"collision", best_.collision},
                                 {"episodes", config_.eval_episodes}};
      ppo_.save_policy(best_file_, best_info);
    }
    return {es.success.value, es.collision.value};
  }

  void resume() {
    const std::optional<RunCheckpoints::Generation> generation = checkpoints_.current();
    if (!generation) throw InputError((options_.out / "checkpoint").string(), "file", "nothing to resume from");
    const std::string source = generation->state.string();
    const nlohmann::json state = ppo_.load(generation->state);
    try {
      iteration_ = state.at("iterations_done").get<int>();
      env_steps_ = state.at("env_steps").get<std::int64_t>();
      wall_before_ = state.value("wall_time_s", 0.0);
      rows_ = state.at("metrics_rows").get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception&) {
      throw InputError(source, "state", "missing iterations_done, env_steps or metrics_rows");
    }
    if (iteration_ < 0) throw InputError(source, "state.iterations_done", "negative");
    rng_ = rng_from_json(state.value("rng", nlohmann::json()), source);
    best_ = best_from_json(state.value("best", nlohmann::json()), source);
    write_metrics();
  }

  void write_metrics() const {
    std::ostringstream csv;
    csv << kMetricsHeader << '\n';
    for (const std::string& row : rows_) csv << row << '\n';
    write_file_atomically(options_.out / "metrics.csv", csv.str());
  }

  void plot() const {
    std::vector<double> steps, success, crash, timeout, returns;
    for (const std::string& row : rows_) {
      std::vector<std::string> f;
      std::stringstream in(row);
      for (std::string item; std::getline(in, item, ',');) f.push_back(item);
      steps.push_back(std::stod(f.at(1)) / 1000.0);
      success.push_back(std::stod(f.at(5)));
      crash.push_back(std::stod(f.at(6)));
      timeout.push_back(std::stoi(f.at(2)) > 0 ? 1.0 - success.back() - crash.back() : 0.0);
      returns.push_back(std::stod(f.at(3)));
    }
    if (steps.size() < 2) return;
    plot_series(options_.out / "learning_curve.png", method_->name() + ": training episodes ending in each iteration",
                "environment steps (thousands)", steps, {"success", "crash", "time limit"}, {success, crash, timeout});
    plot_series(options_.out / "learning_returns.png", method_->name() + ": mean episode return per iteration",
                "environment steps (thousands)", steps, {"return"}, {returns});
  }

  const BaselineTrainingConfig& config_;
  const Scenario& scenario_;
  const TrainOptions& options_;
  torch::Device device_;
  RunCheckpoints checkpoints_;
  std::filesystem::path policy_file_, best_file_;
  NavEnv prototype_;
  int rays_;
  std::unique_ptr<BaselineMethod> method_;
  learn::ObservationShape shape_;
  ObservationEncoding encoding_;  ///< the action-to-command mapping
  learn::Ppo ppo_;
  Rng rng_;
  VecEnv envs_;
  std::vector<std::unique_ptr<BaselineInputs>> inputs_;
  std::vector<std::unique_ptr<BaselineReward>> rewards_;
  std::vector<EpisodeTrack> tracks_;
  int rounds_;

  int iteration_ = 0;
  std::int64_t env_steps_ = 0;
  double wall_before_ = 0;
  std::vector<std::string> rows_;
  BestEvaluation best_;
  TrainSummary summary_;
  Clock::time_point start_;
  double collect_seconds_ = 0, update_seconds_ = 0;
  int iterations_timed_ = 0;
};

}  // namespace

TrainSummary train_baseline(const BaselineTrainingConfig& config, const Scenario& scenario,
                            const TrainOptions& options) {
  if (options.link != nullptr) {
    throw std::runtime_error("the baselines train in one process: run train long|gring without an MPI launcher");
  }
  Scenario training = scenario;
  training.env.end_on_crash = true;  // a collision ends the episode, as in evaluation
  training.env.restore_pose_on_crash = true;
  BaselineRun run(config, training, options);
  return run.train();
}

}  // namespace hrlnav
