// The virtual foot module: its bytes decode to the simulator's samples exactly
// (at the wire's float precision), its faults show in the receiver's counters,
// it answers host commands, loops seamlessly, and paces itself in-process.
#include "app/link/host_commands.hpp"
#include "app/link/virtual_module.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <stdexcept>

using namespace footnav;
using namespace footnav::link;

namespace {

struct Decoded {
  std::vector<ImuSample> samples;
  io::DecoderCounters counters;
  Metadata info;
};

Decoded decode(const std::string& bytes, io::Encoding enc = io::Encoding::Auto) {
  io::StreamDecoder dec(enc);
  Decoded d;
  dec.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), d.samples);
  dec.finish(d.samples);
  d.counters = dec.counters();
  d.info = dec.deviceInfo();
  return d;
}

/// What an f32 field of the wire holds for `v` (volatile: the rounding really happens).
Vec3 asFloat(const Vec3& v) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    volatile float f = static_cast<float>(v[i]);
    out[i] = f;
  }
  return out;
}

}  // namespace

class TstLinkVirtual : public QObject {
  Q_OBJECT
 private slots:
  void bytesDecodeToTheSimulatorsSamples();
  void textEncodingDecodesToTheSameWalk();
  void faultsShowInTheReceiversCounters();
  void loopKeepsSeqAndTimeCounting();
  void answersHostCommands();
  void faultSpecErrorsNameThePart();
  void inProcessSourcePacesAndUnplugs();
};

void TstLinkVirtual::bytesDecodeToTheSimulatorsSamples() {
  const io::WalkLog walk = VirtualModule::simulatedWalk("paper", 100.0, 7);
  VirtualModule module(walk, {});
  std::string bytes;
  module.connectionStarted(bytes);
  module.produce(1e9, bytes);
  QVERIFY(module.finished());
  const Decoded d = decode(bytes);
  QCOMPARE(d.samples.size(), walk.samples.size());
  QCOMPARE(d.counters.framesOk, walk.samples.size() + 1);  // + the device info
  QCOMPARE(d.counters.lostSamples, std::uint64_t(0));
  QCOMPARE(d.counters.crcErrors, std::uint64_t(0));
  QCOMPARE(metaValue(d.info, "model"), std::string("footnav-virtual"));
  QCOMPARE(metaValue(d.info, "rate_hz"), std::string("100"));
  const double t0 = walk.samples.front().t;
  for (std::size_t i = 0; i < walk.samples.size(); ++i) {
    const ImuSample& want = walk.samples[i];
    const ImuSample& got = d.samples[i];
    QVERIFY(std::abs(got.t - (want.t - t0)) < 1e-6);  // microsecond clock on the wire
    QCOMPARE(got.acc, asFloat(want.acc));             // f32 on the wire, nothing else changes
    QCOMPARE(got.gyr, asFloat(want.gyr));
    QCOMPARE(got.mag, asFloat(want.mag));
    QCOMPARE(got.seq, std::uint64_t(i));
  }
}

void TstLinkVirtual::textEncodingDecodesToTheSameWalk() {
  const io::WalkLog walk = VirtualModule::simulatedWalk("square", 100.0, 2);
  VirtualModuleConfig cfg;
  cfg.encoding = io::Encoding::Text;
  VirtualModule module(walk, cfg);
  std::string bytes;
  module.connectionStarted(bytes);
  module.produce(1e9, bytes);
  const Decoded d = decode(bytes);
  QCOMPARE(d.samples.size(), walk.samples.size());
  QCOMPARE(d.counters.badTextLines, std::uint64_t(0));
  for (std::size_t i = 0; i < walk.samples.size(); i += 37) {
    for (int k = 0; k < 3; ++k) {
      QVERIFY(std::abs(d.samples[i].acc[k] - walk.samples[i].acc[k]) <=
              1e-6 * (1 + std::abs(walk.samples[i].acc[k])));
      QVERIFY(std::abs(d.samples[i].gyr[k] - walk.samples[i].gyr[k]) <=
              1e-6 * (1 + std::abs(walk.samples[i].gyr[k])));
    }
  }
}

void TstLinkVirtual::faultsShowInTheReceiversCounters() {
  const io::WalkLog walk = VirtualModule::simulatedWalk("paper", 100.0, 1);
  VirtualModuleConfig cfg;
  cfg.faults = VirtualFaults::parse("garbage=0.03,badcrc=0.03,drop=0.02");
  cfg.seed = 11;
  VirtualModule module(walk, cfg);
  std::string bytes;
  module.connectionStarted(bytes);
  module.produce(1e9, bytes);
  const VirtualModuleCounters& c = module.counters();
  QVERIFY(c.badCrcFrames > 20 && c.droppedFrames > 10 && c.garbageBytes > 100);
  const Decoded d = decode(bytes);
  // Every frame sent intact arrives; every broken or omitted one is a seq gap.
  QCOMPARE(d.samples.size(), c.samplesSent - c.badCrcFrames);
  QCOMPARE(d.samples.size() + c.badCrcFrames + c.droppedFrames, walk.samples.size());
  QVERIFY(d.counters.crcErrors >= c.badCrcFrames);
  const std::uint64_t missing = c.badCrcFrames + c.droppedFrames;
  QVERIFY(d.counters.lostSamples <= missing &&
          d.counters.lostSamples + 2 >= missing);  // a gap at the very end shows no seq after it
}

