// The map estimator (issue 14): accuracy on simulated floor plans (640 m walks,
// consumer gyro, no magnetometer; errors against the truth without alignment)
// and speed (one hour at 100 Hz through an office floor, pipeline + map filter).
// Run: build/tests/bench_map --benchmark_counters_tabular=true
//   accuracy only: --benchmark_filter=Accuracy    speed only: --benchmark_filter=Hour
#include "nav/map/scenario.hpp"
#include "nav/pipeline.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <span>

namespace {

using namespace footnav;
using namespace footnav::map;

void BM_MapAccuracy(benchmark::State& state) {
  ScenarioConfig c;
  c.floor = state.range(0) == 0 ? "office" : "hall";
  c.seed = static_cast<std::uint64_t>(state.range(1));
  c.routeMetres = 640.0;
  ScenarioResult r;
  for (auto _ : state) r = runScenario(c);
  state.counters["route_m"] = r.floor.routeLength();
  state.counters["oekf_rmse"] = eval::errorsAgainstTruth(r.oekf, r.truth).rmse2d;
  state.counters["oekf_p95"] = errorPercentile(r.oekf, r.truth, 95);
  state.counters["ins_p95"] = errorPercentile(r.ins, r.truth, 95);
  state.counters["live_p95"] = errorPercentile(r.forward, r.truth, 95);
  state.counters["map_rmse"] = eval::errorsAgainstTruth(r.smoothed, r.truth).rmse2d;
  state.counters["map_p95"] = errorPercentile(r.smoothed, r.truth, 95);
  state.counters["map_max"] = eval::errorsAgainstTruth(r.smoothed, r.truth).max2d;
  state.counters["crossings"] = static_cast<double>(wallCrossings(r.smoothed, *r.walls));
  state.counters["reinits"] = static_cast<double>(r.stats.reinits);
}
BENCHMARK(BM_MapAccuracy)
    ->ArgsProduct({{0}, benchmark::CreateDenseRange(1, 10, 1)})
    ->ArgsProduct({{1}, benchmark::CreateDenseRange(1, 5, 1)})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

/// One hour at 100 Hz through an office: the pipeline (blocks, the KF on a
/// second thread) and the map filter consuming its epochs, then the smoother.
void BM_MapHour(benchmark::State& state) {
  const SimFloor floor = makeFloor("office", 7, 2150.0);
  const PlanImage img = rasterize(floor);
  auto walls = std::make_shared<WallGrid>(
      WallGrid::fromGrey(img.width, img.height, img.grey, 128, img.frame));
  const sim::SimResult s = sim::simulate(floorWalk(floor, 7));
  StartPose start;
  start.position = s.truth.front().p;
  start.headingDeg = s.truth.front().yawDeg;
  MapStart ms{Vec2(floor.route.front().x, floor.route.front().y), s.truth.front().yawDeg};
  MapConfig mc;
  mc.particles = static_cast<int>(state.range(0));
  double mapSeconds = 0.0;
  std::size_t strides = 0;
  for (auto _ : state) {
    Pipeline pipeline(PipelineConfig{}, start, s.log.rateHz);
    MapFilter filter(walls, mc, ms);
    std::vector<NavEpoch> epochs;
    std::vector<MapPoint> points;
    points.reserve(s.log.samples.size());
    mapSeconds = 0.0;
    auto consume = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      filter.push(epochs, points);
      mapSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      epochs.clear();
    };
    const std::span<const ImuSample> all(s.log.samples);
    for (std::size_t i = 0; i < all.size(); i += 2048) {
      pipeline.push(all.subspan(i, std::min<std::size_t>(2048, all.size() - i)), epochs);
      consume();
    }
    pipeline.finish(epochs);
    consume();
    const auto t0 = std::chrono::steady_clock::now();
    filter.finish();
    const auto smoothed = filter.smoothedTrack();
    mapSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(smoothed.back().p.x());
    strides = filter.stats().strides;
  }
  state.counters["walk_s"] = s.log.samples.back().t;
  state.counters["strides"] = static_cast<double>(strides);
  state.counters["map_s"] = mapSeconds;
  state.counters["us_per_stride"] =
      1e6 * mapSeconds / static_cast<double>(std::max<std::size_t>(1, strides));
}
BENCHMARK(BM_MapHour)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
