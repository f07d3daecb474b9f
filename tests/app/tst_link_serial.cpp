// SerialSource against real pseudo-terminals (no hardware): streaming, the
// hang-up of the writer, reconnect by path and by USB identity, hot-plug
// through an injected enumerator, and the words of the open errors.
#include "app/link/host_commands.hpp"
#include "app/link/serial_source.hpp"
#include "app/link/virtual_module.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>
#include <string>

using namespace footnav;
using namespace footnav::link;

namespace {

std::string frames(std::uint32_t first, int count) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    ImuSample s;
    s.acc = Vec3(0.1 * i, 0.0, 9.81);
    s.gyr = Vec3(0.0, 0.01 * i, 0.0);
    const auto f = io::encodeSampleFrame(first + static_cast<std::uint32_t>(i),
                                         (first + static_cast<std::uint32_t>(i)) * 10000u, s);
    out.append(reinterpret_cast<const char*>(f.data()), f.size());
  }
  return out;
}

/// Writes everything, waiting while the pty is full.
void writeAll(PtyServer& pty, std::string data) {
  for (int i = 0; i < 1000 && !data.empty(); ++i) {
    QVERIFY(pty.writeSome(data));
    if (!data.empty()) QTest::qWait(2);
  }
  QVERIFY(data.empty());
}

SerialSettings fastSettings(const QString& port) {
  SerialSettings s;
  s.port = port;
  s.reconnectIntervalMs = 50;
  s.hotplugIntervalMs = 50;
  return s;
}

}  // namespace

class TstLinkSerial : public QObject {
  Q_OBJECT
 private slots:
  void streamsThroughAPty();
  void hangupIsReportedAndThePortReopensByPath();
  void reconnectFindsTheModuleByUsbIdentity();
  void hotplugChangesThePortList();
  void missingPortIsSaidOnceAndNoDisconnect();
  void permissionAndBusySentences();
  void permissionDeniedOnARealPort();
  void busyPortIsSaid();
  void hostCommandsReachTheModule();
};

void TstLinkSerial::streamsThroughAPty() {
  PtyServer pty;
  std::string err;
  QVERIFY2(pty.open(&err), err.c_str());
  SerialSource src(fastSettings(QString::fromStdString(pty.slavePath())),
                   [] { return QList<PortInfo>{}; });
  QSignalSpy conn(&src, &ByteSource::connectionChanged);
  QByteArray got;
  connect(&src, &ByteSource::bytesArrived, [&](const QByteArray& d, qint64 t) {
    QVERIFY(t > 0);
    got += d;
  });
  QVERIFY(src.open());
  QVERIFY(src.isOpen());
  QCOMPARE(conn.count(), 1);
  QVERIFY(conn.at(0).at(0).toBool());
  QTRY_VERIFY(pty.readerConnected());
  const std::string sent = frames(0, 2000);  // 100 kB: more than a pty holds at once
  writeAll(pty, sent);
  QTRY_COMPARE_WITH_TIMEOUT(got.size(), qsizetype(sent.size()), 5000);
  QCOMPARE(got, QByteArray::fromStdString(sent));
  io::StreamDecoder dec;
  std::vector<ImuSample> samples;
  dec.feed(
      std::span(reinterpret_cast<const std::uint8_t*>(got.constData()), std::size_t(got.size())),
      samples);
  QCOMPARE(samples.size(), std::size_t(2000));
  QCOMPARE(dec.counters().lostSamples, std::uint64_t(0));
  src.close();
  QCOMPARE(conn.count(), 2);
  QVERIFY(!conn.at(1).at(0).toBool());
}

