// tick_bench: cost of augtask's fixed-time tick, its parts, the KDL and Eigen baselines, message
// authentication and the open experiments (bench/tick_bench.h lists the files).
//
// Usage: tick_bench [Google Benchmark flags]. Unless told otherwise it repeats every benchmark
// 5 times in random order (--benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
// --benchmark_min_warmup_time=0.1), so that a slow spell of this shared machine spreads over
// many benchmarks instead of spoiling every repetition of one. The figures and the issue's
// targets (PASS/MISS) come from the JSON output:
//   tick_bench --benchmark_out=tick.json --benchmark_out_format=json && bench/summary.py tick.json

#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "bench/tick_bench.h"

int main(int argc, char** argv) {
  using augtask::bench::Cases;

  std::vector<std::string> defaults = {"--benchmark_repetitions=5",
                                       "--benchmark_enable_random_interleaving=true",
                                       "--benchmark_min_warmup_time=0.1"};
  std::vector<char*> args(argv, argv + argc);
  for (std::string& flag : defaults) {
    const std::string key = flag.substr(0, flag.find('='));
    bool given = false;
    for (int i = 1; i < argc; ++i) {
      given = given || std::strncmp(argv[i], key.c_str(), key.size()) == 0;
    }
    if (!given) args.push_back(flag.data());
  }
  int args_count = static_cast<int>(args.size());
  benchmark::Initialize(&args_count, args.data());
  if (benchmark::ReportUnrecognizedArguments(args_count, args.data())) return 1;

  // Set-up (throws on a broken scenario or URDF: report and stop).
  std::unique_ptr<Cases> cases;
  try {
    cases = augtask::bench::MakeCases();
    augtask::bench::RegisterTickBenchmarks(cases.get());
    augtask::bench::RegisterBaselineBenchmarks(cases.get());
    augtask::bench::RegisterMessageAuthBenchmarks();
    augtask::bench::RegisterExperimentBenchmarks(cases.get());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tick_bench: set-up failed: %s\n", e.what());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
