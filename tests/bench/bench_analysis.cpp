// Speed of the sensor error analysis and the wavelet prefilter (issue 3: each well under
// a second for one hour at 100 Hz). Run: build/tests/bench_analysis
#include "nav/analysis/allan.hpp"
#include "nav/analysis/noise_fit.hpp"
#include "nav/analysis/prefilter.hpp"
#include "nav/analysis/wavelet.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace fa = footnav::analysis;

namespace {

constexpr std::size_t kHour = 360000;  // one hour at 100 Hz

std::vector<footnav::ImuSample> hourOfSamples() {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::vector<footnav::ImuSample> s(kHour);
  for (std::size_t i = 0; i < kHour; ++i) {
    const double t = static_cast<double>(i) * 0.01;
    s[i].t = t;
    for (int a = 0; a < 3; ++a) {
      s[i].acc[a] = (a == 2 ? 9.81 : 0.0) + std::sin(2 * M_PI * (1.0 + a) * t) + 0.05 * g(rng);
      s[i].gyr[a] = 0.5 * std::cos(2 * M_PI * (0.8 + a) * t) + 0.01 * g(rng);
    }
  }
  return s;
}

std::vector<double> stillHour() {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g;
  std::vector<double> y(kHour);
  double walk = 0.0;
  for (auto& v : y) {
    v = 1e-3 * 10.0 * g(rng) + walk;
    walk += 1e-5 * 0.1 * g(rng);
  }
  return y;
}

/// Offline prefilter (db6, rigrsure, soft, mln, level 3) of six channels, one hour.
void BM_DenoiseHourSixChannels(benchmark::State& state) {
  const auto raw = hourOfSamples();
  footnav::PrefilterConfig cfg;
  cfg.level = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    auto s = raw;
    state.ResumeTiming();
    fa::denoiseSamples(s, cfg);
    benchmark::DoNotOptimize(s.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kHour) * 6);
}
BENCHMARK(BM_DenoiseHourSixChannels)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);

/// The live variant over the same hour (all pushes and the finish).
void BM_SlidingDenoiseHour(benchmark::State& state) {
  const auto raw = hourOfSamples();
  footnav::PrefilterConfig cfg;
  std::vector<footnav::ImuSample> out;
  out.reserve(kHour);
  for (auto _ : state) {
    fa::SlidingDenoiser den(cfg, 100.0);
    out.clear();
    for (const auto& s : raw) den.push(s, out);
    den.finish(out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kHour));
}
BENCHMARK(BM_SlidingDenoiseHour)->Unit(benchmark::kMillisecond);

/// Overlapping ADEV of one still hour, 10 cluster times per decade (43 points).
void BM_AdevHour(benchmark::State& state) {
  const auto y = stillHour();
  for (auto _ : state) {
    auto c = fa::overlappingAllan(y, 0.01, 10);
    benchmark::DoNotOptimize(c.points.data());
  }
  state.counters["points"] = static_cast<double>(fa::logSpacedClusterSizes(kHour).size());
}
BENCHMARK(BM_AdevHour)->Unit(benchmark::kMillisecond);

/// What `analyze` does per axis: ADEV, Haar wavelet variance and the term fit.
void BM_AnalyzeAxisHour(benchmark::State& state) {
  const auto y = stillHour();
  for (auto _ : state) {
    auto c = fa::overlappingAllan(y, 0.01, 10);
    auto w = fa::haarWaveletVariance(y, 0.01);
    auto t = fa::fitNoiseTerms(c);
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_AnalyzeAxisHour)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
