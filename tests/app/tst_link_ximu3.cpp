// The x-IMU3 on the link, in process: the virtual x-IMU3 (VirtualModuleSource)
// into LinkSession (footnav-cli's path) and into the window's worker. The
// stream is recognised by its bytes, the host's start-up commands are answered
// (serial number and firmware in the recording's header and in the worker's
// status), the rate it sets is the one that streams, and no sample is lost at
// 400 Hz. Also: what the host sends, command by command, and its retries.
#include "app/link/link_session.hpp"
#include "app/link/recorder.hpp"
#include "app/link/virtual_module.hpp"
#include "app/link/ximu3_host.hpp"
#include "app/worker.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace footnav;
using namespace footnav::link;

namespace {

io::WalkLog walk400() { return VirtualModule::simulatedWalk("paper", 400.0, 3); }

VirtualModuleConfig xImu3Config(bool ascii = false) {
  VirtualModuleConfig cfg;
  cfg.encoding = io::Encoding::XImu3;
  cfg.xImu3Ascii = ascii;
  cfg.sourceName = "route:paper";
  return cfg;
}

/// Keeps what the host wrote; answers nothing.
class SilentSource : public ByteSource {
 public:
  bool open() override { return true; }
  void close() override {}
  [[nodiscard]] bool isOpen() const override { return true; }
  [[nodiscard]] QString description() const override { return "silent"; }
  void write(const QByteArray& b) override { written << b; }
  void push(const std::string& s) { emit bytesArrived(QByteArray::fromStdString(s), 0); }
  QList<QByteArray> written;
};

}  // namespace

class TstLinkXImu3 : public QObject {
  Q_OBJECT
 private slots:
  void startupCommandsFollowTheSettings();
  void unansweredCommandsAreResentTwiceThenGivenUp();
  void sessionRecordsAWalkWithTheDevicesAnswers();
  void asciiStartSwitchesToBinaryWithoutLoss();
  void workerReceivesTheVirtualXImu3();
};

void TstLinkXImu3::startupCommandsFollowTheSettings() {
  XImu3Settings s;
  QVERIFY(s.validate().isEmpty());
  QStringList sent;
  for (const XImu3Command& c : xImu3StartupCommands(s)) sent << QString::fromUtf8(c.bytes());
  QCOMPARE(sent, QStringList({"{\"ping\":null}\n", "{\"serial_number\":null}\n",
                              "{\"firmware_version\":null}\n", "{\"hardware_version\":null}\n",
                              "{\"inertial_message_rate_divisor\":1}\n",
                              "{\"magnetometer_message_rate_divisor\":1}\n",
                              "{\"ahrs_message_rate_divisor\":0}\n",
                              "{\"high_g_accelerometer_message_rate_divisor\":0}\n",
                              "{\"binary_mode_enabled\":true}\n", "{\"apply\":null}\n"}));
  s.inertialHz = 100;
  s.magnetometerHz = 5;
  s.binary = false;
  const auto c = xImu3StartupCommands(s);
  QCOMPARE(QString::fromStdString(c[4].value), QStringLiteral("4"));
  QCOMPARE(QString::fromStdString(c[5].value), QStringLiteral("4"));
  QCOMPARE(QString::fromStdString(c[8].value), QStringLiteral("false"));
  s.configure = false;
  QCOMPARE(xImu3StartupCommands(s).size(), std::size_t(4));  // identify only
  s.inertialHz = 300;
  QVERIFY(s.validate().contains("300 Hz"));
  s.inertialHz = 400;
  s.accelRangeG = 8;
  QVERIFY(!s.validate().isEmpty());
}

void TstLinkXImu3::unansweredCommandsAreResentTwiceThenGivenUp() {
  SilentSource src;
  XImu3Settings s;
  s.configure = false;
  XImu3Host host(&src, s);
  io::StreamDecoder dec;
  std::vector<ImuSample> out;
  const std::string stream = "I,1000,0,0,0,0,0,1\nI,3500,0,0,0,0,0,1\nI,6000,0,0,0,0,0,1\n";
  dec.feed({reinterpret_cast<const std::uint8_t*>(stream.data()), stream.size()}, out);
  QVERIFY(dec.encoding() == io::Encoding::XImu3);
  host.afterFeed(dec);
  QVERIFY(host.started());
  QCOMPARE(src.written.size(), 1);
  // The ping is answered (key normalised: any case and punctuation).
  const std::string answer =
      "{\"Ping\":{\"interface\":\"USB\",\"name\":\"x-IMU3\",\"sn\":\"1\"}}\n";
  dec.feed({reinterpret_cast<const std::uint8_t*>(answer.data()), answer.size()}, out);
  host.afterFeed(dec);
  QCOMPARE(src.written.size(), 2);
  QCOMPARE(src.written.back(), QByteArray("{\"serial_number\":null}\n"));
  // serial_number gets no answer: 3 sends 500 ms apart, then the next command.
  QTRY_COMPARE_WITH_TIMEOUT(src.written.size(), 5, 3000);
  QCOMPARE(src.written[2], src.written[1]);
  QCOMPARE(src.written[3], src.written[1]);
  QCOMPARE(src.written[4], QByteArray("{\"firmware_version\":null}\n"));
  QCOMPARE(host.problems().size(), 1);
  QVERIFY(host.problems()[0].contains("serial_number"));
  // A refusal is a problem too, and the conversation goes on.
  const std::string refused = "{\"firmware_version\":{\"error\":\"nope\"}}\n";
  dec.feed({reinterpret_cast<const std::uint8_t*>(refused.data()), refused.size()}, out);
  host.afterFeed(dec);
  QCOMPARE(host.problems().size(), 2);
  QVERIFY(host.problems()[1].contains("nope"));
  QCOMPARE(src.written.back(), QByteArray("{\"hardware_version\":null}\n"));
}

