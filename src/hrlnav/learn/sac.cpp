#include "hrlnav/learn/sac.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/learn/adam.hpp"
#include "hrlnav/learn/archive_io.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/learn/tanh_gaussian.hpp"

namespace hrlnav::learn {

std::pair<torch::Tensor, torch::Tensor> split_actor_output(const torch::Tensor& out, int action_dim, double log_std_min,
                                                           double log_std_max) {
  return {out.narrow(-1, 0, action_dim), out.narrow(-1, action_dim, action_dim).clamp(log_std_min, log_std_max)};
}

Sac::Sac(ObservationShape obs, int action_dim, SacConfig config, std::uint64_t seed, torch::Device device)
    : obs_(obs),
      action_dim_(action_dim),
      config_(config),
      target_entropy_(config.target_entropy.value_or(-static_cast<double>(action_dim))),
      device_(device),
      actor_(1, obs, obs.feature_dim, 2 * action_dim, config.network),
      critic_(2, obs, obs.feature_dim + action_dim, 1, config.network, config.shared_encoder),
      target_critic_(2, obs, obs.feature_dim + action_dim, 1, config.network, config.shared_encoder) {
  const auto require = [](bool ok, const char* field, const char* rule) {
    if (!ok) throw std::invalid_argument(std::string("SAC: ") + field + " must be " + rule);
  };
  require(config.batch_size >= 1, "batch_size", ">= 1");
  require(config.gamma >= 0 && config.gamma <= 1, "gamma", "in [0, 1]");
  require(config.tau > 0 && config.tau <= 1, "tau", "in (0, 1]");
  require(config.initial_alpha > 0, "initial_alpha", "> 0");
  require(config.anchor_weight >= 0, "anchor_weight", ">= 0");
  require(config.anchor_decay_updates >= 0, "anchor_decay_updates", ">= 0");
  require(config.n_step >= 1 && config.n_step <= 1000, "n_step", "in [1, 1000]");
  Rng rng(seed);
  actor_->initialise(rng);
  critic_->initialise(rng);
  for (EnsembleNet* net : {&actor_, &critic_, &target_critic_}) {
    (*net)->set_encoder_precision(config.encoder_precision);
    (*net)->to(device);
  }
  copy_parameters(*target_critic_, *critic_);
  for (auto& p : target_critic_->parameters()) p.set_requires_grad(false);
  sync_actor_encoder();
  log_alpha_ =
      torch::full({1}, std::log(config.initial_alpha), torch::TensorOptions().device(device)).set_requires_grad(true);
  // With a shared encoder the actor learns only its head; its encoder follows the critics'.
  actor_optim_ = std::make_unique<torch::optim::Adam>(
      make_adam(config.shared_encoder ? actor_->head_parameters() : actor_->parameters(), config.actor_lr));
  critic_optim_ = std::make_unique<torch::optim::Adam>(make_adam(critic_->parameters(), config.critic_lr));
  alpha_optim_ = std::make_unique<torch::optim::Adam>(make_adam({log_alpha_}, config.alpha_lr));
}

double Sac::alpha() const { return std::exp(log_alpha_.item<double>()); }

void Sac::sync_actor_encoder() {
  if (config_.shared_encoder) actor_->copy_encoder_from(*critic_);
}

torch::Tensor Sac::noise(std::int64_t rows, Rng& rng) const {
  std::vector<float> values(static_cast<std::size_t>(rows * action_dim_));
  for (float& v : values) v = static_cast<float>(rng.normal());
  return torch::from_blob(values.data(), {rows, action_dim_}, torch::kFloat).clone().to(device_);
}

torch::Tensor Sac::act(const torch::Tensor& signal, const torch::Tensor& features, bool deterministic, Rng& rng) const {
  torch::NoGradGuard no_grad;
  const torch::Tensor out = actor_->forward(signal.to(device_), features.to(device_)).squeeze(0);
  auto [mean, log_std] = split_actor_output(out, action_dim_, config_.log_std_min, config_.log_std_max);
  if (deterministic) return torch::tanh(mean).to(torch::kCPU);
  return sample_tanh_gaussian(mean, log_std, noise(mean.size(0), rng)).action.to(torch::kCPU);
}

UpdateMetrics Sac::update(const TransitionBatch& host_batch, Rng& rng, bool train_actor) {
  const TransitionBatch b = host_batch.to(device_);
  const std::int64_t n = b.reward.size(0);
  const torch::Tensor alpha = log_alpha_.exp().detach();

  // Bootstrapped target, without gradients.
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor out = actor_->forward(b.next_signal, b.next_features).squeeze(0);
    auto [mean, log_std] = split_actor_output(out, action_dim_, config_.log_std_min, config_.log_std_max);
    const SquashedSample next = sample_tanh_gaussian(mean, log_std, noise(n, rng));
    const torch::Tensor q_next = std::get<0>(
        target_critic_->forward(b.next_signal, torch::cat({b.next_features, next.action}, 1)).squeeze(2).min(0));
    // Multi-step samples carry their own discount (gamma^k); the entropy of the steps
    // inside them is left out, as is usual for n-step SAC.
    const torch::Tensor bootstrap = (1.0 - b.terminal) * (q_next - alpha * next.log_prob);
    target = b.reward + (b.discount.defined() ? b.discount * bootstrap : config_.gamma * bootstrap);
  }

