// LinkSession: bytes go to the raw capture before the decoder, samples to the
// walk log and to the sink; the OpenShoe protocol decodes and ACKs packages in
// lossless mode through the source.
#include "app/link/link_session.hpp"
#include "app/link/raw_capture.hpp"
#include "app/link/recorder.hpp"
#include "app/link/virtual_module.hpp"
#include "nav/io/openshoe.hpp"

#include <QTemporaryDir>
#include <QTest>

using namespace footnav;
using namespace footnav::link;

namespace {

/// A source the test drives by hand; it keeps what the host wrote.
class ScriptedSource : public ByteSource {
 public:
  bool open() override {
    m_open = true;
    emit connectionChanged(true, "scripted");
    return true;
  }
  void close() override {
    if (m_open) emit connectionChanged(false, "scripted closed");
    m_open = false;
  }
  [[nodiscard]] bool isOpen() const override { return m_open; }
  [[nodiscard]] QString description() const override { return "scripted"; }
  void write(const QByteArray& b) override { written += b; }
  void push(const std::vector<std::uint8_t>& b) {
    emit bytesArrived(QByteArray(reinterpret_cast<const char*>(b.data()), qsizetype(b.size())),
                      monotonicUs());
  }
  QByteArray written;

 private:
  bool m_open = false;
};

}  // namespace

class TstLinkSession : public QObject {
  Q_OBJECT
 private slots:
  void fnb1BytesReachCaptureLogAndSink();
  void openShoePackagesDecodeAndAreAcknowledged();
};

void TstLinkSession::fnb1BytesReachCaptureLogAndSink() {
  QTemporaryDir dir;
  ScriptedSource src;
  Recorder rec;
  RecorderConfig cfg;
  cfg.logPath = dir.filePath("s.csv");
  cfg.rawPath = dir.filePath("s.raw");
  QVERIFY(rec.start(cfg));
  LinkSession session(&src, io::Encoding::Auto, &rec);
  std::size_t sunk = 0;
  session.setSampleSink([&](std::span<const ImuSample> b) { sunk += b.size(); });
  QVERIFY(src.open());
  VirtualModule module(VirtualModule::simulatedWalk("paper", 100.0, 1), {});
  std::string bytes;
  module.connectionStarted(bytes);
  module.produce(2.0, bytes);
  for (std::size_t at = 0; at < bytes.size(); at += 97) {
    const std::string part = bytes.substr(at, 97);
    src.push(std::vector<std::uint8_t>(part.begin(), part.end()));
  }
  src.close();
  session.finish();
  rec.stop();
  QCOMPARE(sunk, std::size_t(200));
  QCOMPARE(session.samples(), std::uint64_t(200));
  QCOMPARE(session.disconnects(), 1);
  const RawCapture cap = readRawCapture(cfg.rawPath);
  QCOMPARE(cap.bytes(), QByteArray::fromStdString(bytes));
  int events = 0;
  for (const RawRecord& r : cap.records) events += r.event ? 1 : 0;
  QCOMPARE(events, 2);  // connected, disconnected
  const LogRecovery log = recoverLog(cfg.logPath);
  QCOMPARE(log.log.samples.size(), std::size_t(200));
  QVERIFY(metaValue(log.log.meta, "device").find("model=footnav-virtual") != std::string::npos);
  QVERIFY(session.countersLine().contains("lost_samples=0"));
}

void TstLinkSession::openShoePackagesDecodeAndAreAcknowledged() {
  ScriptedSource src;
  LinkSession session(&src, io::Encoding::Auto);
  session.useOpenShoe({});
  std::vector<ImuSample> got;
  session.setSampleSink(
      [&](std::span<const ImuSample> b) { got.insert(got.end(), b.begin(), b.end()); });
  QVERIFY(src.open());
  std::vector<std::uint8_t> stream;
  for (std::uint16_t n = 0; n < 50; ++n) {
    ImuSample s;
    s.acc = Vec3(0.5, -0.25, 9.75);
    s.gyr = Vec3(0.01 * n, 0.0, -0.125);
    const auto pkg = io::openshoe::buildPackage(n, io::openshoe::rawImuPayload(64000u * n, s));
    stream.insert(stream.end(), pkg.begin(), pkg.end());
  }
  src.push(stream);
  QCOMPARE(got.size(), std::size_t(50));
  QVERIFY(std::abs(got[10].gyr.x() - 0.1) < 1e-7);
  QCOMPARE(got[1].acc, Vec3(0.5, -0.25, 9.75));
  // Every good package acknowledged with 0x01 | pkg# | checksum (5 bytes).
  QCOMPARE(src.written.size(), qsizetype(50 * 5));
  const auto firstAck = io::openshoe::ackCommand(0);
  QCOMPARE(src.written.left(5), QByteArray(reinterpret_cast<const char*>(firstAck.data()), 5));
  QVERIFY(session.countersLine().startsWith("protocol=openshoe"));
  QVERIFY(session.countersLine().contains("acks_sent=50"));
}

QTEST_GUILESS_MAIN(TstLinkSession)
#include "tst_link_session.moc"
