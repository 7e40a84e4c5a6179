#include "hrlnav/skills/experience_collection.hpp"

#include <optional>

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"

namespace hrlnav {

namespace {

nlohmann::json range_to_json(const std::optional<std::pair<double, double>>& r) {
  return r ? nlohmann::json::array({r->first, r->second}) : nlohmann::json(nullptr);
}

std::optional<std::pair<double, double>> range_from_json(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return std::pair{j.at(0).get<double>(), j.at(1).get<double>()};
}

}  // namespace

ExperienceCollection::ExperienceCollection(TrainingTask& task, const NavEnv& prototype, int envs, int threads)
    : task_(task),
      rays_(prototype.config().lidar.rays),
      features_n_(task.feature_dim()),
      achieved_n_(task.achieved_dim()),
      actions_n_(task.action_dim()),
      envs_(prototype, envs, {threads, true}),
      tracks_(static_cast<std::size_t>(envs)),
      signal_(static_cast<std::size_t>(envs) * static_cast<std::size_t>(rays_)),
      features_(static_cast<std::size_t>(envs) * static_cast<std::size_t>(features_n_)),
      achieved_(static_cast<std::size_t>(envs) * static_cast<std::size_t>(achieved_n_)) {}

std::span<float> ExperienceCollection::signal_of(std::size_t i) {
  return {signal_.data() + i * rays_, static_cast<std::size_t>(rays_)};
}
std::span<float> ExperienceCollection::features_of(std::size_t i) {
  return {features_.data() + i * features_n_, static_cast<std::size_t>(features_n_)};
}
std::span<float> ExperienceCollection::achieved_of(std::size_t i) {
  return {achieved_.data() + i * achieved_n_, static_cast<std::size_t>(achieved_n_)};
}
learn::ObservationView ExperienceCollection::view(std::size_t i) {
  return {signal_of(i), features_of(i), achieved_of(i)};
}

void ExperienceCollection::encode(std::size_t i, const Observation& o, const Pose2& pose) {
  task_.encoding().encode_scan(o, signal_of(i));
  task_.encode(static_cast<int>(i), o, pose, features_of(i), achieved_of(i));
}

torch::Tensor ExperienceCollection::signal() {
  return torch::from_blob(signal_.data(), {size(), rays_}, torch::kFloat);
}
torch::Tensor ExperienceCollection::features() {
  return torch::from_blob(features_.data(), {size(), features_n_}, torch::kFloat);
}

void ExperienceCollection::start(std::uint64_t seed, Rng& rng, learn::TransitionSink& sink) {
  const std::vector<Observation> first = envs_.reset(seed);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    task_.begin_episode(static_cast<int>(i), rng);
    tracks_[i] = Track{};
    encode(i, first[i], envs_.env(static_cast<int>(i)).pose());
    sink.begin_episode(static_cast<int>(i), view(i));
  }
}

nlohmann::json ExperienceCollection::to_json() const {
  nlohmann::json slots = nlohmann::json::array();
  const std::vector<VecEnvSlotState> states = envs_.slot_states();
  for (std::size_t i = 0; i < states.size(); ++i) {
    nlohmann::json commands = nlohmann::json::array();
    for (const Twist& c : tracks_[i].commands) commands.push_back({c.v, c.w});
    slots.push_back({{"episode", states[i].episode},
                     {"active_range", range_to_json(states[i].active_range)},
                     {"next_range", range_to_json(states[i].next_range)},
                     {"commands", std::move(commands)},
                     {"return", tracks_[i].return_},
                     {"length", tracks_[i].length},
                     {"crashed", tracks_[i].crashed},
                     {"task", task_.episode_state(static_cast<int>(i))}});
  }
  return {{"seed", envs_.seed()}, {"slots", std::move(slots)}};
}

void ExperienceCollection::restore(const nlohmann::json& j, const std::string& source) {
  std::vector<VecEnvSlotState> states;
  std::vector<std::vector<Twist>> commands;
  try {
    const nlohmann::json& slots = j.at("slots");
    if (slots.size() != tracks_.size()) {
      throw InputError(
          source, "state.envs.slots",
          "has " + std::to_string(slots.size()) + " environments, this run " + std::to_string(tracks_.size()));
    }
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const nlohmann::json& s = slots[i];
      states.push_back({s.at("episode").get<std::uint64_t>(), range_from_json(s.at("active_range")),
                        range_from_json(s.at("next_range"))});
      std::vector<Twist> taken;
      for (const auto& c : s.at("commands")) taken.push_back({c.at(0).get<double>(), c.at(1).get<double>()});
      commands.push_back(std::move(taken));
      tracks_[i].return_ = s.at("return").get<double>();
      tracks_[i].length = s.at("length").get<int>();
      tracks_[i].crashed = s.value("crashed", false);
      task_.restore_episode_state(static_cast<int>(i), s.at("task"), source);
    }
    const std::uint64_t seed = j.at("seed").get<std::uint64_t>();
    const std::vector<Observation> now = envs_.restore(seed, states, commands);
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      tracks_[i].commands = std::move(commands[i]);
      encode(i, now[i], envs_.env(static_cast<int>(i)).pose());
    }
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.envs", "missing or malformed");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e) != nullptr) throw;
    throw InputError(source, "state.envs", e.what());
  }
}

void ExperienceCollection::step(const torch::Tensor& actions, Rng& rng, learn::TransitionSink& sink,
                                EpochStats& stats) {
  const torch::Tensor s = signal(), f = features();
  const std::vector<Twist> commands = task_.commands(actions, s, f);
  const std::vector<StepResult> results = envs_.step(commands);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const StepResult& r = results[i];
    Track& track = tracks_[i];
    const double reward = task_.reward(static_cast<int>(i), r);
    const bool over = r.terminated || r.truncated;
    if (over) {
      encode(i, envs_.final_observations()[i], envs_.final_poses()[i]);
    } else {
      encode(i, r.observation, envs_.env(static_cast<int>(i)).pose());
    }
    const std::span<const float> action(actions.data_ptr<float>() + static_cast<std::int64_t>(i) * actions_n_,
                                        static_cast<std::size_t>(actions_n_));
    sink.add_step(static_cast<int>(i), action, static_cast<float>(reward), task_.terminal(r), view(i), over);
    track.return_ += reward;
    ++track.length;
    track.crashed = track.crashed || r.info.crash;
    track.commands.push_back(commands[i]);
    if (over) {
      stats.add_episode(track.return_, track.length, r.info.success, track.crashed);
      track = Track{};
      task_.begin_episode(static_cast<int>(i), rng);
      encode(i, r.observation, envs_.env(static_cast<int>(i)).pose());
      sink.begin_episode(static_cast<int>(i), view(i));
    }
  }
}

}  // namespace hrlnav