  // Critics: each encoder runs once; the policy loss reuses the encodings, detached.
  const torch::Tensor encoded = critic_->encode(b.signal);
  const torch::Tensor q = critic_->head(encoded, torch::cat({b.features, b.action}, 1)).squeeze(2);  // [2, B]
  const torch::Tensor critic_loss = (q - target.unsqueeze(0)).pow(2).mean(1).sum();
  UpdateMetrics m;
  m.alpha = alpha.item<double>();
  if (!train_actor) {
    critic_optim_->zero_grad();
    critic_loss.backward();
    critic_optim_->step();
    polyak_update(*target_critic_, *critic_, config_.tau);
    sync_actor_encoder();
    ++updates_;
    m.critic_loss = critic_loss.item<double>();
    m.q_mean = q.mean().item<double>();
    return m;
  }

  // Policy: gradients reach the actor only (frozen critic head, detached encoding). A
  // shared encoder's output serves the actor's head too (its own encoder is a copy).
  const torch::Tensor out = (config_.shared_encoder ? actor_->head(encoded.detach().narrow(0, 0, 1), b.features)
                                                    : actor_->forward(b.signal, b.features))
                                .squeeze(0);
  auto [mean, log_std] = split_actor_output(out, action_dim_, config_.log_std_min, config_.log_std_max);
  const SquashedSample pi = sample_tanh_gaussian(mean, log_std, noise(n, rng));
  const torch::Tensor q_pi =
      std::get<0>(critic_->head(encoded.detach(), torch::cat({b.features, pi.action}, 1), true).squeeze(2).min(0));
  torch::Tensor anchor_loss = torch::zeros({}, q_pi.options());
  const double anchor_weight = current_anchor_weight();
  if (!anchor_.is_empty() && anchor_weight > 0.0) {
    torch::Tensor anchor_action;
    {
      torch::NoGradGuard no_grad;
      anchor_action = torch::tanh(split_actor_output(anchor_->forward(b.signal, b.features).squeeze(0), action_dim_,
                                                     config_.log_std_min, config_.log_std_max)
                                      .first);
    }
    anchor_loss = anchor_weight * q_pi.abs().mean().detach() * (torch::tanh(mean) - anchor_action).pow(2).sum(1).mean();
  }
  const torch::Tensor actor_loss = (alpha * pi.log_prob - q_pi).mean() + anchor_loss;
  const torch::Tensor alpha_loss = config_.auto_entropy
                                       ? -(log_alpha_ * (pi.log_prob.detach() + target_entropy_)).mean()
                                       : torch::zeros({}, log_alpha_.options());

  actor_optim_->zero_grad();
  critic_optim_->zero_grad();
  alpha_optim_->zero_grad();
  (critic_loss + actor_loss + alpha_loss).backward();
  critic_optim_->step();
  actor_optim_->step();
  if (config_.auto_entropy) alpha_optim_->step();
  polyak_update(*target_critic_, *critic_, config_.tau);
  sync_actor_encoder();
  ++updates_;
  ++actor_updates_;

  m.critic_loss = critic_loss.item<double>();
  m.actor_loss = actor_loss.item<double>();
  m.alpha_loss = alpha_loss.item<double>();
  m.anchor_loss = anchor_loss.item<double>();
  m.q_mean = q.mean().item<double>();
  m.log_prob_mean = pi.log_prob.mean().item<double>();
  const torch::Tensor means = mean.detach();
  m.pre_tanh_abs_mean = means.abs().mean().item<double>();
  m.saturated_share = (torch::tanh(means).abs() > 0.98).to(torch::kFloat).mean().item<double>();
  return m;
}

nlohmann::json Sac::header() const {
  return actor_header(obs_, action_dim_, config_.network, config_.log_std_min, config_.log_std_max);
}

nlohmann::json Sac::checkpoint_header() const {
  nlohmann::json head = header();
  // Written only where it is set, so that checkpoints of the paper's networks stay as they were.
  if (config_.shared_encoder) head["shared_encoder"] = true;
  return head;
}

