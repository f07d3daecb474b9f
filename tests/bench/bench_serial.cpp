// The link's cost per second of a 1 kHz stream (issue 4; docs/link.md has the
// 60 s end-to-end run with /usr/bin/time). Speed is reported, never asserted.
//   BM_PtyToSamples: virtual module -> pty -> QSerialPort -> StreamDecoder.
//   BM_DecodeAndPipeline: StreamDecoder + Pipeline (INS, KF, OEKF) on 1 s of stream.
#include "app/link/virtual_module.hpp"
#include "nav/io/stream_decoder.hpp"
#include "nav/pipeline.hpp"

#include <QCoreApplication>
#include <QSerialPort>

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

using namespace footnav;

namespace {

constexpr double kRate = 1000.0;

/// One second of a 1 kHz FNB1 stream per call (seq and time keep counting).
class StreamSecond {
 public:
  StreamSecond() : m_module(link::VirtualModule::simulatedWalk("paper", kRate, 1), loopCfg()) {
    m_module.connectionStarted(m_first);
  }
  std::string next() {
    std::string out = std::move(m_first);
    m_first.clear();
    m_t += 1.0;
    m_module.produce(m_t, out);
    return out;
  }

 private:
  static link::VirtualModuleConfig loopCfg() {
    link::VirtualModuleConfig c;
    c.loop = true;
    return c;
  }
  link::VirtualModule m_module;
  std::string m_first;
  double m_t = 0.0;
};

void BM_PtyToSamples(benchmark::State& state) {
  link::PtyServer pty;
  std::string err;
  if (!pty.open(&err)) {
    state.SkipWithError(err.c_str());
    return;
  }
  QSerialPort port;
  port.setPortName(QString::fromStdString(pty.slavePath()));
  port.setBaudRate(921600);
  if (!port.open(QIODevice::ReadWrite)) {
    state.SkipWithError("cannot open the pty slave");
    return;
  }
  StreamSecond stream;
  io::StreamDecoder decoder;
  std::vector<ImuSample> samples;
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    std::string out = stream.next();
    const std::size_t want = out.size();
    std::size_t got = 0;
    while (got < want) {
      pty.writeSome(out);
      if (!port.waitForReadyRead(20)) continue;
      const QByteArray data = port.readAll();
      got += static_cast<std::size_t>(data.size());
      decoder.feed(std::span(reinterpret_cast<const std::uint8_t*>(data.constData()),
                             std::size_t(data.size())),
                   samples);
    }
    bytes += want;
    samples.clear();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.counters["lost_samples"] = static_cast<double>(decoder.counters().lostSamples);
  state.counters["stream_s_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PtyToSamples)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DecodeAndPipeline(benchmark::State& state) {
  StreamSecond stream;
  std::vector<std::string> seconds;
  for (int i = 0; i < 20; ++i) seconds.push_back(stream.next());
  io::StreamDecoder decoder;
  auto pipeline = std::make_unique<Pipeline>(PipelineConfig{}, StartPose{}, kRate);
  std::vector<ImuSample> samples;
  std::vector<NavEpoch> epochs;
  std::size_t i = 0;
  std::int64_t count = 0;
  for (auto _ : state) {
    const std::string& s = seconds[i++ % seconds.size()];
    if (i > seconds.size()) {  // the same bytes again: restart so seq and t stay consistent
      state.PauseTiming();
      decoder = io::StreamDecoder();
      pipeline = std::make_unique<Pipeline>(PipelineConfig{}, StartPose{}, kRate);
      i = 1;
      state.ResumeTiming();
    }
    decoder.feed(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), samples);
    for (const ImuSample& x : samples) pipeline->push(x, epochs);
    count += static_cast<std::int64_t>(samples.size());
    benchmark::DoNotOptimize(epochs.data());
    samples.clear();
    epochs.clear();
  }
  state.SetItemsProcessed(count);
  state.SetLabel("one iteration = 1 s of 1 kHz stream; time per iteration = CPU per stream second");
}
BENCHMARK(BM_DecodeAndPipeline)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // QSerialPort wants an application object
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
