#include "hrlnav/learn/policy.hpp"

#include <cmath>
#include <cstdint>

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/learn/archive_io.hpp"
#include "hrlnav/learn/sac.hpp"

namespace hrlnav::learn {

namespace {

int bounded_int(const nlohmann::json& header, const std::string& field, int max, const std::string& source) {
  if (!header.contains(field) || !header.at(field).is_number_integer() || header.at(field).get<std::int64_t>() < 1 ||
      header.at(field).get<std::int64_t>() > max) {
    throw InputError(source, field, "missing or not an integer in 1-" + std::to_string(max));
  }
  return header.at(field).get<int>();
}

double finite_number(const nlohmann::json& header, const std::string& field, const std::string& source) {
  if (!header.contains(field) || !header.at(field).is_number() || !std::isfinite(header.at(field).get<double>())) {
    throw InputError(source, field, "missing or not a finite number");
  }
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
      device_(device),
      fingerprint_(learn::fingerprint(*actor_)) {}

nlohmann::json actor_header(ObservationShape obs, int action_dim, NetworkShape shape, double log_std_min,
                            double log_std_max) {
  nlohmann::json header = {{"format", "hrlnav-sac"},
                           {"version", 1},
                           {"signal_length", obs.signal_length},
                           {"feature_dim", obs.feature_dim},
                           {"action_dim", action_dim},
                           {"channels", shape.channels},
                           {"encoder_hidden", shape.encoder_hidden},
                           {"hidden", shape.hidden},
                           {"log_std_min", log_std_min},
                           {"log_std_max", log_std_max}};
  // Written only where it is not 1, so that files of one-scan networks stay as they were.
  if (obs.signal_channels != 1) header["signal_channels"] = obs.signal_channels;
  return header;
}

Policy Policy::load(const std::filesystem::path& path, torch::Device device, Precision encoder) {
  const std::string source = path.string();
  torch::serialize::InputArchive archive;
  open_archive(archive, path, device);
  const nlohmann::json head = read_json(archive, "header", source);
  expect_header(head, "format", "hrlnav-sac", source);
  expect_header(head, "version", 1, source);
  // Each dimension within what any LiDAR network needs; together they must fit the file
  // (float32 weights), so that a forged header cannot drive a huge allocation.
  const ObservationShape obs{bounded_int(head, "signal_length", 1 << 16, source),
                             bounded_int(head, "feature_dim", 1 << 12, source),
                             head.contains("signal_channels") ? bounded_int(head, "signal_channels", 64, source) : 1};
  const NetworkShape shape{bounded_int(head, "channels", 1 << 10, source),
                           bounded_int(head, "encoder_hidden", 1 << 16, source),
                           bounded_int(head, "hidden", 1 << 16, source)};
  const int action_dim = bounded_int(head, "action_dim", 1 << 8, source);
  const std::int64_t parameters = parameter_count(1, obs, obs.feature_dim, 2 * action_dim, shape);
  const auto file_bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  if (parameters > file_bytes / 4) {
    throw InputError(source, "header",
                     "declares an actor of " + std::to_string(parameters) + " weights, more than the file's " +
                         std::to_string(file_bytes) + " bytes hold");
  }
  const double log_std_min = finite_number(head, "log_std_min", source);
  const double log_std_max = finite_number(head, "log_std_max", source);
  if (!(log_std_min < log_std_max)) throw InputError(source, "log_std_min", "must be below log_std_max");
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
  Policy policy(std::move(actor), action_dim, log_std_min, log_std_max, std::move(info), source, device);
  if (encoder == Precision::bfloat16) policy.actor_->freeze_encoder_in_bfloat16();
  return policy;
}

torch::Tensor Policy::act(const torch::Tensor& signal, const torch::Tensor& features) const {
  torch::NoGradGuard no_grad;
  const torch::Tensor out = actor_->forward(signal.to(device_), features.to(device_)).squeeze(0);
  return torch::tanh(split_actor_output(out, action_dim_, log_std_min_, log_std_max_).first).to(torch::kCPU);
}

}  // namespace hrlnav::learn