void Sac::save(const std::filesystem::path& path, const nlohmann::json& state) const {
  torch::serialize::OutputArchive archive = begin_archive(checkpoint_header(), "training", state);
  write_sub(archive, "actor", *actor_);
  write_sub(archive, "critic", *critic_);
  write_sub(archive, "target_critic", *target_critic_);
  if (!anchor_.is_empty()) write_sub(archive, "anchor", *anchor_);
  write_sub(archive, "actor_optim", *actor_optim_);
  write_sub(archive, "critic_optim", *critic_optim_);
  write_sub(archive, "alpha_optim", *alpha_optim_);
  archive.write("log_alpha", log_alpha_.detach());
  archive.write("updates", c10::IValue(updates_));
  archive.write("actor_updates", c10::IValue(actor_updates_));
  save_archive_atomically(archive, path);
}

nlohmann::json Sac::open_same_architecture(torch::serialize::InputArchive& archive, const std::filesystem::path& path,
                                           const nlohmann::json& expected) const {
  const std::string source = path.string();
  open_archive(archive, path, device_);
  nlohmann::json head = read_json(archive, "header", source);
  for (const auto& [field, value] : expected.items()) expect_header(head, field, value, source);
  return head;
}

nlohmann::json Sac::load(const std::filesystem::path& path) {
  const std::string source = path.string();
  torch::serialize::InputArchive archive;
  const nlohmann::json head = open_same_architecture(archive, path, checkpoint_header());
  expect_header(head, "kind", "training", source);
  if (!config_.shared_encoder && head.contains("shared_encoder")) {
    throw InputError(source, "shared_encoder", "the checkpoint's critics share an encoder; this run's do not");
  }
  nlohmann::json state = read_json(archive, "state", source);
  load_module(*actor_, archive, "actor", source);
  load_module(*critic_, archive, "critic", source);
  load_module(*target_critic_, archive, "target_critic", source);
  torch::serialize::InputArchive anchor;
  if (archive.try_read("anchor", anchor)) {
    make_anchor();
    load_module(*anchor_, archive, "anchor", source);
  } else {
    anchor_ = nullptr;
  }
  load_adam(*actor_optim_, archive, "actor_optim", source);
  load_adam(*critic_optim_, archive, "critic_optim", source);
  load_adam(*alpha_optim_, archive, "alpha_optim", source);
  torch::Tensor log_alpha;
  c10::IValue updates, actor_updates;
  bool has_actor_updates = false;
  try {
    if (!archive.try_read("log_alpha", log_alpha) || log_alpha.numel() != 1)
      throw InputError(source, "log_alpha", "missing");
    if (!archive.try_read("updates", updates) || !updates.isInt()) throw InputError(source, "updates", "missing");
    has_actor_updates = archive.try_read("actor_updates", actor_updates) && actor_updates.isInt();
  } catch (const c10::Error&) {
    throw InputError(source, "log_alpha", "unreadable");
  }
  {
    torch::NoGradGuard no_grad;
    log_alpha_.copy_(log_alpha.reshape({1}));
  }
  sync_actor_encoder();
  updates_ = updates.toInt();
  // Checkpoints from before the count was kept had trained the actor in every update.
  actor_updates_ = has_actor_updates ? actor_updates.toInt() : updates_;
  return state;
}

nlohmann::json Sac::load_actor(const std::filesystem::path& path) {
  const std::string source = path.string();
  torch::serialize::InputArchive archive;
  const nlohmann::json head = open_same_architecture(archive, path, header());
  nlohmann::json info = read_policy_info(archive, head, source);
  load_module(*actor_, archive, "actor", source);
  if (config_.shared_encoder) {  // the critics start from the policy's encoder, the one its head reads
    critic_->copy_encoder_from(*actor_);
    target_critic_->copy_encoder_from(*actor_);
  }
  if (config_.anchor_weight > 0.0) {
    make_anchor();
    copy_parameters(*anchor_, *actor_);
  }
  return info;
}

double Sac::current_anchor_weight() const noexcept {
  if (config_.anchor_decay_updates <= 0) return config_.anchor_weight;
  const double left = 1.0 - static_cast<double>(actor_updates_) / static_cast<double>(config_.anchor_decay_updates);
  return config_.anchor_weight * std::max(0.0, left);
}

void Sac::make_anchor() {
  anchor_ = EnsembleNet(1, obs_, obs_.feature_dim, 2 * action_dim_, config_.network);
  anchor_->set_encoder_precision(config_.encoder_precision);
  anchor_->to(device_);
  for (auto& p : anchor_->parameters()) p.set_requires_grad(false);
}

void Sac::save_policy(const std::filesystem::path& path, const nlohmann::json& info) const {
  torch::serialize::OutputArchive archive = begin_archive(header(), "policy", info);
  write_sub(archive, "actor", *actor_);
  save_archive_atomically(archive, path);
}

}  // namespace hrlnav::learn