void TstLinkVirtual::loopKeepsSeqAndTimeCounting() {
  const io::WalkLog walk = VirtualModule::simulatedWalk("paper", 100.0, 1);
  VirtualModuleConfig cfg;
  cfg.loop = true;
  VirtualModule module(walk, cfg);
  std::string bytes;
  module.connectionStarted(bytes);
  module.produce(2.0 * module.durationS(), bytes);
  QVERIFY(!module.finished());
  QCOMPARE(module.counters().loops, std::uint64_t(2));
  const Decoded d = decode(bytes);
  QCOMPARE(d.samples.size(), 2 * walk.samples.size());
  QCOMPARE(d.counters.lostSamples, std::uint64_t(0));
  for (std::size_t i = 1; i < d.samples.size(); ++i) {
    QVERIFY(std::abs(d.samples[i].t - d.samples[i - 1].t - 0.01) < 2e-6);
  }
}

void TstLinkVirtual::answersHostCommands() {
  VirtualModule module(VirtualModule::simulatedWalk("paper", 100.0, 1), {});
  std::string out;
  const auto send = [&](const QByteArray& cmd) {
    module.handleHostBytes(
        std::span(reinterpret_cast<const std::uint8_t*>(cmd.constData()), std::size_t(cmd.size())),
        out);
  };
  send(fnb1InfoCommand());
  QCOMPARE(decode(out).counters.framesOk, std::uint64_t(1));
  QCOMPARE(metaValue(decode(out).info, "source"), std::string("route:paper"));
  out.clear();
  send(fnb1StopCommand());
  QVERIFY(!module.streaming());
  module.produce(1.0, out);
  QVERIFY(out.empty());
  send(fnb1StartCommand(100));
  QVERIFY(module.streaming());
  module.produce(1.0, out);
  QCOMPARE(decode(out).samples.size(), std::size_t(100));
  QCOMPARE(module.counters().hostCommands, std::uint64_t(3));
}

void TstLinkVirtual::faultSpecErrorsNameThePart() {
  const VirtualFaults f = VirtualFaults::parse("unplug=10:2,badcrc=0.5,unplug=3:1");
  QCOMPARE(f.unplugs.size(), std::size_t(2));
  QCOMPARE(f.unplugs[0].first, 3.0);
  QCOMPARE(f.badCrc, 0.5);
  for (const char* bad : {"badcrc=2", "noise=1", "unplug=5", "garbage", "drop=-1", "garbage=x"}) {
    try {
      (void)VirtualFaults::parse(bad);
      QFAIL(bad);
    } catch (const std::invalid_argument& e) {
      QVERIFY2(std::string(e.what()).find("fault") != std::string::npos, e.what());
    }
  }
}

void TstLinkVirtual::inProcessSourcePacesAndUnplugs() {
  VirtualModuleConfig cfg;
  cfg.faults = VirtualFaults::parse("unplug=2:1");
  VirtualModuleSource src(VirtualModule::simulatedWalk("paper", 100.0, 1), cfg, 10.0);
  QSignalSpy conn(&src, &ByteSource::connectionChanged);
  std::string got;
  int batches = 0;
  connect(&src, &ByteSource::bytesArrived, [&](const QByteArray& d, qint64) {
    got.append(d.constData(), std::size_t(d.size()));
    ++batches;
  });
  QElapsedTimer clock;
  clock.start();
  QVERIFY(src.open());
  QTRY_VERIFY_WITH_TIMEOUT(conn.count() >= 3, 3000);  // connected, unplugged, back
  QVERIFY(!conn.at(1).at(0).toBool());
  QVERIFY(conn.at(2).at(0).toBool());
  QTest::qWait(200);
  src.close();
  const double moduleSeconds = double(clock.elapsed()) * 1e-3 * 10.0;
  const Decoded d = decode(got);
  const double expected = (moduleSeconds - 1.0) * 100.0;  // one second unplugged
  QVERIFY2(std::abs(double(d.samples.size()) - expected) < 0.15 * expected + 20,
           qPrintable(QString("%1 samples for %2").arg(d.samples.size()).arg(expected)));
  QVERIFY2(d.counters.lostSamples >= 95 && d.counters.lostSamples <= 110,
           qPrintable(QString::number(d.counters.lostSamples)));
  QVERIFY2(batches > 20, "bytes come in small batches, not in one burst");
}

QTEST_GUILESS_MAIN(TstLinkVirtual)
#include "tst_link_virtual.moc"
