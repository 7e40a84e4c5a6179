#include "hrlnav/learn/networks.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <torch/torch.h>

namespace hrlnav::learn {

namespace {

int conv_length(int length, int kernel, int stride, int padding) {
  return (length + 2 * padding - kernel) / stride + 1;
}

void fill_uniform(torch::Tensor& t, double bound, Rng& rng) {
  std::vector<float> values(static_cast<std::size_t>(t.numel()));
  for (float& v : values) v = static_cast<float>(rng.uniform(-bound, bound));
  torch::NoGradGuard no_grad;
  t.copy_(torch::from_blob(values.data(), t.sizes(), torch::kFloat).to(t.device()));
}

}  // namespace

std::string to_string(Precision p) { return p == Precision::bfloat16 ? "bfloat16" : "float32"; }

Precision native_precision() {
  static const Precision native = __builtin_cpu_supports("avx512bf16") ? Precision::bfloat16 : Precision::float32;
  return native;
}

Precision parse_precision(const std::string& text) {
  if (text == "float32") return Precision::float32;
  if (text == "bfloat16") return Precision::bfloat16;
  if (text == "auto") return native_precision();
  throw std::invalid_argument("unknown precision '" + text + "' (float32, bfloat16 or auto)");
}

int encoder_output_size(int signal_length, int channels) {
  const int l1 = conv_length(signal_length, 5, 2, 1);
  const int l2 = conv_length(l1, 3, 2, 1);
  if (l1 < 1 || l2 < 1) {
    throw std::invalid_argument("signal length " + std::to_string(signal_length) + " is too short for the encoder");
  }
  return channels * l2;
}

std::int64_t parameter_count(int members, ObservationShape obs, int extra_dim, int out_dim, NetworkShape shape,
                             bool shared_encoder) {
  const std::int64_t c = shape.channels, h = shape.encoder_hidden, hidden = shape.hidden;
  const auto conv = [](std::int64_t length, int kernel) { return (length + 2 - kernel) / 2 + 1; };  // stride 2, pad 1
  const std::int64_t flat = c * conv(conv(obs.signal_length, 5), 3);
  const std::int64_t encoder = (c * obs.signal_channels * 5 + c) + (c * c * 3 + c) + (flat * h + h);
  const std::int64_t head = ((h + extra_dim) * hidden + hidden) + (hidden * out_dim + out_dim);
  return (shared_encoder ? 1 : members) * encoder + members * head;
}

EnsembleNetImpl::EnsembleNetImpl(int members, ObservationShape obs, int extra_dim, int out_dim, NetworkShape shape,
                                 bool shared_encoder)
    : members_(members), shared_encoder_(shared_encoder), obs_(obs), shape_(shape) {
  if (members < 1 || extra_dim < 0 || out_dim < 1 || obs.signal_channels < 1 || shape.channels < 1 ||
      shape.encoder_hidden < 1 || shape.hidden < 1) {
    throw std::invalid_argument("invalid network dimensions");
  }
  const int c = shape.channels, h = shape.encoder_hidden;
  const int flat = encoder_output_size(obs.signal_length, c);
  for (int k = 0; k < members; ++k) {
    const std::string m = "m" + std::to_string(k) + "_";
    Member p;
    if (k == 0 || !shared_encoder) {
      p.conv1_w = register_parameter(m + "conv1_w", torch::zeros({c, obs.signal_channels, 5}));
      p.conv1_b = register_parameter(m + "conv1_b", torch::zeros({c}));
      p.conv2_w = register_parameter(m + "conv2_w", torch::zeros({c, c, 3}));
      p.conv2_b = register_parameter(m + "conv2_b", torch::zeros({c}));
      p.enc_w = register_parameter(m + "enc_w", torch::zeros({flat, h}));
      p.enc_b = register_parameter(m + "enc_b", torch::zeros({h}));
    }
    p.hid_w = register_parameter(m + "hid_w", torch::zeros({h + extra_dim, shape.hidden}));
    p.hid_b = register_parameter(m + "hid_b", torch::zeros({shape.hidden}));
    p.out_w = register_parameter(m + "out_w", torch::zeros({shape.hidden, out_dim}));
    p.out_b = register_parameter(m + "out_b", torch::zeros({out_dim}));
    members_params_.push_back(p);
  }
  Rng rng(0);
  initialise(rng);
}

void EnsembleNetImpl::initialise(Rng& rng) {
  const auto bound = [](std::int64_t fan_in) { return 1.0 / std::sqrt(static_cast<double>(fan_in)); };
  for (Member& p : members_params_) {
    if (p.conv1_w.defined()) {
      fill_uniform(p.conv1_w, bound(5L * obs_.signal_channels), rng);
      fill_uniform(p.conv1_b, bound(5L * obs_.signal_channels), rng);
      fill_uniform(p.conv2_w, bound(3L * shape_.channels), rng);
      fill_uniform(p.conv2_b, bound(3L * shape_.channels), rng);
      fill_uniform(p.enc_w, bound(p.enc_w.size(0)), rng);
      fill_uniform(p.enc_b, bound(p.enc_w.size(0)), rng);
    }
    fill_uniform(p.hid_w, bound(p.hid_w.size(0)), rng);
    fill_uniform(p.hid_b, bound(p.hid_w.size(0)), rng);
    fill_uniform(p.out_w, 3e-3, rng);
    fill_uniform(p.out_b, 3e-3, rng);
  }
}

torch::Tensor EnsembleNetImpl::encode(const torch::Tensor& signal) const {
  // Every member has its own first convolution: a shared one with K*C channels,
  // sliced per member, costs more in the backward pass (zero-filled slice
  // gradients) than it saves. ReLUs are in place: these activations are
  // memory-bound on a CPU.
  namespace F = torch::nn::functional;
  const std::int64_t batch = signal.size(0);
  const auto options = [](const torch::Tensor& bias) { return F::Conv1dFuncOptions().bias(bias).stride(2).padding(1); };
  const bool bf16 = precision_ == Precision::bfloat16;
  // Casts are differentiable: the float32 weights get their gradients through them.
  const auto in = [bf16](const torch::Tensor& t) { return bf16 ? t.to(torch::kBFloat16) : t; };
  const torch::Tensor input = in(signal.view({batch, obs_.signal_channels, -1}));
  std::vector<torch::Tensor> encoded;
  for (const Member& p : members_params_) {
    if (!p.conv1_w.defined()) break;  // a shared encoder: member 0's serves all
    const torch::Tensor x1 = F::conv1d(input, in(p.conv1_w), options(in(p.conv1_b))).relu_();
    const torch::Tensor x2 = F::conv1d(x1, in(p.conv2_w), options(in(p.conv2_b))).relu_();
    encoded.push_back(torch::addmm(in(p.enc_b), x2.reshape({batch, -1}), in(p.enc_w)).relu_());
  }
  torch::Tensor out = torch::stack(encoded);
  if (bf16) out = out.to(torch::kFloat);
  return shared_encoder_ ? out.expand({members_, batch, out.size(2)}) : out;
}

void EnsembleNetImpl::copy_encoder_from(const EnsembleNetImpl& source, int member) {
  if (source.obs_.signal_length != obs_.signal_length || source.obs_.signal_channels != obs_.signal_channels ||
      source.shape_.channels != shape_.channels || source.shape_.encoder_hidden != shape_.encoder_hidden ||
      member < 0 || member >= source.members_) {
    throw std::invalid_argument("copy_encoder_from: different encoders");
  }
  torch::NoGradGuard no_grad;
  const Member& from = source.members_params_[static_cast<std::size_t>(source.shared_encoder_ ? 0 : member)];
  for (Member& p : members_params_) {
    if (!p.conv1_w.defined()) break;
    p.conv1_w.copy_(from.conv1_w);
    p.conv1_b.copy_(from.conv1_b);
    p.conv2_w.copy_(from.conv2_w);
    p.conv2_b.copy_(from.conv2_b);
    p.enc_w.copy_(from.enc_w);
    p.enc_b.copy_(from.enc_b);
  }
}

std::vector<torch::Tensor> EnsembleNetImpl::head_parameters() const {
  std::vector<torch::Tensor> out;
  for (const Member& p : members_params_) out.insert(out.end(), {p.hid_w, p.hid_b, p.out_w, p.out_b});
  return out;
}

void EnsembleNetImpl::freeze_encoder_in_bfloat16() {
  torch::NoGradGuard no_grad;
  for (Member& p : members_params_) {
    if (!p.conv1_w.defined()) break;
    for (torch::Tensor* t : {&p.conv1_w, &p.conv1_b, &p.conv2_w, &p.conv2_b, &p.enc_w, &p.enc_b}) {
      t->set_requires_grad(false);
      t->set_data(t->to(torch::kBFloat16));
    }
  }
  precision_ = Precision::bfloat16;
}

torch::Tensor EnsembleNetImpl::head(const torch::Tensor& encoded, const torch::Tensor& extra, bool frozen) const {
  const auto p = [frozen](const torch::Tensor& t) { return frozen ? t.detach() : t; };
  std::vector<torch::Tensor> out;
  for (int k = 0; k < members_; ++k) {
    const Member& m = members_params_[static_cast<std::size_t>(k)];
    const torch::Tensor joined = extra.numel() == 0 ? encoded[k] : torch::cat({encoded[k], extra}, 1);
    const torch::Tensor hidden = torch::relu(torch::addmm(p(m.hid_b), joined, p(m.hid_w)));
    out.push_back(torch::addmm(p(m.out_b), hidden, p(m.out_w)));
  }
  return torch::stack(out);
}

void copy_parameters(torch::nn::Module& target, const torch::nn::Module& source) {
  torch::NoGradGuard no_grad;
  const auto src = source.parameters();
  auto dst = target.parameters();
  if (src.size() != dst.size()) throw std::invalid_argument("copy_parameters: different architectures");
  for (std::size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
}

std::vector<std::uint8_t> parameter_bytes(const torch::nn::Module& module) {
  std::vector<std::uint8_t> out;
  for (const torch::Tensor& p : module.parameters()) {
    const torch::Tensor cpu = p.detach().to(torch::kCPU).contiguous();
    const auto* bytes = static_cast<const std::uint8_t*>(cpu.data_ptr());
    out.insert(out.end(), bytes, bytes + cpu.numel() * static_cast<std::int64_t>(cpu.element_size()));
  }
  return out;
}

void load_parameter_bytes(torch::nn::Module& module, std::span<const std::uint8_t> bytes) {
  torch::NoGradGuard no_grad;
  std::size_t at = 0;
  for (torch::Tensor& p : module.parameters()) {
    const auto n = static_cast<std::size_t>(p.numel()) * p.element_size();
    if (bytes.size() - at < n) throw std::invalid_argument("load_parameter_bytes: fewer bytes than parameters");
    torch::Tensor cpu = torch::empty(p.sizes(), p.options().device(torch::kCPU));
    std::memcpy(cpu.data_ptr(), bytes.data() + at, n);
    p.copy_(cpu);
    at += n;
  }
  if (at != bytes.size()) throw std::invalid_argument("load_parameter_bytes: more bytes than parameters");
}

std::string fingerprint(const torch::nn::Module& module) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const torch::Tensor& p : module.parameters()) {
    const torch::Tensor cpu = p.detach().to(torch::kCPU).contiguous();
    const auto* bytes = static_cast<const unsigned char*>(cpu.data_ptr());
    for (std::int64_t i = 0; i < cpu.numel() * static_cast<std::int64_t>(cpu.element_size()); ++i) {
      hash = (hash ^ bytes[i]) * 0x100000001b3ULL;
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  const auto src = source.parameters();
  auto dst = target.parameters();
  if (src.size() != dst.size()) throw std::invalid_argument("polyak_update: different architectures");
  for (std::size_t i = 0; i < src.size(); ++i) dst[i].mul_(1.0 - tau).add_(src[i], tau);
}

}  // namespace hrlnav::learn
