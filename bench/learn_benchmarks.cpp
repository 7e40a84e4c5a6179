#include "learn_benchmarks.hpp"

#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <torch/torch.h>

#include "hrlnav/learn/runtime.hpp"
#include "hrlnav/learn/sac.hpp"
#include "hrlnav/learn/transition_log.hpp"

namespace hrlnav::bench {

namespace {

using learn::ObservationShape;

constexpr ObservationShape kShape{512, 9};
constexpr int kActions = 2;

}  // namespace

learn::ReplayBuffer random_replay_buffer(int achieved_dim) {
  learn::ReplayBuffer buffer({kShape.signal_length, kShape.feature_dim, kActions, achieved_dim}, 20000, 8);
  Rng rng(1);
  std::vector<float> signal(kShape.signal_length), features(kShape.feature_dim), action(kActions),
      achieved(static_cast<std::size_t>(achieved_dim));
  const auto draw = [&] {
    for (float& v : signal) v = static_cast<float>(rng.uniform(-0.5, 0.5));
    for (float& v : features) v = static_cast<float>(rng.uniform(-0.5, 0.5));
    for (float& v : achieved) v = static_cast<float>(rng.uniform(0, 20));
    return learn::ObservationView{signal, features, achieved};
  };
  for (int s = 0; s < 8; ++s) {
    for (int t = 0; t < 2400; ++t) {
      if (t % 200 == 0) buffer.begin_episode(s, draw());
      for (float& v : action) v = static_cast<float>(rng.uniform(-1, 1));
      buffer.add_step(s, action, static_cast<float>(rng.uniform()), false, draw(), t % 200 == 199);
    }
  }
  return buffer;
}

void time_sac_updates(benchmark::State& state, const learn::ReplayBuffer& buffer, const learn::SacConfig& config,
                      const learn::GoalRelabelling* her) {
  learn::configure_runtime();
  learn::Sac sac(kShape, kActions, config, 1);
  Rng rng(2);
  for (int i = 0; i < 3; ++i) sac.update(buffer.sample(256, rng, her), rng);  // warm-up: allocator, oneDNN kernels
  for (auto _ : state) benchmark::DoNotOptimize(sac.update(buffer.sample(256, rng, her), rng));
  state.SetItemsProcessed(state.iterations());
  state.counters["threads"] = torch::get_num_threads();
}

namespace {

void sac_update(benchmark::State& state, learn::Precision precision, bool shared_encoder) {
  learn::SacConfig config;
  config.encoder_precision = precision;
  config.shared_encoder = shared_encoder;
  time_sac_updates(state, random_replay_buffer(0), config);
}

/// A process that keeps one core busy for as long as it lives (another user of the
/// machine: a build, a second training run).
class BusyProcess {
 public:
  BusyProcess() : pid_(::fork()) {
    if (pid_ == 0) {
      volatile unsigned long spin = 0;
      for (;;) spin = spin + 1;
    }
  }
  ~BusyProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  BusyProcess(const BusyProcess&) = delete;
  BusyProcess& operator=(const BusyProcess&) = delete;
  bool running() const noexcept { return pid_ > 0; }