void TstLinkSerial::hangupIsReportedAndThePortReopensByPath() {
  QTemporaryDir dir;
  const std::string link = dir.filePath("module").toStdString();
  PtyServer first;
  std::string err;
  QVERIFY2(first.open(&err), err.c_str());
  QVERIFY2(replaceSymlink(link, first.slavePath(), &err), err.c_str());
  SerialSource src(fastSettings(QString::fromStdString(link)), [] { return QList<PortInfo>{}; });
  QSignalSpy conn(&src, &ByteSource::connectionChanged);
  QSignalSpy errors(&src, &ByteSource::errorOccurred);
  QByteArray got;
  connect(&src, &ByteSource::bytesArrived, [&](const QByteArray& d, qint64) { got += d; });
  QVERIFY(src.open());
  QTRY_VERIFY(first.readerConnected());
  const std::string before = frames(0, 100);
  writeAll(first, before);
  QTRY_COMPARE(got.size(), qsizetype(before.size()));

  QElapsedTimer clock;
  clock.start();
  first.close();  // the writer hangs up
  QTRY_COMPARE_WITH_TIMEOUT(conn.count(), 2, 2000);
  QVERIFY(!conn.at(1).at(0).toBool());
  QVERIFY2(clock.elapsed() < 1000, "a hang-up must be reported at once");
  QVERIFY(conn.at(1).at(1).toString().contains("unplugged"));
  QVERIFY(!src.isOpen());
  QVERIFY(src.isReconnecting());

  PtyServer second;  // the module comes back (a new pty behind the same path)
  QVERIFY2(second.open(&err), err.c_str());
  QVERIFY2(replaceSymlink(link, second.slavePath(), &err), err.c_str());
  QTRY_COMPARE_WITH_TIMEOUT(conn.count(), 3, 3000);
  QVERIFY(conn.at(2).at(0).toBool());
  QVERIFY(src.isOpen());
  QCOMPARE(src.connectionCount(), 2);
  QTRY_VERIFY(second.readerConnected());
  const std::string after = frames(100, 100);
  writeAll(second, after);
  QTRY_COMPARE(got, QByteArray::fromStdString(before + after));
  QCOMPARE(errors.count(), 0);  // a hang-up is a connection change, not an error
}

void TstLinkSerial::reconnectFindsTheModuleByUsbIdentity() {
  PtyServer old;
  std::string err;
  QVERIFY2(old.open(&err), err.c_str());
  PortInfo module;
  module.path = QString::fromStdString(old.slavePath());
  module.description = "FM9 foot module";
  module.vendorId = 0x1234;
  module.productId = 0x5678;
  module.serialNumber = "A1";
  QList<PortInfo> list{module};
  SerialSource src(fastSettings(module.path), [&] { return list; });
  QSignalSpy conn(&src, &ByteSource::connectionChanged);
  QVERIFY(src.open());
  QVERIFY(src.description().contains("1234:5678"));

  PtyServer moved;  // opened while the old one exists, so its path differs
  QVERIFY2(moved.open(&err), err.c_str());
  QVERIFY(moved.slavePath() != old.slavePath());
  PortInfo other = module;  // the same model, another unit: must not be taken
  other.path = "/dev/null";
  other.serialNumber = "B2";
  PortInfo back = module;
  back.path = QString::fromStdString(moved.slavePath());
  list = {other, back};
  old.close();
  QTRY_COMPARE_WITH_TIMEOUT(conn.count(), 2, 2000);
  QTRY_COMPARE_WITH_TIMEOUT(conn.count(), 3, 3000);
  QVERIFY(conn.at(2).at(0).toBool());
  QTRY_VERIFY(moved.readerConnected());
  QVERIFY(src.description().startsWith(back.path));
}

void TstLinkSerial::hotplugChangesThePortList() {
  QList<PortInfo> list;
  SerialSource src(fastSettings("/dev/none"), [&] { return list; });
  QSignalSpy changed(&src, &SerialSource::portsChanged);
  QVERIFY(src.ports().isEmpty());
  PortInfo p;
  p.path = "/dev/ttyACM0";
  p.name = "ttyACM0";
  p.vendorId = 0x0483;
  p.productId = 0x5740;
  list = {p};
  QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, 1000);
  QCOMPARE(src.ports().size(), 1);
  QCOMPARE(src.ports().front().displayName(), QString("/dev/ttyACM0 (0483:5740)"));
  QTest::qWait(150);
  QCOMPARE(changed.count(), 1);  // no change, no signal
  list.clear();
  QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 2, 1000);
  QVERIFY(src.ports().isEmpty());
}

