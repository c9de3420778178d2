// Benchmarks of one blade-transient of the H-46 engagement example
// (studies/examples/h46_engage_linear.json, blade 1 only) in the solver
// configurations of docs/performance.md. Counters: steps per second and the
// real-time factor (simulated seconds per wall second).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "analysis/simulate.hpp"
#include "core/units.hpp"

namespace {

using bladesail::analysis::AeroModel;
using bladesail::analysis::SolutionSpace;
using bladesail::dynamics::Scheme;

/// The solver of a benchmark: the case file's (the defaults) or an override.
struct Config {
  bool defaults = true;
  SolutionSpace space = SolutionSpace::kModal;
  Scheme scheme = Scheme::kNewmark;
  int modes = 8;
  double step_deg = 5.0;
};

void blade_transient(benchmark::State& state, Config config,
                     AeroModel aero = AeroModel::kQuasiSteady) {
  bladesail::analysis::LoadedCase lc = bladesail::analysis::load_case(
      std::filesystem::path(BLADESAIL_SOURCE_DIR) / "studies/examples/h46_engage_linear.json");
  lc.rotor.hub.blades = 1;
  lc.c.aero = aero;
  if (!config.defaults) {
    lc.solver.space = config.space;
    lc.solver.driver.scheme = config.scheme;
    lc.solver.modes = config.modes;
    lc.solver.driver.azimuth_step_rad = bladesail::units::deg(config.step_deg);
  }
  long steps = 0;
  for (auto _ : state) {
    const auto r = bladesail::analysis::simulate(lc.rotor, lc.c, lc.solver);
    benchmark::DoNotOptimize(r.max_down_tip_pct_R());
    steps += r.statistics.steps;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(lc.c.operation.duration_s * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(blade_transient, default, Config{})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(blade_transient, default_leishman_beddoes, Config{}, AeroModel::kLeishmanBeddoes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(blade_transient, modal_rk4_8modes_10deg,
                  Config{false, SolutionSpace::kModal, Scheme::kRk4, 8, 10.0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(blade_transient, modal_swapping_newmark_16modes_5deg,
                  Config{false, SolutionSpace::kModalSwapping, Scheme::kNewmark, 16, 5.0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(blade_transient, full_newmark_5deg,
                  Config{false, SolutionSpace::kFull, Scheme::kNewmark, 16, 5.0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
