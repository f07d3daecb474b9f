// Speed of the walk simulator: samples generated per second for the paper
// walk and for one hour at 100 Hz (55 laps of the 10 m square), with the
// paper noise model and ideal sensors, with and without full truth states.
// Run: build-sim/tests/bench_sim --benchmark_counters_tabular=true
#include "nav/sim/simulator.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace footnav::sim;

SimConfig hourConfig(bool paperNoise, bool fullTruth) {
  SimConfig c;
  c.route = "square";
  c.laps = 55;  // 55 x 40 m, about 3630 s at the default gait
  c.noise = paperNoise ? NoiseModel::paper() : NoiseModel::ideal();
  c.fullTruth = fullTruth;
  return c;
}

void run(benchmark::State& state, const SimConfig& c) {
  std::size_t samples = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const SimResult r = simulate(c);
    samples = r.log.samples.size();
    seconds = r.log.samples.back().t;
    benchmark::DoNotOptimize(r.log.samples.back().acc.x());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["walk_s"] = seconds;
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_PaperWalk(benchmark::State& state) {
  SimConfig c;
  c.faults = FaultConfig::parse("spikes=5,slips=3,lost=10,jitter=200,mag=2");
  run(state, c);
}
BENCHMARK(BM_PaperWalk)->Unit(benchmark::kMillisecond);

void BM_HourPaperNoiseFullTruth(benchmark::State& state) { run(state, hourConfig(true, true)); }
BENCHMARK(BM_HourPaperNoiseFullTruth)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_HourPaperNoiseLogOnly(benchmark::State& state) { run(state, hourConfig(true, false)); }
BENCHMARK(BM_HourPaperNoiseLogOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_HourIdealLogOnly(benchmark::State& state) { run(state, hourConfig(false, false)); }
BENCHMARK(BM_HourIdealLogOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
