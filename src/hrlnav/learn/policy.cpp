#include "hrlnav/learn/policy.hpp"

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/learn/archive_io.hpp"
#include "hrlnav/learn/sac.hpp"

namespace hrlnav::learn {

namespace {

int positive_int(const nlohmann::json& header, const std::string& field, const std::string& source) {
  if (!header.contains(field) || !header.at(field).is_number_integer() || header.at(field).get<int>() < 1) {
    throw InputError(source, field, "missing or not a positive integer");
  }
  return header.at(field).get<int>();
}

double number(const nlohmann::json& header, const std::string& field, const std::string& source) {
  if (!header.contains(field) || !header.at(field).is_number()) throw InputError(source, field, "missing or not a number");
  return header.at(field).get<double>();
}

}  // namespace

Policy::Policy(EnsembleNet actor, int action_dim, double log_std_min, double log_std_max, nlohmann::json info,
               std::string source, torch::Device device)
    : actor_(std::move(actor)),
      action_dim_(action_dim),
      log_std_min_(log_std_min),
      log_std_max_(log_std_max),
      info_(std::move(info)),
      source_(std::move(source)),
      device_(device) {}

Policy Policy::load(const std::filesystem::path& path, torch::Device device) {
  const std::string source = path.string();
  torch::serialize::InputArchive archive;
  open_archive(archive, path, device);
  const nlohmann::json head = read_json(archive, "header", source);
  expect_header(head, "format", "hrlnav-sac", source);
  expect_header(head, "version", 1, source);
  ObservationShape obs{positive_int(head, "signal_length", source), positive_int(head, "feature_dim", source)};
  NetworkShape shape{positive_int(head, "channels", source), positive_int(head, "encoder_hidden", source),
                     positive_int(head, "hidden", source)};
  const int action_dim = positive_int(head, "action_dim", source);
  nlohmann::json info = read_policy_info(archive, head, source);
  EnsembleNet actor = [&] {
    try {
      return EnsembleNet(1, obs, obs.feature_dim, 2 * action_dim, shape);
    } catch (const std::invalid_argument& e) {
      throw InputError(source, "header", e.what());
    }
  }();
  actor->to(device);
  load_module(*actor, archive, "actor", source);
  actor->eval();
  for (auto& p : actor->parameters()) p.set_requires_grad(false);
  return Policy(std::move(actor), action_dim, number(head, "log_std_min", source), number(head, "log_std_max", source),
                std::move(info), source, device);
}

torch::Tensor Policy::act(const torch::Tensor& signal, const torch::Tensor& features) const {
  torch::NoGradGuard no_grad;
  const torch::Tensor out = actor_->forward(signal.to(device_), features.to(device_)).squeeze(0);
  return torch::tanh(split_actor_output(out, action_dim_, log_std_min_, log_std_max_).first).to(torch::kCPU);
}

std::string Policy::fingerprint() const { return learn::fingerprint(*actor_); }

}  // namespace hrlnav::learn
