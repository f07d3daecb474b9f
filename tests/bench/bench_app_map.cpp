// The map estimator's live cost in the window (issue 14): app::MapStage fed
// one epoch at a time, as the worker feeds it live (no ancestry kept), over a
// simulated office walk; reports the cost per epoch and per stride.
// Run: build/tests/bench_app_map --benchmark_counters_tabular=true
#include "../map_office_walk.hpp"
#include "app/map_stage.hpp"
#include "app/walk.hpp"

#include <benchmark/benchmark.h>

#include <chrono>

namespace {

using namespace footnav;

void BM_MapStageLive(benchmark::State& state) {
  const testing::OfficeWalk walk = testing::officeWalk(1, 300.0);
  const auto& walls = walk.walls;
  const auto& epochs = walk.epochs;
  map::MapConfig cfg;
  cfg.particles = static_cast<int>(state.range(0));
  cfg.keepHistory = false;  // live
  const map::MapStart& ms = walk.start;
  double worstUs = 0.0;
  std::size_t strides = 0;
  for (auto _ : state) {
    app::Run run(PipelineConfig{});
    app::MapStage stage(walls, cfg, ms,
                        std::shared_ptr<app::MapTrack>(std::shared_ptr<app::MapTrack>(), &run.map));
    for (const NavEpoch& e : epochs) {
      const auto t0 = std::chrono::steady_clock::now();
      stage.push(e);
      worstUs = std::max(
          worstUs,
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    stage.finish(false);
    strides = stage.filter().stats().strides;
  }
  state.counters["epochs"] = static_cast<double>(epochs.size());
  state.counters["strides"] = static_cast<double>(strides);
  state.counters["us_per_epoch"] = benchmark::Counter(
      static_cast<double>(epochs.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["us_per_stride"] = benchmark::Counter(
      static_cast<double>(strides),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["worst_epoch_us"] = worstUs;
}
BENCHMARK(BM_MapStageLive)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
