// Speed of nav/io: parsing an hour-long log (about 30 MB), writing an hour of
// track at 100 Hz (360000 rows), writing a log, and decoding FNB1 frames.
// Run: build-io/tests/bench_io --benchmark_counters_tabular=true
#include "nav/io/log_io.hpp"
#include "nav/io/stream_decoder.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace {

using namespace footnav;

/// An ostream that only counts, so a benchmark measures formatting, not memory growth.
class CountingBuf : public std::streambuf {
 public:
  std::size_t count = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    count += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    ++count;
    return c;
  }
};
using namespace footnav::io;

constexpr int kHourAt100Hz = 360000;

WalkLog syntheticLog(int n) {
  WalkLog log;
  log.rateHz = 100.0;
  log.meta = {{"rate_hz", "100"}, {"device", "model=FM9;fw=1.4.2"}};
  log.hasMag = true;
  log.samples.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i * 0.01;
    ImuSample s;
    s.t = t;
    s.acc = Vec3(0.3 * std::sin(7.1 * t), 0.2 * std::cos(3.3 * t), 9.81 + 0.5 * std::sin(6.0 * t));
    s.gyr = Vec3(0.8 * std::sin(6.3 * t), 0.1 * std::cos(5.0 * t), -0.05 + 1e-3 * std::sin(t));
    s.mag = Vec3(20.0 + std::sin(t), -5.0, -44.5 + 0.01 * std::cos(t));
    log.samples.push_back(s);
  }
  return log;
}

const std::string& hourLogText() {
  static const std::string text = [] {
    std::ostringstream os;
    writeLog(os, syntheticLog(kHourAt100Hz));
    return os.str();
  }();
  return text;
}

void BM_ParseHourLog(benchmark::State& state) {
  const std::string& text = hourLogText();
  for (auto _ : state) {
    WalkLog log = parseLog(text, "hour.csv");
    benchmark::DoNotOptimize(log.samples.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  state.counters["rows"] = kHourAt100Hz;
}
BENCHMARK(BM_ParseHourLog)->Unit(benchmark::kMillisecond);

void BM_ParseXioShortWalk(benchmark::State& state) {
  for (auto _ : state) {
    WalkLog log = readLog(std::string(FOOTNAV_TEST_DATA) + "/xio-gait-tracking/short_walk.csv");
    benchmark::DoNotOptimize(log.samples.data());
  }
}
BENCHMARK(BM_ParseXioShortWalk)->Unit(benchmark::kMillisecond);

void BM_WriteHourTrack(benchmark::State& state) {
  std::vector<TrackRow> rows(kHourAt100Hz);
  for (int i = 0; i < kHourAt100Hz; ++i) {
    const double t = i * 0.01;
    auto& r = rows[static_cast<std::size_t>(i)];
    r.t = t;
    r.p = Vec3(std::cos(0.01 * t) * 12.3, std::sin(0.01 * t) * 45.6, 0.01 * std::sin(t));
    r.v = Vec3(1.2 * std::sin(t), -0.7 * std::cos(t), 0.01);
    r.rpyDeg = Vec3(2.5 * std::sin(t), -1.5, std::fmod(t * 3.0, 360.0) - 180.0);
    r.zupt = (i / 50) % 2 == 0;
  }
  const Metadata comments = {{"log", "hour.csv"}, {"filter", "oekf"}};
  std::size_t bytes = 0;
  const bool toFile = state.range(0) != 0;
  const std::string path = "/tmp/footnav_bench_track.csv";
  for (auto _ : state) {
    if (toFile) {
      writeTrackFile(path, rows, comments);
      bytes = static_cast<std::size_t>(std::filesystem::file_size(path));
    } else {
      CountingBuf sink;
      std::ostream os(&sink);
      writeTrack(os, rows, comments);
      bytes = sink.count;
    }
    benchmark::DoNotOptimize(bytes);
  }
  if (toFile) std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
// Arg 0: formatting only (counting sink); 1: a real file in /tmp.
BENCHMARK(BM_WriteHourTrack)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_WriteHourLog(benchmark::State& state) {
  const WalkLog log = syntheticLog(kHourAt100Hz);
  for (auto _ : state) {
    CountingBuf sink;
    std::ostream os(&sink);
    writeLog(os, log);
    benchmark::DoNotOptimize(sink.count);
  }
}
BENCHMARK(BM_WriteHourLog)->Unit(benchmark::kMillisecond);

void BM_DecodeFnb1(benchmark::State& state) {
  std::vector<std::uint8_t> stream;
  const WalkLog log = syntheticLog(100000);
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const auto f = encodeSampleFrame(static_cast<std::uint32_t>(i),
                                     static_cast<std::uint32_t>(i * 10000), log.samples[i]);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  const auto chunk = static_cast<std::size_t>(state.range(0));
  std::vector<ImuSample> out;
  out.reserve(log.samples.size());
  for (auto _ : state) {
    StreamDecoder dec;
    out.clear();
    for (std::size_t pos = 0; pos < stream.size(); pos += chunk) {
      dec.feed({stream.data() + pos, std::min(chunk, stream.size() - pos)}, out);
    }
    dec.finish(out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * log.samples.size()));
}
BENCHMARK(BM_DecodeFnb1)->Arg(64)->Arg(4096)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