void TstLinkXImu3::sessionRecordsAWalkWithTheDevicesAnswers() {
  QTemporaryDir dir;
  const io::WalkLog walk = walk400();
  VirtualModuleSource src(walk, xImu3Config(), 20.0);
  Recorder rec;
  RecorderConfig rc;
  rc.logPath = dir.filePath("rec.csv");
  QVERIFY(rec.start(rc));
  LinkSession session(&src, io::Encoding::Auto, &rec);
  session.useXImu3({}, true);
  bool finished = false;
  connect(&src, &ByteSource::finished, this, [&] { finished = true; });
  QVERIFY(src.open());
  QVERIFY(QTest::qWaitFor([&] { return finished; }, 20000));
  QTest::qWait(50);
  session.finish();
  rec.stop();
  QVERIFY(session.decoder().encoding() == io::Encoding::XImu3);
  QVERIFY(session.xImu3Host() != nullptr && session.xImu3Host()->done());
  QCOMPARE(session.xImu3Host()->answered(), 10);
  QVERIFY(session.xImu3Host()->problems().isEmpty());
  QCOMPARE(session.samples(), std::uint64_t(walk.samples.size()));
  const io::ximu3::Counters& c = session.decoder().xImu3()->counters();
  QCOMPARE(c.lostSamples, std::uint64_t(0));
  QCOMPARE(c.damagedFrames(), std::uint64_t(0));
  QCOMPARE(c.commands, std::uint64_t(10));
  QVERIFY(session.countersLine().startsWith("protocol=x-imu3 form=binary"));
  QFile f(rc.logPath);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QByteArray text = f.readAll();
  QVERIFY(text.contains("# rate_hz: 400\n"));
  QVERIFY(text.contains(QByteArray("serial_number=") + VirtualModule::kXImu3Serial));
  QVERIFY(text.contains("firmware_version=v1.0.0"));
  const io::WalkLog back = io::readLog(rc.logPath.toStdString());
  QCOMPARE(back.samples.size(), walk.samples.size());
  QVERIFY(back.hasMag);
}

void TstLinkXImu3::asciiStartSwitchesToBinaryWithoutLoss() {
  const io::WalkLog walk = walk400();
  VirtualModuleSource src(walk, xImu3Config(true), 20.0);
  LinkSession session(&src, io::Encoding::Auto);
  session.useXImu3({}, true);
  bool finished = false;
  connect(&src, &ByteSource::finished, this, [&] { finished = true; });
  QVERIFY(src.open());
  QVERIFY(QTest::qWaitFor([&] { return finished; }, 20000));
  session.finish();
  QCOMPARE(session.samples(), std::uint64_t(walk.samples.size()));
  const io::ximu3::Decoder* x = session.decoder().xImu3();
  QVERIFY(x != nullptr);
  QVERIFY(x->counters().asciiMessages > 0);
  QVERIFY(x->counters().binaryMessages > 0);
  QCOMPARE(QString::fromStdString(metaValue(x->deviceInfo(), "form")), QStringLiteral("mixed"));
  QCOMPARE(x->counters().lostSamples, std::uint64_t(0));
  QVERIFY(!src.module().xImu3State().pending);
  QVERIFY(src.module().xImu3State().binary);
}

void TstLinkXImu3::workerReceivesTheVirtualXImu3() {
  const io::WalkLog walk = walk400();
  const std::size_t n = walk.samples.size();
  app::WorkerHost host([walk](const app::SourceSpec&) -> std::unique_ptr<ByteSource> {
    return std::make_unique<VirtualModuleSource>(walk, xImu3Config(), 20.0);
  });
  app::WorkerStatus last;
  std::shared_ptr<app::Walk> w;
  QObject ctx;
  connect(host.worker(), &app::Worker::statusChanged, &ctx,
          [&](const app::WorkerStatus& s) { last = s; });
  connect(host.worker(), &app::Worker::walkStarted, &ctx,
          [&](std::shared_ptr<app::Walk> p) { w = std::move(p); });
  app::SourceSpec spec;
  spec.kind = app::SourceSpec::Kind::Serial;
  spec.port = "virtual x-IMU3";
  host.startLive(spec);
  QVERIFY(QTest::qWaitFor([&] { return last.samples == n; }, 20000));
  QVERIFY(QTest::qWaitFor([&] { return last.device.contains(VirtualModule::kXImu3Serial); }, 5000));
  QVERIFY2(last.device.contains("firmware v1.0.0"), qPrintable(last.device));
  QVERIFY2(last.device.contains("400 Hz"), qPrintable(last.device));
  QCOMPARE(last.clippedSamples, quint64(0));
  QCOMPARE(last.counters.lostSamples, std::uint64_t(0));
  QVERIFY(w != nullptr);
  QCOMPARE(w->samples.size(), n);
  host.stopLive();
}

QTEST_GUILESS_MAIN(TstLinkXImu3)
#include "tst_link_ximu3.moc"