 private:
  pid_t pid_;
};

/// The update while another process keeps a core busy, with the thread count the
/// training loop would choose (ThreadTuner; its probe runs before the timing).
void sac_update_busy(benchmark::State& state) {
  learn::configure_runtime();
  const int threads = torch::get_num_threads();
  const learn::ReplayBuffer buffer = random_replay_buffer(0);
  learn::Sac sac(kShape, kActions, {}, 1);
  Rng rng(2);
  for (int i = 0; i < 3; ++i) sac.update(buffer.sample(256, rng), rng);
  const BusyProcess busy;
  if (!busy.running()) {
    state.SkipWithError("cannot start the busy process");
    return;
  }
  learn::ThreadTuner tuner(threads);
  while (tuner.probing()) tuner.run([&] { return sac.update(buffer.sample(256, rng), rng); });
  for (auto _ : state) {
    tuner.before_unit();
    benchmark::DoNotOptimize(sac.update(buffer.sample(256, rng), rng));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["threads"] = tuner.chosen();
  torch::set_num_threads(threads);
}

void actor_forward_batch1(benchmark::State& state) {
  learn::configure_runtime();
  learn::Sac sac(kShape, kActions, {}, 1);
  Rng rng(3);
  const torch::Tensor signal = torch::rand({1, kShape.signal_length}) - 0.5;
  const torch::Tensor features = torch::rand({1, kShape.feature_dim}) - 0.5;
  for (auto _ : state) benchmark::DoNotOptimize(sac.act(signal, features, true, rng));
  state.SetItemsProcessed(state.iterations());
}

void replay_sample_batch256(benchmark::State& state) {
  const learn::ReplayBuffer buffer = random_replay_buffer(0);
  Rng rng(4);
  for (auto _ : state) benchmark::DoNotOptimize(buffer.sample(256, rng));
  state.SetItemsProcessed(state.iterations());
}

/// What a distributed run's learner does with a collector's epoch (5000 steps of 8
/// environments, the paper's layout): the collector's bytes read back and replayed into
/// the replay buffer. Items are steps; bytes_per_step is what each one costs the network.
void transition_log_ingest(benchmark::State& state) {
  const learn::ReplayLayout layout{kShape.signal_length, kShape.feature_dim, kActions, 0};
  learn::TransitionLog log(layout);
  Rng rng(6);
  std::vector<float> signal(kShape.signal_length), features(kShape.feature_dim), action(kActions);
  const auto draw = [&] {
    for (float& v : signal) v = static_cast<float>(rng.uniform(0, 6));
    for (float& v : features) v = static_cast<float>(rng.uniform(-0.5, 0.5));
    return learn::ObservationView{signal, features, {}};
  };
  constexpr int kSteps = 5000, kEnvs = 8;
  for (int s = 0; s < kEnvs; ++s) log.begin_episode(s, draw());
  for (int t = 0; t < kSteps / kEnvs; ++t) {
    for (int s = 0; s < kEnvs; ++s) {
      for (float& v : action) v = static_cast<float>(rng.uniform(-1, 1));
      const bool over = t % 200 == 199;
      log.add_step(s, action, static_cast<float>(rng.uniform()), false, draw(), over);
      if (over) log.begin_episode(s, draw());
    }
  }
  const std::vector<std::uint8_t> bytes = log.to_bytes();
  learn::ReplayBuffer buffer(layout, 100000, 2 * kEnvs);
  for (auto _ : state) {
    learn::TransitionLog::from_bytes(bytes, layout, "benchmark").replay_into(buffer, kEnvs);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * log.steps());
  state.counters["bytes_per_step"] = static_cast<double>(bytes.size()) / static_cast<double>(log.steps());
}

/// The update's dominant product: the encoder's dense layer (4096 -> 256) at batch
/// 256, forward, as LibTorch runs it (OpenBLAS in float32, oneDNN in bfloat16). One
/// update runs twelve products of this size (six forward: the actor on s and s', two
/// critics on s, two targets on s'; six backward: weight and input gradients of the
/// actor and the two critics), so 12 x its time bounds the update from below.
void dense_product(benchmark::State& state, torch::ScalarType type) {
  learn::configure_runtime();
  torch::manual_seed(5);
  const torch::Tensor x = (torch::rand({256, 4096}) - 0.5).to(type);
  const torch::Tensor w = (torch::rand({256, 4096}) - 0.5).to(type);
  const torch::Tensor b = torch::zeros({256}).to(type);
  for (int i = 0; i < 3; ++i) benchmark::DoNotOptimize(torch::addmm(b, x, w.t()));
  for (auto _ : state) benchmark::DoNotOptimize(torch::addmm(b, x, w.t()));
  state.SetItemsProcessed(state.iterations());
  state.counters["GFLOP/s"] = benchmark::Counter(
      2.0 * 256 * 4096 * 256 * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

void register_learn_benchmarks() {
  benchmark::RegisterBenchmark("learn/dense_256x4096x256", dense_product, torch::kFloat)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/dense_256x4096x256_bf16", dense_product, torch::kBFloat16)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/sac_update", sac_update, learn::Precision::float32, false)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/sac_update_bf16", sac_update, learn::Precision::bfloat16, false)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  // sac.shared_encoder: one encoder for the critics, read detached by the actor.
  benchmark::RegisterBenchmark("learn/sac_update_shared", sac_update, learn::Precision::float32, true)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/sac_update_shared_bf16", sac_update, learn::Precision::bfloat16, true)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/sac_update_busy", sac_update_busy)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("learn/actor_forward_batch1", actor_forward_batch1)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/transition_log_ingest_5000", transition_log_ingest)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("learn/replay_sample_batch256", replay_sample_batch256)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

}  // namespace hrlnav::bench
