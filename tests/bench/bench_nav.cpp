// Microseconds per sample of each navigation stage and of the full
// three-estimator pipeline, on a simulated walk of the paper's route at 100 Hz.
// Run: ./build/tests/bench_nav  (Release build)
#include "nav/attitude/fusion.hpp"
#include "nav/filters/estimators.hpp"
#include "nav/pipeline.hpp"
#include "nav/sim/simulator.hpp"
#include "nav/zupt/detector.hpp"

#include <benchmark/benchmark.h>

namespace {
using namespace footnav;

const std::vector<ImuSample>& walk() {
  static const std::vector<ImuSample> samples = [] {
    sim::SimConfig cfg;
    cfg.seed = 11;
    return sim::simulate(cfg).log.samples;
  }();
  return samples;
}

std::vector<bool> stanceOf(const std::vector<ImuSample>& s) {
  ZuptDetector d(DetectorConfig{}, kStandardGravity, 100.0);
  std::vector<bool> out;
  for (const auto& x : s) d.push(x);
  d.finish();
  DetectorStats st;
  while (d.pop(st)) out.push_back(st.stance);
  return out;
}

void BM_Detector(benchmark::State& state) {
  const auto& s = walk();
  for (auto _ : state) {
    ZuptDetector d(DetectorConfig{}, kStandardGravity, 100.0);
    DetectorStats st;
    for (const auto& x : s) {
      d.push(x);
      while (d.pop(st)) benchmark::DoNotOptimize(st);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.size()));
}
BENCHMARK(BM_Detector);

void BM_Fusion(benchmark::State& state) {
  const auto& s = walk();
  const auto stance = stanceOf(s);
  for (auto _ : state) {
    AttitudeFusion f(FusionConfig{}, kStandardGravity);
    for (std::size_t i = 0; i < s.size(); ++i) f.update(s[i], 0.01, stance[i]);
    benchmark::DoNotOptimize(f.attitude());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.size()));
}
BENCHMARK(BM_Fusion);

template <class E>
void runEstimator(benchmark::State& state, E& est) {
  const auto& s = walk();
  const auto stance = stanceOf(s);
  EstimatorInit init;
  init.alignment.done = true;
  std::size_t age = 0;
  for (auto _ : state) {
    est.reset(init);
    for (std::size_t i = 0; i < s.size(); ++i) {
      StepContext ctx;
      ctx.stance = stance[i];
      age = (stance[i] && i > 0 && stance[i - 1]) ? age + 1 : 0;
      ctx.stanceSamples = age;
      est.step(s[i], 0.01, ctx);
    }
    benchmark::DoNotOptimize(est.state());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.size()));
}

void BM_Ins(benchmark::State& state) {
  InsEstimator e(kStandardGravity);
  runEstimator(state, e);
}
BENCHMARK(BM_Ins);

void BM_Kf(benchmark::State& state) {
  KfEstimator e(KfConfig{}, MagAidingConfig{}, kStandardGravity);
  runEstimator(state, e);
}
BENCHMARK(BM_Kf);

void BM_Oekf(benchmark::State& state) {
  OekfEstimator e(KfConfig{}, OekfConfig{}, MagAidingConfig{}, kStandardGravity);
  runEstimator(state, e);
}
BENCHMARK(BM_Oekf);

void BM_FullPipeline(benchmark::State& state) {
  const auto& s = walk();
  std::vector<NavEpoch> out;
  out.reserve(64);
  for (auto _ : state) {
    Pipeline p(PipelineConfig{}, StartPose{}, 100.0);
    for (const auto& x : s) {
      p.push(x, out);
      benchmark::DoNotOptimize(out.data());
      out.clear();
    }
    p.finish(out);
    out.clear();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.size()));
}
BENCHMARK(BM_FullPipeline);

/// The pipeline fed in blocks of 2048 samples, as footnav-cli process and the
/// window's replay feed it: range(0) = 1 lets the KF run on a second thread.
/// Wall time (UseRealTime) is the figure; CPU time counts this thread only.
void BM_FullPipelineBlocks(benchmark::State& state) {
  const auto& s = walk();
  const std::span<const ImuSample> all(s);
  constexpr std::size_t kBlock = 2048;
  std::vector<NavEpoch> out;
  out.reserve(kBlock + 64);
  for (auto _ : state) {
    Pipeline p(PipelineConfig{}, StartPose{}, 100.0);
    p.setParallel(state.range(0) != 0);
    for (std::size_t i = 0; i < all.size(); i += kBlock) {
      p.push(all.subspan(i, std::min(kBlock, all.size() - i)), out);
      benchmark::DoNotOptimize(out.data());
      out.clear();
    }
    p.finish(out);
    out.clear();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.size()));
}
BENCHMARK(BM_FullPipelineBlocks)->Arg(0)->Arg(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
