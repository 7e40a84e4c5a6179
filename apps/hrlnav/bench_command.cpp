// hrlnav bench sim|learn [--json]: headline speed figures of the simulator and the
// learning core, measured by the same Google Benchmark code as hrlnav_benchmarks.
#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hrlnav/learn/networks.hpp"
#include "learn_benchmarks.hpp"
#include "sim_benchmarks.hpp"
#include "skills_benchmarks.hpp"

namespace hrlnav::cli {

namespace {

/// Collects items/s and time per iteration of each benchmark run.
class CollectingReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred)
        throw std::runtime_error("benchmark " + run.benchmark_name() + " failed: " + run.error_message);
      const auto items = run.counters.find("items_per_second");
      if (items != run.counters.end()) items_per_s[run.benchmark_name()] = items->second.value;
      seconds_per_iter[run.benchmark_name()] =
          run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      const auto t = run.counters.find("threads");
      if (t != run.counters.end()) threads[run.benchmark_name()] = t->second.value;
      const auto b = run.counters.find("bytes_per_step");
      if (b != run.counters.end()) bytes_per_step[run.benchmark_name()] = b->second.value;
    }
  }
  std::map<std::string, double> items_per_s;
  std::map<std::string, double> seconds_per_iter;
  std::map<std::string, double> threads;         ///< the "threads" counter, by benchmark
  std::map<std::string, double> bytes_per_step;  ///< the "bytes_per_step" counter, by benchmark
};

/// Runs the registered benchmarks matching `filter` and returns their figures.
CollectingReporter run_benchmarks(double min_time, const std::string& filter) {
  std::string min_time_flag = fmt::format("--benchmark_min_time={}", min_time);
  std::string filter_flag = "--benchmark_filter=" + filter;
  std::vector<char*> argv{const_cast<char*>("hrlnav"), min_time_flag.data(), filter_flag.data()};
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return reporter;
}

void print_figures(const std::vector<std::pair<std::string, double>>& figures, bool json) {
  if (json) {
    nlohmann::json j;
    for (const auto& [name, value] : figures) j[name] = value;
    fmt::print("{}\n", j.dump(2));
  } else {
    for (const auto& [name, value] : figures) fmt::print("{:<28} {:>14.6g}\n", name, value);
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Measure speed");
  bench->require_subcommand(1);
  auto json = std::make_shared<bool>(false);
  auto min_time = std::make_shared<double>(0.5);
  auto* sim = bench->add_subcommand("sim", "Simulator: scan rays/s, reset time, steps/s, VecEnv scaling");
  sim->add_flag("--json", *json, "print JSON");
  sim->add_option("--min-time", *min_time, "seconds per benchmark")->capture_default_str();
  sim->callback([json, min_time] {
    hrlnav::bench::register_sim_benchmarks();
    const CollectingReporter reporter = run_benchmarks(*min_time, ".*");
    const auto& ips = reporter.items_per_s;
    const auto& spi = reporter.seconds_per_iter;
    const double vec1 = ips.at("vecenv/threads:1/real_time");
    const double vec2 = ips.at("vecenv/threads:2/real_time");
    std::vector<std::pair<std::string, double>> figures{
        {"scan_rays_per_s", ips.at("scan/indoor")},
        {"reset_ms_indoor", spi.at("reset/indoor") * 1e3},
        {"reset_ms_outdoor", spi.at("reset/outdoor") * 1e3},
        {"reset_ms_rooms", spi.at("reset/rooms") * 1e3},
        {"step_per_s", ips.at("step/humans:0")},
        {"step_per_s_humans_5", ips.at("step/humans:5")},
        {"step_per_s_humans_10", ips.at("step/humans:10")},
        {"step_per_s_humans_15", ips.at("step/humans:15")},
        {"step_per_s_humans_15_without_keep_out", ips.at("step_without_keep_out/humans:15")},
        {"step_per_s_humans_15_social_force", ips.at("step_social_force/humans:15")},
        {"vecenv_step_per_s_1thread", vec1},
        {"vecenv_step_per_s_2threads", vec2},
        {"vecenv_scaling_2threads", vec2 / vec1},
    };
    // The learned crowd, when a LONG policy is shipped (models/long.pt).
    if (ips.count("step_learned/humans:15") > 0)
      figures.emplace_back("step_per_s_humans_15_learned", ips.at("step_learned/humans:15"));
    print_figures(figures, *json);
  });
  auto* learn = bench->add_subcommand(
      "learn",
      "Learning core: SAC updates/s (paper network, batch 256; idle and beside a busy process), actor and replay");
  learn->add_flag("--json", *json, "print JSON");
  learn->add_option("--min-time", *min_time, "seconds per benchmark")->capture_default_str();
  learn->callback([json, min_time] {
    hrlnav::bench::register_learn_benchmarks();
    hrlnav::bench::register_skills_benchmarks();
    const CollectingReporter reporter = run_benchmarks(*min_time, ".*");
    const auto& spi = reporter.seconds_per_iter;
    const bool bf16_default = learn::native_precision() == learn::Precision::bfloat16;
    print_figures(
        {
            {"sac_updates_per_s_default",
             reporter.items_per_s.at(bf16_default ? "learn/sac_update_bf16/real_time" : "learn/sac_update/real_time")},
            {"default_precision_bfloat16", bf16_default ? 1.0 : 0.0},
            {"sac_updates_per_s", reporter.items_per_s.at("learn/sac_update/real_time")},
            {"sac_updates_per_s_bf16", reporter.items_per_s.at("learn/sac_update_bf16/real_time")},
            {"sac_updates_per_s_shared_encoder", reporter.items_per_s.at("learn/sac_update_shared/real_time")},
            {"sac_updates_per_s_shared_encoder_bf16",
             reporter.items_per_s.at("learn/sac_update_shared_bf16/real_time")},
            {"sac_updates_per_s_busy", reporter.items_per_s.at("learn/sac_update_busy/real_time")},
            {"busy_over_idle", reporter.items_per_s.at("learn/sac_update_busy/real_time") /
                                   reporter.items_per_s.at("learn/sac_update/real_time")},
            {"actor_forward_us_batch1", spi.at("learn/actor_forward_batch1/real_time") * 1e6},
            {"replay_sample_us_batch256", spi.at("learn/replay_sample_batch256/real_time") * 1e6},
            {"replay_sample_her_us_batch256", spi.at("skills/replay_sample_her_batch256/real_time") * 1e6},
            {"collected_steps_ingested_per_s", reporter.items_per_s.at("learn/transition_log_ingest_5000/real_time")},
            {"collected_bytes_per_step", reporter.bytes_per_step.at("learn/transition_log_ingest_5000/real_time")},
            {"torch_threads", reporter.threads.at("learn/sac_update/real_time")},
            {"busy_threads", reporter.threads.at("learn/sac_update_busy/real_time")},
        },
        *json);
  });
}

}  // namespace hrlnav::cli