void TstLinkSerial::missingPortIsSaidOnceAndNoDisconnect() {
  SerialSource src(fastSettings("/dev/footnav-no-such-port"), [] { return QList<PortInfo>{}; });
  QSignalSpy conn(&src, &ByteSource::connectionChanged);
  QSignalSpy errors(&src, &ByteSource::errorOccurred);
  QVERIFY(!src.open());
  QCOMPARE(src.lastError(), PortError::Missing);
  QCOMPARE(errors.count(), 1);
  QVERIFY(errors.at(0).at(0).toString().contains("does not exist"));
  src.close();
  QCOMPARE(conn.count(), 0);  // "disconnected" only if "connected" was
  QVERIFY(!src.open());       // a new attempt says it again
  QCOMPARE(errors.count(), 2);
}

void TstLinkSerial::permissionAndBusySentences() {
  const QString denied =
      SerialSource::openErrorSentence(PortError::PermissionDenied, "/dev/ttyUSB0");
  QVERIFY(denied.contains("/dev/ttyUSB0"));
  QVERIFY(denied.contains("dialout"));
  QVERIFY(denied.contains("log out"));
  QVERIFY(SerialSource::openErrorSentence(PortError::Busy, "/dev/ttyUSB0").contains("busy"));
}

void TstLinkSerial::permissionDeniedOnARealPort() {
  if (::geteuid() == 0) QSKIP("root opens any port; the permission check needs an ordinary user");
  PtyServer pty;
  std::string err;
  QVERIFY2(pty.open(&err), err.c_str());
  QVERIFY(::chmod(pty.slavePath().c_str(), 0) == 0);
  SerialSource src(fastSettings(QString::fromStdString(pty.slavePath())),
                   [] { return QList<PortInfo>{}; });
  QSignalSpy errors(&src, &ByteSource::errorOccurred);
  QVERIFY(!src.open());
  QCOMPARE(src.lastError(), PortError::PermissionDenied);
  QVERIFY(errors.at(0).at(0).toString().contains("dialout"));
}

void TstLinkSerial::busyPortIsSaid() {
  PtyServer pty;
  std::string err;
  QVERIFY2(pty.open(&err), err.c_str());
  const QString path = QString::fromStdString(pty.slavePath());
  SerialSource first(fastSettings(path), [] { return QList<PortInfo>{}; });
  QVERIFY(first.open());
  SerialSource second(fastSettings(path), [] { return QList<PortInfo>{}; });
  QSignalSpy errors(&second, &ByteSource::errorOccurred);
  if (second.open()) QSKIP("this user may open a port twice (root ignores TIOCEXCL)");
  QCOMPARE(second.lastError(), PortError::Busy);
  QCOMPARE(errors.count(), 1);
  QVERIFY(errors.at(0).at(0).toString().contains("busy"));
}

void TstLinkSerial::hostCommandsReachTheModule() {
  PtyServer pty;
  std::string err;
  QVERIFY2(pty.open(&err), err.c_str());
  SerialSettings s = fastSettings(QString::fromStdString(pty.slavePath()));
  s.requestInfo = true;
  s.startRateHz = 200;
  SerialSource src(s, [] { return QList<PortInfo>{}; });
  QVERIFY(src.open());
  std::string host;
  QTRY_VERIFY((pty.readAvailable(host), host.size() >= 12));
  HostCommandParser parser;
  std::vector<HostCommand> cmds;
  parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(host.data()), host.size()), cmds);
  QCOMPARE(cmds.size(), std::size_t(2));
  QCOMPARE(cmds[0].type, kCmdInfo);
  QCOMPARE(cmds[1].type, kCmdStart);
  QCOMPARE(cmds[1].rateHz(), std::uint16_t(200));
}

QTEST_GUILESS_MAIN(TstLinkSerial)
#include "tst_link_serial.moc"
