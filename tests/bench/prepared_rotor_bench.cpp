// Benchmarks of the shared rotor preparation (analysis/prepared_rotor.hpp) on
// the SHOL benchmark sweep (studies/examples/shol_h46_benchmark.json, three
// blades, its own solver settings): the preparation alone, and one transient
// of the sweep (330 deg, 30 kt) on the shared preparation against one that
// prepares its own (SholProblem::prepared reset: the code path of every
// transient before the preparation was shared). Fixed iteration counts, so
// that `valgrind --tool=callgrind` runs stay short and comparable
// (docs/performance.md).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "analysis/prepared_rotor.hpp"
#include "analysis/shol.hpp"

namespace {

using bladesail::analysis::SholProblem;

SholProblem shol_benchmark() {
  return bladesail::analysis::load_shol(std::filesystem::path(BLADESAIL_SOURCE_DIR) /
                                        "studies/examples/shol_h46_benchmark.json");
}

void prepare_rotor(benchmark::State& state) {
  const SholProblem p = shol_benchmark();
  for (auto _ : state) {
    const auto prepared = bladesail::analysis::prepare_rotor(
        p.rotor, bladesail::analysis::start_collective_rad(p.base), p.solver);
    benchmark::DoNotOptimize(prepared.get());
  }
}

void shol_transient(benchmark::State& state, bool shared) {
  SholProblem p = shol_benchmark();
  if (!shared) p.prepared = nullptr;
  const bladesail::analysis::SholCase sc{330.0, 30.0, 0.0, 1};
  for (auto _ : state) {
    const auto m = p.evaluate(sc);
    if (!m.ok) state.SkipWithError(m.failure.c_str());
    benchmark::DoNotOptimize(m.max_down_tip_pct_R);
  }
}

BENCHMARK(prepare_rotor)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(shol_transient, shared, true)->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK_CAPTURE(shol_transient, own, false)->Unit(benchmark::kMillisecond)->Iterations(4);

}  // namespace
