// Stand-alone Google Benchmark binary for all hrlnav benchmarks.
#include <benchmark/benchmark.h>

#include "agent_benchmarks.hpp"
#include "learn_benchmarks.hpp"
#include "sim_benchmarks.hpp"
#include "skills_benchmarks.hpp"

int main(int argc, char** argv) {
  hrlnav::bench::register_sim_benchmarks();
  hrlnav::bench::register_agent_benchmarks();
  hrlnav::bench::register_learn_benchmarks();
  hrlnav::bench::register_skills_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
